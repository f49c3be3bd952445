#include "behavioreditor.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListView>
#include <QMimeData>
#include <QMouseEvent>
#include <QPushButton>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "../edits.h"
#include "../planmonitor.h"
#include "helppane.h"
#include "instructionform.h"
#include "planedits.h"
#include "planmodel.h"

namespace somod::editor {
namespace {

QString typeTitle(BehaviorType type)
{
    switch (type) {
    case BehaviorType::UserSelectable: return BehaviorEditor::tr("User selectable");
    case BehaviorType::Private: return BehaviorEditor::tr("Private");
    case BehaviorType::ObjectControl: return BehaviorEditor::tr("Object control");
    }
    return {};
}

}  // namespace

BehaviorEditor::BehaviorEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Behavior, parent), model_(new PlanModel(document, this)),
      title_(new QLabel), behaviorDiagnostics_(new QLabel), type_(new QComboBox), planView_(new QListView),
      form_(new InstructionForm), help_(new HelpPane), addMenu_(new CatalogMenu("addInstructionMenu", this))
{
    title_->setObjectName("behaviorTitle");
    QFont titleFont = title_->font();
    titleFont.setBold(true);
    title_->setFont(titleFont);
    behaviorDiagnostics_->setObjectName("behaviorDiagnostics");
    behaviorDiagnostics_->setWordWrap(true);
    behaviorDiagnostics_->setTextFormat(Qt::RichText);
    behaviorDiagnostics_->hide();
    type_->setObjectName("behaviorType");
    for (const auto type : {BehaviorType::UserSelectable, BehaviorType::Private, BehaviorType::ObjectControl})
        type_->addItem(typeTitle(type), static_cast<int>(type));
    type_->setToolTip(tr("User selectable behaviors are offered to users; private ones are only called by other "
                         "behaviors; object control behaviors run all the time from the moment the object is loaded."));

    planView_->setObjectName("planView");
    planView_->setModel(model_);
    planView_->setItemDelegate(new PlanDelegate(planView_));
    planView_->viewport()->installEventFilter(this);
    planView_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    planView_->setDragDropMode(QAbstractItemView::DragDrop);
    planView_->setDefaultDropAction(Qt::MoveAction);
    planView_->setDropIndicatorShown(true);
    planView_->setContextMenuPolicy(Qt::ActionsContextMenu);

    // The plan's shortcuts act where the plan is, not while typing a parameter.
    const auto make = [this](const QString& text, const QKeySequence& key, const QString& icon, const QString& name,
                             auto slot) {
        auto* action = new QAction(QIcon::fromTheme(icon), text, this);
        action->setObjectName(name + "Action");
        action->setShortcut(key);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        action->setToolTip(QString("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
        planView_->addAction(action);
        connect(action, &QAction::triggered, this, slot);
        return action;
    };
    add_ = make(tr("Add"), QKeySequence(Qt::Key_Insert), "list-add", "addInstruction", [this] { popUpAddMenu(); });
    add_->setMenu(addMenu_);
    add_->setToolTip(tr("Add an instruction after the selected one (Insert)"));
    delete_ = make(tr("Delete"), QKeySequence::Delete, "edit-delete", "deleteInstruction", [this] {
        deleteSelected(tr("Delete %n instruction(s) from %1", nullptr, static_cast<int>(selectedInstructions().size()))
                           .arg(behaviorName()));
    });
    moveUp_ = make(tr("Up"), QKeySequence(Qt::ALT | Qt::Key_Up), "go-up", "moveInstructionUp",
                   [this] { moveSelected(-1); });
    moveDown_ = make(tr("Down"), QKeySequence(Qt::ALT | Qt::Key_Down), "go-down", "moveInstructionDown",
                     [this] { moveSelected(1); });
    auto* separator = new QAction(this);
    separator->setSeparator(true);
    planView_->addAction(separator);
    cut_ = make(tr("Cut"), QKeySequence::Cut, "edit-cut", "cutInstructions", [this] {
        copySelected();
        deleteSelected(tr("Cut %n instruction(s) from %1", nullptr, static_cast<int>(selectedInstructions().size()))
                           .arg(behaviorName()));
    });
    copy_ = make(tr("Copy"), QKeySequence::Copy, "edit-copy", "copyInstructions", [this] { copySelected(); });
    paste_ = make(tr("Paste"), QKeySequence::Paste, "edit-paste", "pasteInstructions", [this] { paste(); });

    auto* buttons = new QHBoxLayout;
    for (auto* action : {add_, delete_, moveUp_, moveDown_, cut_, copy_, paste_}) {
        if (action == cut_)
            buttons->addSpacing(12);
        auto* button = new QToolButton;
        button->setDefaultAction(action);
        button->setObjectName(action->objectName().chopped(static_cast<qsizetype>(qstrlen("Action"))));
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        if (action == add_)
            button->setPopupMode(QToolButton::InstantPopup);
        buttons->addWidget(button);
    }
    buttons->addStretch();

    auto* header = new QHBoxLayout;
    header->addWidget(title_, 1);
    auto* typeLabel = new QLabel(tr("&Type:"));
    typeLabel->setBuddy(type_);
    header->addWidget(typeLabel);
    header->addWidget(type_);

    auto* planPanel = new QWidget;
    auto* planLayout = new QVBoxLayout(planPanel);
    planLayout->setContentsMargins(0, 0, 0, 0);
    planLayout->addWidget(planView_);
    planLayout->addLayout(buttons);
    auto* helpBox = new QGroupBox(tr("Help"));
    auto* helpLayout = new QVBoxLayout(helpBox);
    helpLayout->addWidget(help_);
    auto* formPanel = new QWidget;
    auto* formLayout = new QVBoxLayout(formPanel);
    formLayout->setContentsMargins(0, 0, 0, 0);
    formLayout->addWidget(form_);
    formLayout->addWidget(helpBox, 1);
    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->setObjectName("behaviorSplitter");
    splitter->setChildrenCollapsible(false);
    splitter->addWidget(planPanel);
    splitter->addWidget(formPanel);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);
    formPanel->setMinimumWidth(260);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(header);
    layout->addWidget(behaviorDiagnostics_);
    layout->addWidget(splitter, 1);

    // Tab: the plan, the instruction and its parameters, the help, then the type.
    setTabOrder(planView_, form_->instructionButton());
    setTabOrder(form_->instructionButton(), help_);
    setTabOrder(help_, type_);

    const auto showHelp = [this](const QString& hovered) {
        const int row = currentInstruction();
        help_->showInstruction(!hovered.isEmpty() ? hovered
                               : row >= 0 ? model_->index(row).data(PlanModel::NameRole).toString()
                                          : QString());
    };
    connect(addMenu_, &CatalogMenu::instructionHovered, this, showHelp);
    connect(form_->instructionMenu(), &CatalogMenu::instructionHovered, this, showHelp);
    connect(addMenu_, &CatalogMenu::instructionChosen, this, &BehaviorEditor::addInstruction);
    connect(form_, &InstructionForm::instructionChosen, this, &BehaviorEditor::changeInstruction);
    connect(form_, &InstructionForm::argumentEdited, this, &BehaviorEditor::editArgument);
    connect(type_, &QComboBox::currentIndexChanged, this, [this] {
        if (!refreshing())
            changeType();
    });
    connect(planView_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this] {
        showCurrent();
        updateActions();
    });
    connect(planView_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &BehaviorEditor::updateActions);
    connect(model_, &PlanModel::moveRequested, this, &BehaviorEditor::drop);
    connect(model_, &PlanModel::insertRequested, this, [this](const std::vector<Instruction>& instructions, int row) {
        insert(instructions, row,
               tr("Drop %n instruction(s) into %1", nullptr, static_cast<int>(instructions.size())).arg(behaviorName()));
    });
    connect(QGuiApplication::clipboard(), &QClipboard::dataChanged, this, [this] {
        clipboardHasInstructions_ = mayHoldInstructions(QGuiApplication::clipboard()->mimeData());
        updateActions();
    });
    clipboardHasInstructions_ = mayHoldInstructions(QGuiApplication::clipboard()->mimeData());
}

