#include "planmodel.h"

#include <QApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>
#include <QPainter>
#include <QStyle>
#include <algorithm>

#include "../planmonitor.h"
#include "planedits.h"
#include "somod/common/planblocks.h"

namespace somod::editor {
namespace {

constexpr int margin = 4;

// Where a row of this plan came from: the program, the document and the behavior.
QString sourceOf(const Document* document, int behavior)
{
    return QString("%1:%2:%3")
        .arg(QCoreApplication::applicationPid())
        .arg(reinterpret_cast<quintptr>(document))
        .arg(behavior);
}

QString argumentsText(const Instruction& instruction)
{
    QStringList args;
    for (const auto& arg : instruction.args)
        args << QString::fromStdString(arg.text);
    return args.join(' ');
}

// The widest catalog name, so that the parameters of a block line up as in a .so file.
int nameColumnWidth(const QFontMetrics& bold)
{
    int widest = 0;
    for (const auto& spec : Catalog::instance().instructions())
        widest = std::max(widest, bold.horizontalAdvance(QString::fromUtf8(spec.name.data(),
                                                                          static_cast<qsizetype>(spec.name.size()))));
    return widest;
}

struct RowLayout {
    int icon = 16;
    int number = 0;
    int indent = 0;
    int nameColumn = 0;
    int space = 0;
};

RowLayout rowLayout(const QStyleOptionViewItem& option)
{
    QFont bold = option.font;
    bold.setBold(true);
    const QFontMetrics boldMetrics(bold);
    RowLayout layout;
    const QStyle* style = option.widget ? option.widget->style() : QApplication::style();
    layout.icon = style->pixelMetric(QStyle::PM_SmallIconSize, &option, option.widget);
    layout.number = option.fontMetrics.horizontalAdvance(QStringLiteral("000"));
    layout.space = option.fontMetrics.horizontalAdvance(QLatin1Char(' '));
    layout.indent = layout.space * 6;
    layout.nameColumn = nameColumnWidth(boldMetrics) + 2 * layout.space;
    return layout;
}

// The preview's marks in the gutter `box`: a breakpoint as a red dot, the threads there as a
// yellow arrow over it (as debuggers draw them).
void paintGutter(QPainter* painter, const QRect& box, const QModelIndex& index)
{
    const bool breakpoint = index.data(PlanModel::BreakpointRole).toBool();
    const bool threads = !index.data(PlanModel::ThreadsRole).toStringList().isEmpty();
    if (!breakpoint && !threads)
        return;
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    const int side = std::min(box.width(), box.height()) - 2;
    const QRectF square(box.center().x() - side / 2.0 + 0.5, box.center().y() - side / 2.0 + 0.5, side, side);
    if (breakpoint) {
        painter->setPen(QColor(150, 20, 20));
        painter->setBrush(QColor(220, 40, 40));
        painter->drawEllipse(square.adjusted(1, 1, -1, -1));
    }
    if (threads) {
        // Inside the dot when there is one, so that both show.
        const double inset = breakpoint ? side * 0.2 : 0;
        const QRectF a = square.adjusted(inset, inset, -inset, -inset);
        const double w = a.width();
        const QPointF arrow[] = {{a.left(), a.top() + w * 0.25},       {a.left() + w * 0.5, a.top() + w * 0.25},
                                 {a.left() + w * 0.5, a.top()},        {a.right(), a.center().y()},
                                 {a.left() + w * 0.5, a.bottom()},     {a.left() + w * 0.5, a.top() + w * 0.75},
                                 {a.left(), a.top() + w * 0.75}};
        painter->setPen(QColor(120, 90, 0));
        painter->setBrush(QColor(250, 200, 30));
        painter->drawPolygon(arrow, int(std::size(arrow)));
    }
    painter->restore();
}

}  // namespace

PlanModel::PlanModel(Document* document, QObject* parent) : QAbstractListModel(parent), document_(document) {}

void PlanModel::setMonitor(PlanMonitor* monitor)
{
    if (monitor_)
        disconnect(monitor_, nullptr, this, nullptr);
    monitor_ = monitor;
    if (monitor_)
        connect(monitor_, &PlanMonitor::changed, this, [this] {
            if (!plan_.empty())
                emit dataChanged(index(0), index(rowCount() - 1), {BreakpointRole, ThreadsRole, Qt::ToolTipRole});
        });
}

void PlanModel::load(int behavior)
{
    const auto& behaviors = document_->object().behaviors;
    if (behavior >= static_cast<int>(behaviors.size()))
        behavior = -1;
    std::vector<Instruction> plan = behavior >= 0 ? behaviors[static_cast<std::size_t>(behavior)].plan
                                                  : std::vector<Instruction>{};
    std::vector<std::vector<InstructionMark>> marks(plan.size());
    const auto& diagnostics = document_->diagnostics();
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        const auto& a = diagnostics[i].subject;
        if (a.kind != FeatureKind::Behavior || a.index != behavior || a.instruction < 0 ||
            a.instruction >= static_cast<int>(plan.size()))
            continue;
        marks[static_cast<std::size_t>(a.instruction)].push_back(
            {a.argument, diagnostics[i].severity == Severity::Error, QString::fromStdString(diagnostics[i].message)});
    }
    // A plan of the same length keeps its rows, so that the view keeps selection and focus.
    const bool reset = behavior != behavior_ || plan.size() != plan_.size();
    if (reset)
        beginResetModel();
    behavior_ = behavior;
    plan_ = std::move(plan);
    depths_ = matchBlocks(plan_).depths;
    marks_ = std::move(marks);
    if (reset)
        endResetModel();
    else if (!plan_.empty())
        emit dataChanged(index(0), index(rowCount() - 1));
}

