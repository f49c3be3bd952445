#include "statemachineeditor.h"

#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "editorwidgets.h"

namespace somod::editor {
namespace {

enum StateColumn { stateName, stateX, stateY, stateEntry };
enum TransitionColumn { transitionFrom, transitionTo, transitionInteraction };
enum Field : MergeKey { xField, yField, entryField, fromField, toField, interactionField, fieldCount = 8 };
constexpr MergeKey initialKey = 1;
constexpr int visibleRows = 4;

// Each cell of each row is its own field: edits merge per cell.
MergeKey cellKey(int row, Field field)
{
    return fieldCount * (row + 1) + field;
}

const StateMachine& machineAt(const Document* document, int index)
{
    return document->object().stateMachines[static_cast<std::size_t>(index)];
}

bool hasState(const StateMachine& machine, const std::string& name)
{
    return std::any_of(machine.states.begin(), machine.states.end(), [&](const State& s) { return s.name == name; });
}

QStringList stateNames(const StateMachine& machine)
{
    QStringList names;
    for (const auto& state : machine.states)
        if (!names.contains(toQString(state.name)))
            names << toQString(state.name);
    return names;
}

QStringList selectableBehaviors(const SmartObject& object)
{
    QStringList names;
    for (const auto& behavior : object.behaviors)
        if (behaviorType(behavior) == BehaviorType::UserSelectable && !names.contains(toQString(behavior.name)))
            names << toQString(behavior.name);
    return names;
}

QTableWidget* createTable(const QStringList& headers)
{
    auto* table = new QTableWidget(0, static_cast<int>(headers.size()));
    table->setHorizontalHeaderLabels(headers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table->verticalHeader()->setDefaultSectionSize(NameChooser().sizeHint().height());
    table->setMinimumHeight(table->horizontalHeader()->sizeHint().height() +
                            visibleRows * table->verticalHeader()->defaultSectionSize() + 2 * table->frameWidth());
    return table;
}

}  // namespace

StateMachineEditor::StateMachineEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::StateMachine, parent),
      name_(createNameField(QStringLiteral("stateMachineName"))), initial_(new NameChooser(tr("(none)"))),
      states_(createTable({tr("Name"), tr("X"), tr("Y"), tr("Entry behavior")})),
      transitions_(createTable({tr("From"), tr("To"), tr("Interaction")})), addState_(new QPushButton(tr("Add state"))),
      removeState_(new QPushButton(tr("Remove state"))), addTransition_(new QPushButton(tr("Add transition"))),
      removeTransition_(new QPushButton(tr("Remove transition"))), diagnostics_(new DiagnosticsLabel)
{
    initial_->setObjectName(QStringLiteral("stateMachineInitial"));
    initial_->setToolTip(tr("The state the object is in when it is loaded"));
    states_->setObjectName(QStringLiteral("stateMachineStates"));
    const int numberWidth = NumberSpinBox(-1e6, 1e6, 1, 10).sizeHint().width();
    for (const int column : {stateX, stateY}) {
        states_->horizontalHeader()->setSectionResizeMode(column, QHeaderView::Fixed);
        states_->setColumnWidth(column, numberWidth);
    }
    transitions_->setObjectName(QStringLiteral("stateMachineTransitions"));
    transitions_->horizontalHeaderItem(transitionInteraction)
        ->setToolTip(tr("The user-selectable behavior that takes the object from one state to the other"));
    addState_->setObjectName(QStringLiteral("stateAdd"));
    removeState_->setObjectName(QStringLiteral("stateRemove"));
    addTransition_->setObjectName(QStringLiteral("transitionAdd"));
    removeTransition_->setObjectName(QStringLiteral("transitionRemove"));
    diagnostics_->setObjectName(QStringLiteral("stateMachineDiagnostics"));

    const auto group = [](const QString& title, QTableWidget* table, QPushButton* add, QPushButton* remove) {
        auto* box = new QGroupBox(title);
        auto* layout = new QVBoxLayout(box);
        layout->addWidget(table, 1);
        auto* buttons = new QHBoxLayout;
        buttons->addWidget(add);
        buttons->addWidget(remove);
        buttons->addStretch();
        layout->addLayout(buttons);
        return box;
    };
    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Initial state:"), initial_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addWidget(group(tr("States"), states_, addState_, removeState_), 1);
    layout->addWidget(group(tr("Transitions"), transitions_, addTransition_, removeTransition_), 1);

    connect(initial_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the initial state of %1"), initialKey,
             [&](StateMachine& m) { m.initialState = name.toStdString(); });
    });
    connect(addState_, &QPushButton::clicked, this, &StateMachineEditor::addState);
    connect(removeState_, &QPushButton::clicked, this, &StateMachineEditor::removeState);
    connect(addTransition_, &QPushButton::clicked, this, &StateMachineEditor::addTransition);
    connect(removeTransition_, &QPushButton::clicked, this, &StateMachineEditor::removeTransition);
    connect(states_, &QTableWidget::currentCellChanged, this, &StateMachineEditor::updateButtons);
    connect(transitions_, &QTableWidget::currentCellChanged, this, &StateMachineEditor::updateButtons);
}

