#include "previewtimeline.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "previewsession.h"

namespace somod::editor {
namespace {

// Room after the last frame played for the status of a request that ends there.
constexpr int rightMargin = 84;
constexpr double maxPixelsPerFrame = 40;
// A new preview shows its first second at least, rather than a few frames a hundred pixels wide.
constexpr std::int64_t fewestFramesFitted = 25;

using Record = PreviewRecord;

}  // namespace

PreviewTimeline::PreviewTimeline(QWidget* parent) : QWidget(parent)
{
    setObjectName("previewTimeline");
    setFocusPolicy(Qt::ClickFocus);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Minimum);
}

void PreviewTimeline::setSession(const PreviewSession* session)
{
    session_ = session;
    fit();
}

void PreviewTimeline::refresh()
{
    layoutRows();
    keepCursorVisible();
    setMinimumHeight(contentHeight());
    updateGeometry();
    // In a scroll area that does not resize it (or no layout at all), it sizes itself.
    if (!parentWidget() || !parentWidget()->layout())
        resize(width(), std::max(height(), contentHeight()));
    update();
}

void PreviewTimeline::layoutRows()
{
    rows_.clear();
    actorNames_.clear();
    commandLanes_.clear();
    laneCount_ = 1;
    if (!session_)
        return;
    for (const auto& actor : session_->scenario().actors)
        actorNames_ << QString::fromStdString(actor.name);
    const auto& record = session_->record();
    const int line = fontMetrics().height() + 8;
    int top = rulerHeight();
    const auto add = [&](Row::Kind kind, std::size_t index, QString label, int height) {
        rows_.push_back({kind, index, std::move(label), top, height});
        top += height;
    };
    for (std::size_t r = 0; r < record.requests().size(); ++r)
        add(Row::Kind::Request, r, QString::fromStdString(record.requests()[r].label), line);
    // Slots of one name (the door's four pos_in) told apart by their rank among them.
    const auto& positions = record.positionSlots();
    for (std::size_t s = 0; s < positions.size(); ++s) {
        QString label = tr("slot %1").arg(QString::fromStdString(positions[s].label));
        const auto same = [&](const Record::SlotRow& other) { return other.label == positions[s].label; };
        if (std::count_if(positions.begin(), positions.end(), same) > 1)
            label += QString(" #%1").arg(std::count_if(positions.begin(), positions.begin() + std::ptrdiff_t(s) + 1, same));
        add(Row::Kind::Slot, s, label, line);
    }
    for (std::size_t v = 0; v < record.variables().size(); ++v)
        add(Row::Kind::Variable, v, tr("var %1").arg(QString::fromStdString(record.variables()[v].name)), line + 8);
    // Commands that overlap in time (two users, object control) on lanes of their own.
    commandLanes_ = timelineLanes(record.commands(), laneCount_);
    add(Row::Kind::Commands, 0, tr("commands"), laneCount_ * (line - 4) + 4);
    add(Row::Kind::Events, 0, tr("events"), line);
}

bool PreviewTimeline::stale() const
{
    if (!session_)
        return !rows_.empty();
    const auto& record = session_->record();
    const auto count = [this](Row::Kind kind) {
        return std::size_t(std::count_if(rows_.begin(), rows_.end(), [kind](const Row& row) { return row.kind == kind; }));
    };
    return count(Row::Kind::Request) != record.requests().size() || count(Row::Kind::Slot) != record.positionSlots().size() ||
           count(Row::Kind::Variable) != record.variables().size() || commandLanes_.size() != record.commands().size();
}

int PreviewTimeline::rulerHeight() const
{
    return 2 * fontMetrics().height() + 8;
}

int PreviewTimeline::contentHeight() const
{
    return rows_.empty() ? rulerHeight() : rows_.back().top + rows_.back().height + 1;
}

QSize PreviewTimeline::sizeHint() const
{
    return {labelWidth + 600, contentHeight()};
}

QSize PreviewTimeline::minimumSizeHint() const
{
    return {labelWidth + 200, contentHeight()};
}

QStringList PreviewTimeline::rowLabels() const
{
    QStringList labels;
    for (const auto& row : rows_)
        labels << row.label;
    return labels;
}

QRect PreviewTimeline::rowRect(int row) const
{
    if (row < 0 || row >= rowCount())
        return {};
    const auto& r = rows_[std::size_t(row)];
    return {0, r.top, width(), r.height};
}

QRect PreviewTimeline::plotRect() const
{
    return QRect(QPoint(plotLeft(), rulerHeight()), QPoint(plotRight(), height() - 1));
}

const PreviewTimeline::Row* PreviewTimeline::rowAtY(int y) const
{
    for (const auto& row : rows_)
        if (y >= row.top && y < row.top + row.height)
            return &row;
    return nullptr;
}

int PreviewTimeline::plotLeft() const
{
    return labelWidth;
}

int PreviewTimeline::plotRight() const
{
    return std::max(plotLeft() + 1, width() - rightMargin);
}

double PreviewTimeline::framesPerSecond() const
{
    const auto* player = session_ ? session_->player() : nullptr;
    return player ? 1 / player->scene().secondsPerFrame() : 25;
}