const std::vector<InstructionMark>& PlanModel::marks(int row) const
{
    static const std::vector<InstructionMark> none;
    return row >= 0 && row < static_cast<int>(marks_.size()) ? marks_[static_cast<std::size_t>(row)] : none;
}

int PlanModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(plan_.size());
}

QVariant PlanModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const auto row = static_cast<std::size_t>(index.row());
    const auto& instruction = plan_[row];
    const auto& marks = marks_[row];
    const bool error = std::any_of(marks.begin(), marks.end(), [](const InstructionMark& m) { return m.error; });
    switch (role) {
    case Qt::DisplayRole: return QString::fromStdString(planText({instruction})).trimmed();
    case NameRole: return QString::fromStdString(instruction.name);
    case ArgumentsRole: return argumentsText(instruction);
    case DepthRole: return depths_[row];
    case ErrorRole: return marks.empty() ? 0 : error ? 2 : 1;
    case BreakpointRole: return monitor_ && monitor_->hasBreakpoint(behavior_, index.row());
    case ThreadsRole: return monitor_ ? monitor_->threadsAt(behavior_, index.row()) : QStringList();
    case Qt::DecorationRole:
        if (marks.empty())
            return {};
        return QApplication::style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                                         : QStyle::SP_MessageBoxWarning);
    case Qt::ToolTipRole: {
        QStringList lines;
        if (monitor_)
            for (const auto& thread : monitor_->threadsAt(behavior_, index.row()))
                lines << tr("Here now: %1").arg(thread);
        for (const auto& mark : marks)
            lines << (mark.error ? tr("Error: %1") : tr("Warning: %1")).arg(mark.message);
        return lines.isEmpty() ? QVariant() : QVariant(lines.join('\n'));
    }
    default: return {};
    }
}

Qt::ItemFlags PlanModel::flags(const QModelIndex& index) const
{
    // Drops go between rows, never onto an instruction.
    if (!index.isValid())
        return Qt::ItemIsDropEnabled;
    return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsDragEnabled;
}

Qt::DropActions PlanModel::supportedDropActions() const
{
    return Qt::MoveAction | Qt::CopyAction;
}

QStringList PlanModel::mimeTypes() const
{
    return {instructionsMimeType, "text/plain"};
}

QMimeData* PlanModel::mimeData(const QModelIndexList& indexes) const
{
    std::vector<int> rows;
    for (const auto& index : indexes)
        if (index.isValid())
            rows.push_back(index.row());
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    if (rows.empty())
        return nullptr;
    QStringList rowList;
    for (const int row : rows)
        rowList << QString::number(row);
    return instructionsMimeData(instructionsAt(plan_, rows),
                                sourceOf(document_, behavior_) + ":" + rowList.join(','));
}

bool PlanModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int, const QModelIndex& parent)
{
    if (action == Qt::IgnoreAction)
        return true;
    auto instructions = instructionsFromMimeData(data);
    if (!instructions || behavior_ < 0)
        return false;
    const int to = row >= 0 ? row : parent.isValid() ? parent.row() : rowCount();
    std::vector<int> rows;
    if (action == Qt::MoveAction && data->hasFormat(instructionsMimeType)) {
        const auto object = QJsonDocument::fromJson(data->data(instructionsMimeType)).object();
        const auto source = object.value("source").toString();
        const auto prefix = sourceOf(document_, behavior_) + ":";
        if (source.startsWith(prefix))
            for (const auto& text : source.mid(prefix.size()).split(',', Qt::SkipEmptyParts))
                rows.push_back(text.toInt());
    }
    // The edit resets this model: it waits until the view has finished with the drop.
    QMetaObject::invokeMethod(
        this,
        [this, rows, to, instructions = std::move(*instructions)] {
            if (rows.empty())
                emit insertRequested(instructions, to);
            else
                emit moveRequested(rows, to);
        },
        Qt::QueuedConnection);
    return false;  // nothing for the view to remove: the editor makes the edit
}

int PlanDelegate::gutterWidth(const QWidget* view)
{
    const QStyle* style = view ? view->style() : QApplication::style();
    return 2 * margin + style->pixelMetric(QStyle::PM_SmallIconSize, nullptr, view);
}

void PlanDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const
{
    QStyleOptionViewItem opt = option;
    initStyleOption(&opt, index);
    const QWidget* widget = opt.widget;
    QStyle* style = widget ? widget->style() : QApplication::style();
    const QIcon icon = opt.icon;
    // The style draws the background, the selection and the focus; the text is ours.
    opt.text.clear();
    opt.icon = QIcon();
    opt.features &= ~(QStyleOptionViewItem::HasDisplay | QStyleOptionViewItem::HasDecoration);
    style->drawControl(QStyle::CE_ItemViewItem, &opt, painter, widget);

    const RowLayout layout = rowLayout(opt);
    const QRect rect = opt.rect;
    int x = rect.left() + margin;
    paintGutter(painter, QRect(x, rect.top(), layout.icon, rect.height()), index);
    x += layout.icon + margin;
    if (!icon.isNull())
        icon.paint(painter, QRect(x, rect.top() + (rect.height() - layout.icon) / 2, layout.icon, layout.icon));
    x += layout.icon + margin;

    const auto group = !(opt.state & QStyle::State_Enabled) ? QPalette::Disabled
                       : (opt.state & QStyle::State_Active) ? QPalette::Active
                                                            : QPalette::Inactive;
    const bool selected = opt.state & QStyle::State_Selected;
    const QColor text = opt.palette.color(group, selected ? QPalette::HighlightedText : QPalette::Text);
    QColor muted = text;
    muted.setAlphaF(0.5f);

    painter->save();
    painter->setFont(opt.font);
    painter->setPen(muted);
    painter->drawText(QRect(x, rect.top(), layout.number, rect.height()), Qt::AlignRight | Qt::AlignVCenter,
                      QString::number(index.row() + 1));
    x += layout.number + 3 * margin;
    // A guide for each enclosing block, as editors draw indentation.
    const int depth = index.data(PlanModel::DepthRole).toInt();
    QColor guide = text;
    guide.setAlphaF(0.2f);
    painter->setPen(guide);
    for (int level = 0; level < depth; ++level) {
        const int gx = x + level * layout.indent + layout.space;
        painter->drawLine(gx, rect.top(), gx, rect.bottom());
    }
    x += depth * layout.indent;

    QFont bold = opt.font;
    bold.setBold(true);
    const QString name = index.data(PlanModel::NameRole).toString();
    painter->setFont(bold);
    painter->setPen(text);
    painter->drawText(QRect(x, rect.top(), std::max(0, rect.right() - x), rect.height()),
                      Qt::AlignLeft | Qt::AlignVCenter, name);
    x += std::max(layout.nameColumn, QFontMetrics(bold).horizontalAdvance(name) + 2 * layout.space);
    painter->setFont(opt.font);
    // Not elided: the view scrolls sideways to a long position list (sizeHint counts it).
    const QString args = index.data(PlanModel::ArgumentsRole).toString();
    painter->drawText(QRect(x, rect.top(), opt.fontMetrics.horizontalAdvance(args) + margin, rect.height()),
                      Qt::AlignLeft | Qt::AlignVCenter, args);
    painter->restore();
}

QSize PlanDelegate::sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const
{
    QStyleOptionViewItem opt = option;
    initStyleOption(&opt, index);
    const RowLayout layout = rowLayout(opt);
    const int width = 3 * margin + 2 * layout.icon + layout.number + 4 * margin +
                      index.data(PlanModel::DepthRole).toInt() * layout.indent + layout.nameColumn +
                      opt.fontMetrics.horizontalAdvance(index.data(PlanModel::ArgumentsRole).toString());
    return {width, std::max(opt.fontMetrics.height(), layout.icon) + 6};
}

QMimeData* instructionsMimeData(const std::vector<Instruction>& instructions, const QString& source)
{
    QJsonArray list;
    for (const auto& instruction : instructions) {
        QJsonArray args;
        for (const auto& arg : instruction.args)
            args.append(QString::fromStdString(arg.text));
        list.append(QJsonObject{{"name", QString::fromStdString(instruction.name)}, {"args", args}});
    }
    QJsonObject object{{"instructions", list}};
    if (!source.isEmpty())
        object.insert("source", source);
    auto* data = new QMimeData;
    data->setData(instructionsMimeType, QJsonDocument(object).toJson(QJsonDocument::Compact));
    data->setText(QString::fromStdString(planText(instructions)));
    return data;
}

std::optional<std::vector<Instruction>> instructionsFromMimeData(const QMimeData* data)
{
    if (!data)
        return std::nullopt;
    if (data->hasFormat(instructionsMimeType)) {
        const auto object = QJsonDocument::fromJson(data->data(instructionsMimeType)).object();
        std::vector<Instruction> instructions;
        for (const auto& value : object.value("instructions").toArray()) {
            const auto item = value.toObject();
            Instruction instruction;
            instruction.name = item.value("name").toString().toStdString();
            for (const auto& arg : item.value("args").toArray())
                instruction.args.push_back({arg.toString().toStdString(), {}});
            if (!instruction.name.empty())
                instructions.push_back(std::move(instruction));
        }
        if (!instructions.empty())
            return instructions;
    }
    if (data->hasText())
        return parsePlanText(data->text().toStdString());
    return std::nullopt;
}

bool mayHoldInstructions(const QMimeData* data)
{
    return data && (data->hasFormat(instructionsMimeType) || (data->hasText() && !data->text().trimmed().isEmpty()));
}

}  // namespace somod::editor