void BehaviorEditor::selectInstruction(int instruction)
{
    select({instruction}, instruction);
    planView_->setFocus();
}

int BehaviorEditor::currentInstruction() const
{
    const auto current = planView_->currentIndex();
    return current.isValid() ? current.row() : -1;
}

std::vector<int> BehaviorEditor::selectedInstructions() const
{
    std::vector<int> rows;
    for (const auto& index : planView_->selectionModel()->selectedRows())
        rows.push_back(index.row());
    std::sort(rows.begin(), rows.end());
    return rows;
}

const Behavior* BehaviorEditor::behavior() const
{
    const auto& behaviors = document()->object().behaviors;
    return index() >= 0 && index() < static_cast<int>(behaviors.size())
               ? &behaviors[static_cast<std::size_t>(index())]
               : nullptr;
}

QString BehaviorEditor::behaviorName() const
{
    const Behavior* shown = behavior();
    return shown ? QString::fromStdString(shown->name) : QString();
}

void BehaviorEditor::refresh()
{
    const Behavior* shown = behavior();
    const QString name = behaviorName();
    // The same behavior keeps its selection, also when it moved in the list or was renamed.
    const bool same = shown && model_->behavior() >= 0 && (model_->behavior() == index() || name == shownName_);
    std::vector<int> rows = same ? selectedInstructions() : std::vector<int>{};
    int current = same ? currentInstruction() : 0;
    // A refresh after an edit elsewhere (new diagnostics) leaves the view where the user scrolled it.
    const bool scroll = !same || pendingSelection_;
    if (pendingSelection_) {
        rows = *pendingSelection_;
        current = rows.empty() ? -1 : rows.front();
        pendingSelection_.reset();
    }
    model_->load(index());
    shownName_ = name;
    title_->setText(shown ? tr("Behavior %1").arg(name) : tr("No behavior selected"));
    {
        const QSignalBlocker blocker(type_);
        type_->setCurrentIndex(shown ? type_->findData(static_cast<int>(behaviorType(*shown))) : 0);
    }
    QStringList general;
    const auto& diagnostics = document()->diagnostics();
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        const auto& a = diagnostics[i].subject;
        if (shown && a.kind == FeatureKind::Behavior && a.index == index() && a.instruction < 0)
            general << diagnosticHtml(diagnostics[i].severity == Severity::Error,
                                      QString::fromStdString(diagnostics[i].message));
    }
    behaviorDiagnostics_->setText(general.join("<br>"));
    behaviorDiagnostics_->setVisible(!general.isEmpty());
    select(rows, current, scroll);
    showCurrent();
    updateActions();
}