double PreviewTimeline::pixelsPerFrame() const
{
    return fitted_ ? fittedPixelsPerFrame() : zoom_;
}

double PreviewTimeline::fittedPixelsPerFrame() const
{
    const std::int64_t frames = std::max(session_ ? session_->furthest() : 0, fewestFramesFitted);
    return std::min(maxPixelsPerFrame, double(plotRight() - plotLeft()) / double(frames));
}

int PreviewTimeline::xOf(std::int64_t frame) const
{
    const double origin = fitted_ ? 0 : origin_;
    return plotLeft() + int(std::lround((double(frame) - origin) * pixelsPerFrame()));
}

std::int64_t PreviewTimeline::frameAt(int x) const
{
    const double origin = fitted_ ? 0 : origin_;
    return std::max<std::int64_t>(0, std::llround(origin + double(x - plotLeft()) / pixelsPerFrame()));
}

void PreviewTimeline::fit()
{
    fitted_ = true;
    origin_ = 0;
    refresh();
}

void PreviewTimeline::zoom(double factor, int anchorX)
{
    const double before = pixelsPerFrame();
    const double anchored = (fitted_ ? 0 : origin_) + double(anchorX - plotLeft()) / before;
    const double wanted = std::min(before * factor, maxPixelsPerFrame);
    if (wanted <= fittedPixelsPerFrame()) {
        fit();
        return;
    }
    fitted_ = false;
    zoom_ = wanted;
    origin_ = std::max(0.0, anchored - double(anchorX - plotLeft()) / zoom_);
    update();
}

void PreviewTimeline::keepCursorVisible()
{
    if (fitted_ || !session_)
        return;
    const int x = xOf(session_->frame());
    if (x < plotLeft() || x > plotRight())
        origin_ = std::max(0.0, double(session_->frame()) - 0.75 * double(plotRight() - plotLeft()) / zoom_);
}

// --- Where things are drawn ---------------------------------------------------------------------

QRect PreviewTimeline::spanBox(const Row& row, std::int64_t from, std::int64_t to, int lane) const
{
    const int left = xOf(from);
    const int right = std::max(left + 2, xOf(to));
    if (row.kind == Row::Kind::Commands) {
        const int laneHeight = (row.height - 4) / laneCount_;
        return {left, row.top + 2 + lane * laneHeight, right - left, laneHeight - 1};
    }
    return {left, row.top + 3, right - left, row.height - 6};
}

int PreviewTimeline::eventX(std::int64_t frame) const
{
    return (xOf(frame) + xOf(frame + 1)) / 2;
}

// --- What is under the mouse ---------------------------------------------------------------------

std::optional<PreviewTimeline::Hit> PreviewTimeline::hitAt(QPoint at) const
{
    const Row* row = rowAtY(at.y());
    if (!row || !session_ || at.x() < plotLeft() || stale())
        return std::nullopt;
    const auto& record = session_->record();
    switch (row->kind) {
    case Row::Kind::Request: {
        const auto& spans = record.requests()[row->index].spans;
        for (std::size_t s = 0; s < spans.size(); ++s)
            if (spanBox(*row, spans[s].from, spans[s].to).contains(at))
                return Hit{Hit::Kind::Instruction, row->index, s, spans[s].behavior, spans[s].instruction};
        return std::nullopt;
    }
    case Row::Kind::Commands: {
        const auto& commands = record.commands();
        for (std::size_t c = 0; c < commands.size(); ++c) {
            if (!spanBox(*row, commands[c].from, commands[c].to, commandLanes_[c]).contains(at))
                continue;
            // The DoCmd that started it: its request's instruction in the frame it started.
            Hit hit{Hit::Kind::Command, c, 0, Record::none, Record::none};
            for (const auto& request : record.requests())
                if (request.request == commands[c].request)
                    for (const auto& span : request.spans)
                        if (span.from <= commands[c].from && commands[c].from < span.to && span.name == "DoCmd") {
                            hit.behavior = span.behavior;
                            hit.instruction = span.instruction;
                        }
            return hit;
        }
        return std::nullopt;
    }
    case Row::Kind::Events: {
        // The nearest marker within its half width.
        const auto& events = record.events();
        std::optional<Hit> nearest;
        int best = (row->height - 8) / 2 + 1;
        for (std::size_t e = 0; e < events.size(); ++e)
            if (const int distance = std::abs(eventX(events[e].frame) - at.x()); distance < best) {
                best = distance;
                nearest = Hit{Hit::Kind::Event, e, 0, events[e].behavior, events[e].instruction};
            }
        return nearest;
    }
    default: return std::nullopt;
    }
}

