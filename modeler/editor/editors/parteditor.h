#pragma once

#include "../undocommands.h"
#include "featureeditor.h"

class QCheckBox;
class QLineEdit;
class QPushButton;

namespace somod::editor {

class DiagnosticsLabel;
class MatrixEditor;
class NameChooser;
class NumberSpinBox;

// The part feature (thesis figure 4.4): geometry file, parent, mass, centre of mass and
// the placement (in object coordinates, docs/semantics.md).
class PartEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit PartEditor(Document* document, QWidget* parent = nullptr);

protected:
    void refresh() override;

private:
    template <typename Change>
    void edit(const QString& text, MergeKey key, Change&& change);
    void browse();

    QLineEdit* name_;
    QLineEdit* file_;
    QPushButton* browse_;
    NameChooser* parent_;
    QCheckBox* hasMass_;
    NumberSpinBox* mass_;
    QCheckBox* hasCenter_;
    NumberSpinBox* center_[3];
    MatrixEditor* matrix_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
