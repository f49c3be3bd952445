#include "instructionform.h"

#include <QComboBox>
#include <QCompleter>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSet>
#include <QStringListModel>
#include <QStyle>
#include <QPushButton>
#include <QVBoxLayout>

#include "helppane.h"
#include "planedits.h"
#include "somod/common/references.h"
#include "somod/common/numbers.h"

namespace somod::editor {
namespace {

constexpr int markSize = 16;

QString fromView(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QString kindTitle(ParamKind kind)
{
    switch (kind) {
    case ParamKind::Variable: return InstructionForm::tr("variable");
    case ParamKind::Value: return InstructionForm::tr("number");
    case ParamKind::Position: return InstructionForm::tr("position");
    case ParamKind::PositionList: return InstructionForm::tr("positions");
    case ParamKind::Gesture: return InstructionForm::tr("gesture");
    case ParamKind::Hand: return InstructionForm::tr("hand");
    case ParamKind::Part: return InstructionForm::tr("part");
    case ParamKind::Command: return InstructionForm::tr("command");
    case ParamKind::Behavior: return InstructionForm::tr("behavior");
    case ParamKind::Text: return InstructionForm::tr("text");
    }
    return {};
}

// The names a parameter may take: the object's features of its kind, each name once
// (positions and command lines share names).
QStringList choices(const ParamSpec* param, const SmartObject& object)
{
    if (!param)
        return {};
    if (param->kind == ParamKind::Hand)
        return {fromView(leftHandName), fromView(rightHandName)};
    QStringList list;
    if (const auto kind = namedFeature(param->kind)) {
        QSet<QString> seen;
        for (std::size_t i = 0; i < featureCount(object, *kind); ++i) {
            const auto name = QString::fromStdString(featureName(object, *kind, i));
            if (!seen.contains(name)) {
                seen.insert(name);
                list << name;
            }
        }
    }
    return list;
}

// A number field that reads and writes numbers as the files do.
class NumberBox final : public QDoubleSpinBox {
public:
    NumberBox()
    {
        setDecimals(9);
        setRange(-1e12, 1e12);
        setAccelerated(true);
    }
    QString textFromValue(double value) const override { return QString::fromStdString(formatShortestNumber(value)); }
    double valueFromText(const QString& text) const override { return parseNumber(text.trimmed().toStdString()).value; }
    QValidator::State validate(QString& text, int&) const override
    {
        if (parseNumber(text.trimmed().toStdString()).ok())
            return QValidator::Acceptable;
        for (const QChar c : text)
            if (!c.isDigit() && !QStringLiteral("+-.eE ").contains(c))
                return QValidator::Invalid;
        return QValidator::Intermediate;  // on the way to a number: "-", "1.", "2e"
    }
};

// Completes the last name of a comma-separated list.
class ListCompleter final : public QCompleter {
public:
    using QCompleter::QCompleter;
    QStringList splitPath(const QString& path) const override { return {path.section(',', -1).trimmed()}; }
    QString pathFromIndex(const QModelIndex& index) const override
    {
        const auto* edit = qobject_cast<const QLineEdit*>(widget());
        const QString text = edit ? edit->text() : QString();
        return text.left(text.lastIndexOf(',') + 1) + QCompleter::pathFromIndex(index);
    }
};

void showMarks(QLabel* mark, const std::vector<const InstructionMark*>& marks)
{
    QStringList lines;
    bool error = false;
    for (const auto* m : marks) {
        lines << m->message;
        error = error || m->error;
    }
    if (lines.isEmpty()) {
        mark->clear();
        mark->setToolTip({});
        return;
    }
    const auto icon = mark->style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning);
    mark->setPixmap(icon.pixmap(markSize, markSize));
    mark->setToolTip(lines.join('\n'));
}

QLabel* newMark()
{
    auto* mark = new QLabel;
    mark->setFixedSize(markSize, markSize);
    return mark;
}

}  // namespace

CatalogMenu::CatalogMenu(const QString& objectName, QWidget* parent) : QMenu(parent)
{
    setObjectName(objectName);
    using G = InstructionGroup;
    for (const auto group : {G::User, G::Variables, G::Object, G::Flow, G::BehaviorType, G::Extension}) {
        QMenu* submenu = addMenu(groupTitle(group));
        submenu->setObjectName(objectName + "_" + fromView(toString(group)).remove(' '));
        submenu->setToolTipsVisible(true);
        for (const auto& spec : Catalog::instance().instructions()) {
            if (spec.group != group)
                continue;
            QStringList params;
            for (const auto& param : spec.params)
                params << (param.optional ? "[" + fromView(param.name) + "]" : fromView(param.name));
            const QString name = fromView(spec.name);
            // After a tab, Qt shows the parameters in the shortcut column.
            QAction* action = submenu->addAction(params.isEmpty() ? name : name + "\t" + params.join(' '));
            action->setData(name);
            action->setObjectName("instruction_" + name);
            action->setToolTip(helpHtml(spec.help));
        }
    }
    // Submenus pass their triggers and hovers on to this menu.
    connect(this, &QMenu::triggered, this, [this](QAction* action) {
        if (!action->data().toString().isEmpty())
            emit instructionChosen(action->data().toString());
    });
    connect(this, &QMenu::hovered, this, [this](QAction* action) { emit instructionHovered(action->data().toString()); });
    connect(this, &QMenu::aboutToHide, this, [this] { emit instructionHovered({}); });
}

QString diagnosticHtml(bool error, const QString& message)
{
    return QString("<span style='color:%1'><b>%2</b></span> %3")
        .arg(error ? "#c62828" : "#b26a00", error ? InstructionForm::tr("Error:") : InstructionForm::tr("Warning:"),
             message.toHtmlEscaped());
}

QString CatalogMenu::groupTitle(InstructionGroup group)
{
    switch (group) {
    case InstructionGroup::User: return tr("User");
    case InstructionGroup::Variables: return tr("Variables");
    case InstructionGroup::Object: return tr("Object");
    case InstructionGroup::Flow: return tr("Flow");
    case InstructionGroup::BehaviorType: return tr("Behavior type");
    case InstructionGroup::Extension: return tr("Extensions");
    }
    return {};
}

InstructionForm::InstructionForm(QWidget* parent)
    : QWidget(parent), instructionButton_(new QPushButton), menu_(new CatalogMenu("instructionMenu", this)),
      grid_(new QGridLayout), noParameters_(new QLabel(tr("No parameters."))), diagnostics_(new QLabel)
{
    instructionButton_->setObjectName("instructionMenuButton");
    instructionButton_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    instructionButton_->setMenu(menu_);
    instructionButton_->setToolTip(tr("Choose the instruction from the catalog"));
    noParameters_->setObjectName("noParameters");
    noParameters_->setEnabled(false);
    diagnostics_->setObjectName("instructionDiagnostics");
    diagnostics_->setWordWrap(true);
    diagnostics_->setTextFormat(Qt::RichText);
    diagnostics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    diagnostics_->hide();

    auto* instructionMark = newMark();
    instructionMark->setObjectName("instructionMark");
    grid_->addWidget(new QLabel(tr("Instruction:")), 0, 0);
    grid_->addWidget(instructionButton_, 0, 1);
    grid_->addWidget(instructionMark, 0, 2);
    grid_->setColumnStretch(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(grid_);
    layout->addWidget(noParameters_);
    layout->addWidget(diagnostics_);
    connect(menu_, &CatalogMenu::instructionChosen, this, &InstructionForm::instructionChosen);
}

QWidget* InstructionForm::parameterEditor(int argument) const
{
    return argument >= 0 && argument < parameterCount() ? rows_[static_cast<std::size_t>(argument)].editor : nullptr;
}

void InstructionForm::setInstruction(const Instruction* instruction, const SmartObject& object,
                                     const std::vector<InstructionMark>& marks)
{
    const InstructionSpec* spec = instruction ? findInstruction(instruction->name) : nullptr;
    const QString name = instruction ? QString::fromStdString(instruction->name) : QString();
    const std::size_t count =
        instruction ? std::max(spec ? spec->params.size() : std::size_t{0}, instruction->args.size()) : 0;
    if (!built_ || name != builtFor_ || count != rows_.size())
        rebuild(spec, count);
    builtFor_ = name;
    instructionButton_->setText(instruction ? name : tr("Choose..."));
    QFont font = instructionButton_->font();
    font.setBold(instruction != nullptr);
    instructionButton_->setFont(font);
    noParameters_->setVisible(instruction && count == 0);

    std::vector<const InstructionMark*> general;
    for (const auto& mark : marks)
        if (mark.argument < 0 || mark.argument >= static_cast<int>(rows_.size()))
            general.push_back(&mark);
    showMarks(findChild<QLabel*>("instructionMark"), general);
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        const auto& row = rows_[i];
        showChoices(row, choices(row.param, object));
        showValue(row, i < instruction->args.size() ? QString::fromStdString(instruction->args[i].text) : QString());
        std::vector<const InstructionMark*> own;
        for (const auto& mark : marks)
            if (mark.argument == static_cast<int>(i))
                own.push_back(&mark);
        showMarks(row.mark, own);
    }

    QStringList lines;
    for (const auto& mark : marks)
        lines << diagnosticHtml(mark.error, mark.message);
    diagnostics_->setText(lines.join("<br>"));
    diagnostics_->setVisible(!lines.isEmpty());
}

void InstructionForm::rebuild(const InstructionSpec* spec, std::size_t count)
{
    // Widgets go later: the one being typed in may be what asked for this.
    for (const auto& row : rows_)
        for (QWidget* widget : {static_cast<QWidget*>(row.label), row.editor, static_cast<QWidget*>(row.mark)}) {
            grid_->removeWidget(widget);
            widget->hide();
            widget->deleteLater();
        }
    rows_.clear();
    for (std::size_t i = 0; i < count; ++i) {
        Row row;
        row.param = spec && i < spec->params.size() ? &spec->params[i] : nullptr;
        QString title = tr("extra");
        QString note = tr("A parameter %1 does not take").arg(spec ? fromView(spec->name) : tr("this instruction"));
        if (row.param) {
            title = QString("%1 (%2)").arg(fromView(row.param->name), kindTitle(row.param->kind));
            note = kindTitle(row.param->kind);
            if (row.param->kind == ParamKind::PositionList)
                note = tr("position names separated by commas");
            if (row.param->optional)
                note += tr("; may be left empty");
            if (row.param->returnValue)
                note += tr("; a result, which UseIndex leaves alone");
        }
        const int argument = static_cast<int>(i);
        row.label = new QLabel(title + ":");
        row.label->setObjectName(QString("param%1Label").arg(argument));
        row.editor = createEditor(argument, row.param);
        row.editor->setObjectName(QString("param%1").arg(argument));
        row.label->setToolTip(note);
        row.editor->setToolTip(note);
        row.label->setBuddy(row.editor);
        row.mark = newMark();
        row.mark->setObjectName(QString("param%1Mark").arg(argument));
        grid_->addWidget(row.label, argument + 1, 0);
        grid_->addWidget(row.editor, argument + 1, 1);
        grid_->addWidget(row.mark, argument + 1, 2);
        rows_.push_back(row);
    }
    // Tab goes from the instruction through its parameters in order.
    QWidget* previous = instructionButton_;
    for (const auto& row : rows_) {
        setTabOrder(previous, row.editor);
        previous = row.editor;
    }
    built_ = true;
}

QWidget* InstructionForm::createEditor(int argument, const ParamSpec* param)
{
    const ParamKind kind = param ? param->kind : ParamKind::Text;
    if (kind == ParamKind::Value) {
        auto* box = new NumberBox;
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, argument](double value) {
            emit argumentEdited(argument, QString::fromStdString(formatLegacyNumber(value)));
        });
        return box;
    }
    if (kind == ParamKind::Text || kind == ParamKind::PositionList) {
        auto* edit = new QLineEdit;
        edit->setPlaceholderText(kindTitle(kind));
        if (kind == ParamKind::PositionList) {
            auto* completer = new ListCompleter(new QStringListModel(edit), edit);
            completer->setCaseSensitivity(Qt::CaseInsensitive);
            completer->setFilterMode(Qt::MatchContains);
            edit->setCompleter(completer);
        }
        connect(edit, &QLineEdit::textChanged, this,
                [this, argument](const QString& text) { emit argumentEdited(argument, text); });
        return edit;
    }
    auto* combo = new QComboBox;
    combo->setEditable(true);
    combo->setInsertPolicy(QComboBox::NoInsert);
    combo->lineEdit()->setPlaceholderText(param && param->optional ? tr("none") : kindTitle(kind));
    auto* completer = new QCompleter(combo->model(), combo);
    completer->setCaseSensitivity(Qt::CaseInsensitive);
    completer->setFilterMode(Qt::MatchContains);
    completer->setCompletionMode(QCompleter::PopupCompletion);
    combo->setCompleter(completer);
    connect(combo, &QComboBox::currentTextChanged, this,
            [this, argument](const QString& text) { emit argumentEdited(argument, text); });
    return combo;
}