StateMachineEditor::~StateMachineEditor()
{
    releaseCells(states_);
    releaseCells(transitions_);
}

template <typename Change>
void StateMachineEditor::edit(const QString& text, MergeKey key, Change&& change)
{
    if (refreshing() || index() < 0)
        return;
    editFeature<FeatureKind::StateMachine>(document(), index(),
                                           text.arg(toQString(machineAt(document(), index()).name)), key,
                                           std::forward<Change>(change));
}

void StateMachineEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        rebuildStates(0);
        rebuildTransitions(0);
        diagnostics_->showDiagnostics({});
        updateButtons();
        return;
    }
    const StateMachine& machine = machineAt(document(), index());
    const QStringList states = stateNames(machine);
    setTextIfChanged(name_, toQString(machine.name));
    initial_->setNames(states);
    initial_->setName(toQString(machine.initialState));

    const QStringList behaviors = featureNames(document()->object(), FeatureKind::Behavior);
    if (states_->rowCount() != static_cast<int>(machine.states.size()))
        rebuildStates(static_cast<int>(machine.states.size()));
    for (int row = 0; row < states_->rowCount(); ++row) {
        const State& state = machine.states[static_cast<std::size_t>(row)];
        auto* nameEdit = qobject_cast<QLineEdit*>(states_->cellWidget(row, stateName));
        if (!nameEdit->hasFocus() || !nameEdit->isModified())  // keep what is being typed
            setTextIfChanged(nameEdit, toQString(state.name));
        qobject_cast<NumberSpinBox*>(states_->cellWidget(row, stateX))->display(state.x);
        qobject_cast<NumberSpinBox*>(states_->cellWidget(row, stateY))->display(state.y);
        auto* entry = qobject_cast<NameChooser*>(states_->cellWidget(row, stateEntry));
        entry->setNames(behaviors);
        entry->setName(toQString(state.entryBehavior));
    }

    const QStringList interactions = selectableBehaviors(document()->object());
    if (transitions_->rowCount() != static_cast<int>(machine.transitions.size()))
        rebuildTransitions(static_cast<int>(machine.transitions.size()));
    for (int row = 0; row < transitions_->rowCount(); ++row) {
        const Transition& transition = machine.transitions[static_cast<std::size_t>(row)];
        const std::pair<int, const std::string*> ends[] = {{transitionFrom, &transition.from},
                                                           {transitionTo, &transition.to}};
        for (const auto& [column, end] : ends) {
            auto* chooser = qobject_cast<NameChooser*>(transitions_->cellWidget(row, column));
            chooser->setNames(states);
            chooser->setName(toQString(*end));
        }
        auto* interaction = qobject_cast<NameChooser*>(transitions_->cellWidget(row, transitionInteraction));
        interaction->setNames(interactions);
        interaction->setName(toQString(transition.interaction));
    }
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
    updateButtons();
}

// A state name is committed when its field loses focus, which also happens when the table
// lets go of the field (it is deleted later) or the editor is being destroyed (closing its
// window hides it): the fields let go of must make no edit.
void StateMachineEditor::releaseCells(QTableWidget* table)
{
    for (int row = 0; row < table->rowCount(); ++row)
        for (int column = 0; column < table->columnCount(); ++column)
            if (auto* cell = table->cellWidget(row, column)) {
                cell->disconnect(this);
                cell->removeEventFilter(this);
                for (auto* child : cell->findChildren<QWidget*>())
                    child->removeEventFilter(this);
            }
    table->setRowCount(0);
}