void BehaviorEditor::commit(Behavior changed, const QString& text, const std::vector<int>& rows, MergeKey key)
{
    if (index() < 0)
        return;
    pendingSelection_ = rows;
    changeFeature<FeatureKind::Behavior>(document(), index(), std::move(changed), text, key);
    if (pendingSelection_) {  // nothing changed, so no refresh came to take it
        pendingSelection_.reset();
        select(rows, rows.empty() ? -1 : rows.front());
    }
}

void BehaviorEditor::select(const std::vector<int>& wanted, int current, bool scroll)
{
    auto* selection = planView_->selectionModel();
    const int count = model_->rowCount();
    if (count == 0) {
        selection->clear();
        return;
    }
    std::vector<int> rows;
    std::copy_if(wanted.begin(), wanted.end(), std::back_inserter(rows),
                 [count](int row) { return row >= 0 && row < count; });
    if (current < 0 || current >= count)
        current = rows.empty() ? std::clamp(current, 0, count - 1) : rows.front();
    if (rows.empty())
        rows.push_back(current);
    QItemSelection items;
    for (const int row : rows)
        items.select(model_->index(row), model_->index(row));
    selection->setCurrentIndex(model_->index(current), QItemSelectionModel::NoUpdate);
    selection->select(items, QItemSelectionModel::ClearAndSelect);
    if (scroll)
        planView_->scrollTo(model_->index(current));
}

void BehaviorEditor::showCurrent()
{
    const int row = currentInstruction();
    const auto& plan = model_->plan();
    const Instruction* instruction =
        row >= 0 && row < static_cast<int>(plan.size()) ? &plan[static_cast<std::size_t>(row)] : nullptr;
    form_->setInstruction(instruction, document()->object(), model_->marks(row));
    help_->showInstruction(instruction ? QString::fromStdString(instruction->name) : QString());
}

void BehaviorEditor::updateActions()
{
    const bool shown = behavior() != nullptr;
    const auto rows = selectedInstructions();
    const int count = model_->rowCount();
    const bool any = shown && !rows.empty();
    add_->setEnabled(shown);
    delete_->setEnabled(any);
    cut_->setEnabled(any);
    copy_->setEnabled(any);
    moveUp_->setEnabled(any && rows.front() > 0);
    moveDown_->setEnabled(any && rows.back() < count - 1);
    paste_->setEnabled(shown && clipboardHasInstructions_);
}

void BehaviorEditor::popUpAddMenu()
{
    const QRect rect = planView_->visualRect(planView_->currentIndex());
    const QPoint at = rect.isValid() ? rect.bottomLeft() : QPoint(0, 0);
    addMenu_->popup(planView_->viewport()->mapToGlobal(at));
}

FeatureEditor* createBehaviorEditor(Document* document, QWidget* parent)
{
    return new BehaviorEditor(document, parent);
}

void BehaviorEditor::setMonitor(PlanMonitor* monitor)
{
    monitor_ = monitor;
    model_->setMonitor(monitor);
}

// A press in the gutter sets or clears a breakpoint on its row, and selects nothing.
bool BehaviorEditor::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == planView_->viewport() && monitor_ && model_->behavior() >= 0 &&
        (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonDblClick)) {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        const QModelIndex index = planView_->indexAt(mouse->position().toPoint());
        if (mouse->button() == Qt::LeftButton && index.isValid() &&
            mouse->position().x() < PlanDelegate::gutterWidth(planView_)) {
            if (event->type() == QEvent::MouseButtonPress)
                monitor_->toggleBreakpoint(model_->behavior(), index.row());
            return true;
        }
    }
    return FeatureEditor::eventFilter(watched, event);
}

}  // namespace somod::editor