void InstructionForm::showChoices(const Row& row, const QStringList& items)
{
    if (auto* combo = qobject_cast<QComboBox*>(row.editor)) {
        QStringList shown;
        for (int item = 0; item < combo->count(); ++item)
            shown << combo->itemText(item);
        if (items == shown)
            return;
        const QSignalBlocker blocker(combo);
        const QString text = combo->currentText();
        combo->clear();
        combo->addItems(items);
        combo->setCurrentIndex(combo->findText(text, Qt::MatchExactly | Qt::MatchCaseSensitive));
        combo->setEditText(text);
    } else if (auto* edit = qobject_cast<QLineEdit*>(row.editor); edit && edit->completer()) {
        auto* model = qobject_cast<QStringListModel*>(edit->completer()->model());
        if (model && model->stringList() != items)
            model->setStringList(items);
    }
}

void InstructionForm::showValue(const Row& row, const QString& text)
{
    const QSignalBlocker blocker(row.editor);
    if (auto* box = dynamic_cast<NumberBox*>(row.editor)) {
        const auto parsed = parseNumber(text.toStdString());
        const double value = parsed.ok() ? parsed.value : 0;
        if (box->value() != value || box->text().isEmpty())
            box->setValue(value);
    } else if (auto* edit = qobject_cast<QLineEdit*>(row.editor)) {
        if (edit->text() != text)
            edit->setText(text);
    } else if (auto* combo = qobject_cast<QComboBox*>(row.editor)) {
        if (combo->currentText() != text) {
            combo->setCurrentIndex(combo->findText(text, Qt::MatchExactly | Qt::MatchCaseSensitive));
            combo->setEditText(text);
        }
    }
}

}  // namespace somod::editor