void StateMachineEditor::rebuildStates(int count)
{
    releaseCells(states_);
    states_->setRowCount(count);
    for (int row = 0; row < count; ++row) {
        auto* nameEdit = new QLineEdit;
        nameEdit->setObjectName(QStringLiteral("stateName%1").arg(row));
        nameEdit->setFrame(false);
        connect(nameEdit, &QLineEdit::editingFinished, this, [this, row, nameEdit] { renameState(row, nameEdit); });
        states_->setCellWidget(row, stateName, nameEdit);
        watchFocus(nameEdit, row, stateName);
        const std::pair<int, Field> coordinates[] = {{stateX, xField}, {stateY, yField}};
        for (const auto& [column, field] : coordinates) {
            auto* number = new NumberSpinBox(-1e6, 1e6, 6, 10);
            const auto name = column == stateX ? QStringLiteral("stateX%1") : QStringLiteral("stateY%1");
            number->setObjectName(name.arg(row));
            number->setFrame(false);
            connect(number, &QDoubleSpinBox::valueChanged, this, [this, row, column, field](double value) {
                edit(tr("Move a state of %1"), cellKey(row, field), [&](StateMachine& m) {
                    auto& state = m.states[static_cast<std::size_t>(row)];
                    (column == stateX ? state.x : state.y) = value;
                });
            });
            states_->setCellWidget(row, column, number);
            watchFocus(number, row, column);
        }
        auto* entry = new NameChooser(tr("(none)"));
        entry->setObjectName(QStringLiteral("stateEntry%1").arg(row));
        entry->setFrame(false);
        entry->setToolTip(tr("The behavior that runs when the object enters this state"));
        connect(entry, &NameChooser::nameEdited, this, [this, row](const QString& name) {
            edit(tr("Change the entry behavior of a state of %1"), cellKey(row, entryField), [&](StateMachine& m) {
                m.states[static_cast<std::size_t>(row)].entryBehavior = name.toStdString();
            });
        });
        states_->setCellWidget(row, stateEntry, entry);
        watchFocus(entry, row, stateEntry);
    }
}

void StateMachineEditor::rebuildTransitions(int count)
{
    releaseCells(transitions_);
    transitions_->setRowCount(count);
    const char* names[] = {"transitionFrom%1", "transitionTo%1", "transitionInteraction%1"};
    const Field fields[] = {fromField, toField, interactionField};
    for (int row = 0; row < count; ++row)
        for (int column = transitionFrom; column <= transitionInteraction; ++column) {
            auto* chooser = new NameChooser;
            chooser->setObjectName(QString::fromLatin1(names[column]).arg(row));
            chooser->setFrame(false);
            const Field field = fields[column];
            connect(chooser, &NameChooser::nameEdited, this, [this, row, field](const QString& name) {
                edit(tr("Change a transition of %1"), cellKey(row, field), [&](StateMachine& m) {
                    auto& transition = m.transitions[static_cast<std::size_t>(row)];
                    (field == fromField ? transition.from : field == toField ? transition.to : transition.interaction) =
                        name.toStdString();
                });
            });
            transitions_->setCellWidget(row, column, chooser);
            watchFocus(chooser, row, column);
        }
}

// A click into a cell's widget does not make its row current; the focus does. The widget
// covers its cell: the selected row's highlight shows in the row's number, not through the
// widget's edges and arrows.
void StateMachineEditor::watchFocus(QWidget* widget, int row, int column)
{
    widget->setAutoFillBackground(true);
    widget->setBackgroundRole(QPalette::Base);
    QList<QWidget*> watched = widget->findChildren<QWidget*>();
    watched << widget;
    for (auto* w : watched) {
        w->setProperty("cellRow", row);
        w->setProperty("cellColumn", column);
        w->installEventFilter(this);
    }
}

bool StateMachineEditor::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::FocusIn)
        if (auto* widget = qobject_cast<QWidget*>(watched); widget && widget->property("cellRow").isValid()) {
            auto* table = states_->isAncestorOf(widget) ? states_ : transitions_;
            table->setCurrentCell(widget->property("cellRow").toInt(), widget->property("cellColumn").toInt());
        }
    return FeatureEditor::eventFilter(watched, event);
}

