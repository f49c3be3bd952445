#pragma once

#include <optional>
#include <vector>

#include "../undocommands.h"
#include "featureeditor.h"

class QAction;
class QComboBox;
class QLabel;
class QListView;

namespace somod::editor {

class CatalogMenu;
class HelpPane;
class InstructionForm;
class PlanModel;
class PlanMonitor;

// The editor of interaction plans (thesis figures 4.9 and 4.10): the plan as a list with If
// blocks indented and mistakes marked, the selected instruction's form, the behavior type,
// and the help of the catalog. Each edit is one undo step that replaces the behavior.
class BehaviorEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit BehaviorEditor(Document* document, QWidget* parent = nullptr);

    void selectInstruction(int instruction) override;
    // The preview's live monitor: the plan shows where its threads are, and a click in the
    // plan's left margin sets or clears a breakpoint there (issue 15).
    void setMonitor(PlanMonitor* monitor);

    QListView* planView() const { return planView_; }
    PlanModel* planModel() const { return model_; }
    InstructionForm* form() const { return form_; }
    HelpPane* helpPane() const { return help_; }
    QComboBox* typeChooser() const { return type_; }
    CatalogMenu* addMenu() const { return addMenu_; }
    // The instruction the form shows (-1: none) and every selected one, in plan order.
    int currentInstruction() const;
    std::vector<int> selectedInstructions() const;

    QAction* addInstructionAction() const { return add_; }
    QAction* deleteInstructionAction() const { return delete_; }
    QAction* moveUpAction() const { return moveUp_; }
    QAction* moveDownAction() const { return moveDown_; }
    QAction* cutAction() const { return cut_; }
    QAction* copyAction() const { return copy_; }
    QAction* pasteAction() const { return paste_; }

protected:
    void refresh() override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    const Behavior* behavior() const;
    QString behaviorName() const;
    // Replaces the behavior in one undo step and selects `rows` of the new plan.
    void commit(Behavior changed, const QString& text, const std::vector<int>& rows, MergeKey key = 0);
    void select(const std::vector<int>& rows, int current, bool scroll = true);
    void showCurrent();
    void updateActions();

    void addInstruction(const QString& name);
    void changeInstruction(const QString& name);
    void editArgument(int argument, const QString& text);
    void changeType();
    void deleteSelected(const QString& text);
    void moveSelected(int delta);
    void copySelected();
    void paste();
    void insert(std::vector<Instruction> instructions, int at, const QString& text);
    void drop(const std::vector<int>& rows, int to);
    void popUpAddMenu();

    PlanModel* model_;
    QLabel* title_;
    QLabel* behaviorDiagnostics_;
    QComboBox* type_;
    QListView* planView_;
    InstructionForm* form_;
    HelpPane* help_;
    CatalogMenu* addMenu_;
    QAction* add_;
    QAction* delete_;
    QAction* moveUp_;
    QAction* moveDown_;
    QAction* cut_;
    QAction* copy_;
    QAction* paste_;
    PlanMonitor* monitor_ = nullptr;
    QString shownName_;
    std::optional<std::vector<int>> pendingSelection_;
    bool clipboardHasInstructions_ = false;
};

// The editor of interaction plans (thesis figures 4.9 and 4.10).
FeatureEditor* createBehaviorEditor(Document* document, QWidget* parent);

}  // namespace somod::editor
