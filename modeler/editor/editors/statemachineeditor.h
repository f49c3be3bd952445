#pragma once

#include "../undocommands.h"
#include "featureeditor.h"

class QLineEdit;
class QPushButton;
class QTableWidget;

namespace somod::editor {

class DiagnosticsLabel;
class NameChooser;

// A state-machine graph as a form (thesis 4.4.4): the initial state, the states with their
// place and entry behavior, the transitions labelled by interactions.
class StateMachineEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit StateMachineEditor(Document* document, QWidget* parent = nullptr);
    ~StateMachineEditor() override;

protected:
    void refresh() override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    template <typename Change>
    void edit(const QString& text, MergeKey key, Change&& change);
    void releaseCells(QTableWidget* table);
    void rebuildStates(int count);
    void rebuildTransitions(int count);
    void watchFocus(QWidget* widget, int row, int column);
    void renameState(int row, QLineEdit* edit);
    void addState();
    void removeState();
    void addTransition();
    void removeTransition();
    void updateButtons();

    QLineEdit* name_;
    NameChooser* initial_;
    QTableWidget* states_;
    QTableWidget* transitions_;
    QPushButton* addState_;
    QPushButton* removeState_;
    QPushButton* addTransition_;
    QPushButton* removeTransition_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