// A state keeps its transitions and its place as the initial state when it is renamed
// (unless another state still has the old name).
void StateMachineEditor::renameState(int row, QLineEdit* nameEdit)
{
    const std::string name = nameEdit->text().toStdString();
    nameEdit->setModified(false);
    edit(tr("Rename a state of %1"), 0, [&](StateMachine& m) {
        if (row >= static_cast<int>(m.states.size()))
            return;
        auto& state = m.states[static_cast<std::size_t>(row)];
        const std::string old = state.name;
        state.name = name;
        if (old == name || hasState(m, old))
            return;
        if (m.initialState == old)
            m.initialState = name;
        for (auto& transition : m.transitions) {
            if (transition.from == old)
                transition.from = name;
            if (transition.to == old)
                transition.to = name;
        }
    });
}

void StateMachineEditor::addState()
{
    int added = -1;
    edit(tr("Add a state to %1"), 0, [&](StateMachine& m) {
        State state;
        state.name = "state";
        for (int n = 2; hasState(m, state.name); ++n)
            state.name = "state_" + std::to_string(n);
        if (!m.states.empty()) {
            state.x = m.states.back().x + 160;
            state.y = m.states.back().y;
        }
        if (m.initialState.empty())
            m.initialState = state.name;
        m.states.push_back(state);
        added = static_cast<int>(m.states.size()) - 1;
    });
    if (added >= 0 && added < states_->rowCount()) {
        states_->setCurrentCell(added, stateName);
        if (auto* nameEdit = qobject_cast<QLineEdit*>(states_->cellWidget(added, stateName))) {
            nameEdit->setFocus();
            nameEdit->selectAll();
        }
    }
}

// Removing a state removes its transitions; the initial state moves to the first one left.
void StateMachineEditor::removeState()
{
    const int row = states_->currentRow();
    if (index() < 0 || row < 0 || row >= static_cast<int>(machineAt(document(), index()).states.size()))
        return;
    edit(tr("Remove a state from %1"), 0, [&](StateMachine& m) {
        const std::string name = m.states[static_cast<std::size_t>(row)].name;
        m.states.erase(m.states.begin() + row);
        if (hasState(m, name))
            return;
        std::erase_if(m.transitions, [&](const Transition& t) { return t.from == name || t.to == name; });
        if (m.initialState == name)
            m.initialState = m.states.empty() ? std::string() : m.states.front().name;
    });
}

void StateMachineEditor::addTransition()
{
    if (index() < 0 || machineAt(document(), index()).states.empty())
        return;
    const QStringList interactions = selectableBehaviors(document()->object());
    const int current = states_->currentRow();
    int added = -1;
    edit(tr("Add a transition to %1"), 0, [&](StateMachine& m) {
        const bool chosen = current >= 0 && current < static_cast<int>(m.states.size());
        const auto from = chosen ? static_cast<std::size_t>(current) : 0;
        Transition transition;
        transition.from = m.states[from].name;
        transition.to = m.states[(from + 1) % m.states.size()].name;
        transition.interaction = interactions.isEmpty() ? std::string() : interactions.front().toStdString();
        m.transitions.push_back(transition);
        added = static_cast<int>(m.transitions.size()) - 1;
    });
    if (added >= 0 && added < transitions_->rowCount())
        transitions_->setCurrentCell(added, transitionFrom);
}

void StateMachineEditor::removeTransition()
{
    const int row = transitions_->currentRow();
    if (index() < 0 || row < 0 || row >= static_cast<int>(machineAt(document(), index()).transitions.size()))
        return;
    edit(tr("Remove a transition from %1"), 0,
         [&](StateMachine& m) { m.transitions.erase(m.transitions.begin() + row); });
}

void StateMachineEditor::updateButtons()
{
    const bool machine = index() >= 0;
    const int states = machine ? static_cast<int>(machineAt(document(), index()).states.size()) : 0;
    const int transitions = machine ? static_cast<int>(machineAt(document(), index()).transitions.size()) : 0;
    addState_->setEnabled(machine);
    removeState_->setEnabled(states_->currentRow() >= 0 && states_->currentRow() < states);
    addTransition_->setEnabled(states > 0);
    removeTransition_->setEnabled(transitions_->currentRow() >= 0 && transitions_->currentRow() < transitions);
}

}  // namespace somod::editor
