#pragma once

#include "../undocommands.h"
#include "featureeditor.h"

class QLabel;
class QLineEdit;

namespace somod::editor {

class DiagnosticsLabel;
class NameChooser;
class NumberSpinBox;

// A command line (thesis figure 4.5): which action moves which part, from ini to end by inc
// per frame.
class CommandEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit CommandEditor(Document* document, QWidget* parent = nullptr);

protected:
    void refresh() override;

private:
    template <typename Change>
    void edit(const QString& text, MergeKey key, Change&& change);

    QLineEdit* name_;
    NameChooser* action_;
    NameChooser* part_;
    NumberSpinBox* ini_;
    NumberSpinBox* end_;
    NumberSpinBox* inc_;
    QLabel* duration_;
    QLabel* lines_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
