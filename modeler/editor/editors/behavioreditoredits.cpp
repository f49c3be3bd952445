// What the behavior editor's menus, buttons, shortcuts, form and drops do to the plan: each
// builds the new behavior with planedits.h and commits it as one undo step.
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <algorithm>

#include "behavioreditor.h"
#include "planedits.h"
#include "planmodel.h"

namespace somod::editor {
namespace {

// Typing in one parameter of one instruction is one undo step.
MergeKey argumentKey(int row, int argument)
{
    return 1 + row * 64 + argument;
}

QString fromView(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

}  // namespace

void BehaviorEditor::addInstruction(const QString& name)
{
    const InstructionSpec* spec = findInstruction(name.toStdString());
    const Behavior* shown = behavior();
    if (!spec || !shown)
        return;
    const auto rows = selectedInstructions();
    const int at = !rows.empty() ? rows.back() + 1 : static_cast<int>(shown->plan.size());
    insert(instructionsToAdd(*spec, document()->object(), shown->name), at,
           tr("Add %1 to %2").arg(name, behaviorName()));
    // An If comes with its EndIf; the If is the one to fill in.
    select({at}, at);
}

void BehaviorEditor::changeInstruction(const QString& name)
{
    const InstructionSpec* spec = findInstruction(name.toStdString());
    const Behavior* shown = behavior();
    const int row = currentInstruction();
    if (!spec || !shown)
        return;
    if (row < 0 || row >= static_cast<int>(shown->plan.size())) {
        addInstruction(name);  // an empty plan: choosing an instruction adds it
        return;
    }
    Behavior changed = *shown;
    auto& instruction = changed.plan[static_cast<std::size_t>(row)];
    const QString old = QString::fromStdString(instruction.name);
    instruction = changedInstruction(instruction, *spec, document()->object(), shown->name);
    commit(std::move(changed), tr("Change %1 to %2 in %3").arg(old, name, behaviorName()), {row});
}

void BehaviorEditor::editArgument(int argument, const QString& text)
{
    const Behavior* shown = behavior();
    const int row = currentInstruction();
    if (refreshing() || !shown || row < 0 || row >= static_cast<int>(shown->plan.size()))
        return;
    Behavior changed = *shown;
    auto& instruction = changed.plan[static_cast<std::size_t>(row)];
    setArgument(instruction, argument, text.toStdString());
    const InstructionSpec* spec = findInstruction(instruction.name);
    const QString param = spec && argument < static_cast<int>(spec->params.size())
                              ? fromView(spec->params[static_cast<std::size_t>(argument)].name)
                              : tr("parameter %1").arg(argument + 1);
    commit(std::move(changed),
           tr("Set %1 of %2 in %3").arg(param, QString::fromStdString(instruction.name), behaviorName()), {row},
           argumentKey(row, argument));
}

void BehaviorEditor::changeType()
{
    const Behavior* shown = behavior();
    if (!shown)
        return;
    const auto type = static_cast<BehaviorType>(type_->currentData().toInt());
    Behavior changed = *shown;
    const auto moved = setBehaviorType(changed.plan, type);
    std::vector<int> rows;
    for (const int row : selectedInstructions())
        if (moved[static_cast<std::size_t>(row)] >= 0)
            rows.push_back(moved[static_cast<std::size_t>(row)]);
    std::sort(rows.begin(), rows.end());
    QString text;
    switch (type) {
    case BehaviorType::UserSelectable: text = tr("Make %1 user selectable"); break;
    case BehaviorType::Private: text = tr("Make %1 private"); break;
    case BehaviorType::ObjectControl: text = tr("Make %1 object control"); break;
    }
    commit(std::move(changed), text.arg(behaviorName()), rows);
}

void BehaviorEditor::deleteSelected(const QString& text)
{
    const Behavior* shown = behavior();
    const auto rows = selectedInstructions();
    if (!shown || rows.empty())
        return;
    Behavior changed = *shown;
    removeRows(changed.plan, rows);
    const int next = std::min(rows.front(), static_cast<int>(changed.plan.size()) - 1);
    commit(std::move(changed), text, next >= 0 ? std::vector<int>{next} : std::vector<int>{});
}

void BehaviorEditor::moveSelected(int delta)
{
    const Behavior* shown = behavior();
    const auto rows = selectedInstructions();
    if (!shown || rows.empty())
        return;
    Behavior changed = *shown;
    const auto moved = shiftRows(changed.plan, rows, delta);
    if (moved == rows)
        return;
    commit(std::move(changed),
           (delta < 0 ? tr("Move %n instruction(s) up in %1", nullptr, static_cast<int>(rows.size()))
                      : tr("Move %n instruction(s) down in %1", nullptr, static_cast<int>(rows.size())))
               .arg(behaviorName()),
           moved);
}

void BehaviorEditor::copySelected()
{
    const auto rows = selectedInstructions();
    if (rows.empty())
        return;
    QGuiApplication::clipboard()->setMimeData(instructionsMimeData(instructionsAt(model_->plan(), rows)));
}

void BehaviorEditor::paste()
{
    const Behavior* shown = behavior();
    if (!shown)
        return;
    auto instructions = instructionsFromMimeData(QGuiApplication::clipboard()->mimeData());
    if (!instructions) {
        QApplication::beep();
        return;
    }
    const auto rows = selectedInstructions();
    const int at = !rows.empty() ? rows.back() + 1 : static_cast<int>(shown->plan.size());
    const auto count = static_cast<int>(instructions->size());
    insert(std::move(*instructions), at, tr("Paste %n instruction(s) into %1", nullptr, count).arg(behaviorName()));
}

void BehaviorEditor::insert(std::vector<Instruction> instructions, int at, const QString& text)
{
    const Behavior* shown = behavior();
    if (!shown || instructions.empty())
        return;
    Behavior changed = *shown;
    const auto rows = insertRows(changed.plan, at, std::move(instructions));
    commit(std::move(changed), text, rows);
}

void BehaviorEditor::drop(const std::vector<int>& rows, int to)
{
    const Behavior* shown = behavior();
    if (!shown)
        return;
    Behavior changed = *shown;
    const auto moved = moveRows(changed.plan, rows, to);
    if (changed == *shown) {
        select(moved, moved.empty() ? -1 : moved.front());
        return;
    }
    commit(std::move(changed),
           tr("Move %n instruction(s) in %1", nullptr, static_cast<int>(rows.size())).arg(behaviorName()), moved);
}

}  // namespace somod::editor
