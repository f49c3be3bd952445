#pragma once

#include "../undocommands.h"
#include "featureeditor.h"

class QComboBox;
class QGroupBox;
class QLineEdit;

namespace somod::editor {

class DiagnosticsLabel;
class MatrixEditor;
class NumberSpinBox;

// The action feature: a movement independent of parts, either the matrix reached at
// parameter 1 or a rotation by an angle about an axis through a centre.
class ActionEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit ActionEditor(Document* document, QWidget* parent = nullptr);

protected:
    void refresh() override;

private:
    template <typename Change>
    void edit(const QString& text, MergeKey key, Change&& change);

    QLineEdit* name_;
    QComboBox* type_;
    QGroupBox* matrixBox_;
    MatrixEditor* matrix_;
    QGroupBox* rotation_;
    NumberSpinBox* center_[3];
    NumberSpinBox* axis_[3];
    NumberSpinBox* angle_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
