#pragma once

#include "../undocommands.h"
#include "featureeditor.h"

class QLabel;
class QLineEdit;
class QPushButton;

namespace somod::editor {

class DiagnosticsLabel;
class NumberSpinBox;

// A position (thesis figure 4.6): a point relative to the object's root and the direction a
// user there faces.
class PositionEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit PositionEditor(Document* document, QWidget* parent = nullptr);

protected:
    void refresh() override;

private:
    template <typename Change>
    void edit(const QString& text, MergeKey key, Change&& change);

    QLineEdit* name_;
    NumberSpinBox* point_[3];
    NumberSpinBox* direction_[3];
    QLabel* heading_;
    QPushButton* normalize_;
    QLabel* slots_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
