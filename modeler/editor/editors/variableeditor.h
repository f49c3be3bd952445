#pragma once

#include "featureeditor.h"

class QLabel;
class QLineEdit;

namespace somod::editor {

class DiagnosticsLabel;
class NumberSpinBox;

// A variable: part of the object's state, with the value it starts with.
class VariableEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit VariableEditor(Document* document, QWidget* parent = nullptr);

protected:
    void refresh() override;

private:
    QLineEdit* name_;
    NumberSpinBox* value_;
    QLabel* usages_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