QString PreviewTimeline::toolTipAt(QPoint at) const
{
    if (!session_ || stale())
        return {};
    const auto& record = session_->record();
    const auto frames = [](std::int64_t from, std::int64_t to) {
        return to - from > 1 ? tr("frames %1 to %2").arg(from).arg(to - 1) : tr("frame %1").arg(from);
    };
    const auto* player = session_->player();
    const auto behaviorName = [&](std::uint32_t behavior) {
        const auto& behaviors = player->scene().instance(0).definition().model().behaviors;
        return behavior < behaviors.size() ? QString::fromStdString(behaviors[behavior].name) : QString("?");
    };
    if (const auto hit = hitAt(at)) {
        switch (hit->kind) {
        case Hit::Kind::Instruction: {
            const auto& span = record.requests()[hit->index].spans[hit->span];
            return tr("%1, instruction %2 of %3, %4")
                .arg(QString::fromStdString(span.name))
                .arg(span.instruction + 1)
                .arg(player ? behaviorName(span.behavior) : QString())
                .arg(frames(span.from, span.to));
        }
        case Hit::Kind::Command: {
            const auto& command = record.commands()[hit->index];
            return tr("command %1, %2%3").arg(QString::fromStdString(command.command), frames(command.from, command.to),
                                               command.running ? tr(" (running)") : QString());
        }
        case Hit::Kind::Event: {
            // Every event at that frame: markers there overlap.
            QStringList lines;
            for (const auto& event : record.events())
                if (event.frame == record.events()[hit->index].frame)
                    lines << tr("frame %1: %2").arg(event.frame).arg(QString::fromStdString(record.describe(event)));
            return lines.join('\n');
        }
        }
    }
    const Row* row = rowAtY(at.y());
    if (!row || at.x() < plotLeft())
        return row ? row->label : QString();
    const std::int64_t frame = std::int64_t(std::floor((fitted_ ? 0 : origin_) + double(at.x() - plotLeft()) / pixelsPerFrame()));
    if (row->kind == Row::Kind::Slot) {
        for (const auto& holder : record.positionSlots()[row->index].holders)
            if (holder.from <= frame && frame < holder.to)
                return tr("%1 sent to %2, %3")
                    .arg(holder.user < std::uint32_t(actorNames_.size()) ? actorNames_[int(holder.user)] : QString("?"),
                         QString::fromStdString(record.positionSlots()[row->index].label), frames(holder.from, holder.to));
    } else if (row->kind == Row::Kind::Variable && frame < record.end()) {
        const auto& variable = record.variables()[row->index];
        double value = variable.steps.front().value;
        for (const auto& step : variable.steps)
            if (step.frame <= frame)
                value = step.value;
        return tr("%1 = %2 at frame %3").arg(QString::fromStdString(variable.name)).arg(value).arg(frame);
    }
    return {};
}

// --- Input ---------------------------------------------------------------------------------------

bool PreviewTimeline::event(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty()) {
            QToolTip::hideText();
            event->ignore();
        } else {
            QToolTip::showText(help->globalPos(), text, this);
        }
        return true;
    }
    return QWidget::event(event);
}

void PreviewTimeline::seekTo(int x)
{
    if (!session_)
        return;
    const std::int64_t frame = std::clamp<std::int64_t>(frameAt(x), 0, session_->furthest());
    if (frame == lastSeek_)
        return;
    lastSeek_ = frame;
    emit seekRequested(frame);
    update();  // the cursor where the session now is, if it went there at once
}

void PreviewTimeline::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || event->position().x() < plotLeft()) {
        QWidget::mousePressEvent(event);
        return;
    }
    lastSeek_ = -1;
    seekTo(event->position().toPoint().x());
}

void PreviewTimeline::mouseMoveEvent(QMouseEvent* event)
{
    if (event->buttons() & Qt::LeftButton)
        seekTo(std::max(plotLeft(), event->position().toPoint().x()));
}

void PreviewTimeline::mouseDoubleClickEvent(QMouseEvent* event)
{
    const auto hit = hitAt(event->position().toPoint());
    if (hit && hit->behavior != Record::none && hit->instruction != Record::none)
        emit instructionActivated(hit->behavior, hit->instruction);
}

void PreviewTimeline::wheelEvent(QWheelEvent* event)
{
    const QPoint delta = event->angleDelta();
    if (event->modifiers() & Qt::ControlModifier) {
        zoom(std::pow(1.25, double(delta.y()) / 120), event->position().toPoint().x());
        event->accept();
        return;
    }
    // Shift or a sideways wheel pans a zoomed timeline; a plain wheel scrolls what holds it.
    const int sideways = (event->modifiers() & Qt::ShiftModifier) ? delta.y() : delta.x();
    if (fitted_ || sideways == 0) {
        event->ignore();
        return;
    }
    origin_ = std::max(0.0, origin_ - double(sideways) / 120 * 0.1 * double(plotRight() - plotLeft()) / zoom_);
    update();
    event->accept();
}

void PreviewTimeline::keyPressEvent(QKeyEvent* event)
{
    if (!session_ || (event->key() != Qt::Key_Left && event->key() != Qt::Key_Right)) {
        QWidget::keyPressEvent(event);
        return;
    }
    const std::int64_t frame = session_->frame() + (event->key() == Qt::Key_Left ? -1 : 1);
    lastSeek_ = std::clamp<std::int64_t>(frame, 0, session_->furthest());
    emit seekRequested(lastSeek_);
    update();
}

}  // namespace somod::editor
