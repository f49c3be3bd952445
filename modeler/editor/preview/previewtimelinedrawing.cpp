// How the timeline draws its rows; previewtimeline.cpp has where they are and what the mouse does.
#include "previewtimeline.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "previewsession.h"
#include "somod/common/catalog.h"

namespace somod::editor {
namespace {

using Record = PreviewRecord;

// The k-th of a sequence of colours whose neighbours are far apart in hue (the golden angle).
QColor spreadColour(std::uint32_t k, bool dark)
{
    const int hue = int(std::fmod(double(k) * 137.508 + 200, 360));
    return dark ? QColor::fromHsv(hue, 150, 150) : QColor::fromHsv(hue, 90, 240);
}

// An instruction's colour from its place in the catalog: the same in every plan and every run,
// and no two instructions alike.
QColor instructionColour(const std::string& name, bool dark)
{
    const auto* spec = findInstruction(name);
    return spec ? spreadColour(std::uint32_t(spec->op), dark) : QColor(Qt::gray);
}

// A command's colour from its name, the same in every run (FNV-1a, not qHash's seeded hash).
QColor commandColour(const std::string& name, bool dark)
{
    std::uint32_t hash = 2166136261u;
    for (const char c : name)
        hash = (hash ^ std::uint8_t(c)) * 16777619u;
    return spreadColour(hash % 64u, dark);
}

// The actors' colours, far apart for the five a preview has at most.
QColor actorColour(std::uint32_t user, bool dark)
{
    static constexpr int hues[] = {210, 30, 130, 290, 0};
    const int hue = hues[user % std::size(hues)];
    return dark ? QColor::fromHsv(hue, 140, 160) : QColor::fromHsv(hue, 110, 235);
}

QColor textOn(const QColor& fill)
{
    return fill.lightness() > 140 ? QColor(Qt::black) : QColor(Qt::white);
}

bool ended(runtime::RequestStatus status)
{
    return status != runtime::RequestStatus::Waiting && status != runtime::RequestStatus::Running;
}

QColor statusColour(runtime::RequestStatus status)
{
    switch (status) {
    case runtime::RequestStatus::Done: return {0x2e, 0x8b, 0x45};
    case runtime::RequestStatus::Stopped: return {0xb0, 0x80, 0x10};
    case runtime::RequestStatus::Unavailable: return {0xd0, 0x50, 0x10};
    case runtime::RequestStatus::Failed: return {0xd0, 0x20, 0x20};
    default: return {0x80, 0x80, 0x80};
    }
}

QColor eventColour(const Record::Event& event)
{
    if (event.error)
        return {0xd8, 0x20, 0x20};
    return event.kind == Record::Event::Kind::Reach ? QColor(0x30, 0xa0, 0x50) : QColor(0x90, 0x90, 0x90);
}

// What an event marker says beside it when there is room: what went wrong.
QString eventWord(const Record::Event& event)
{
    switch (event.kind) {
    case Record::Event::Kind::Reach: return event.error ? PreviewTimeline::tr("out of reach") : QString();
    case Record::Event::Kind::Unavailable: return PreviewTimeline::tr("unavailable");
    case Record::Event::Kind::Stopped: return PreviewTimeline::tr("stopped");
    case Record::Event::Kind::Failed: return PreviewTimeline::tr("failed");
    case Record::Event::Kind::Note: return {};
    }
    return {};
}

// Where a request ended: its last instruction's end, or the frame its ending was reported.
std::optional<std::int64_t> endOf(const Record& record, const Record::RequestRow& row)
{
    if (!ended(row.status))
        return std::nullopt;
    if (!row.spans.empty())
        return row.spans.back().to;
    for (const auto& event : record.events())
        if (event.request == row.request && event.kind != Record::Event::Kind::Reach &&
            event.kind != Record::Event::Kind::Note)
            return event.frame;
    return std::nullopt;
}

}  // namespace

void PreviewTimeline::paintEvent(QPaintEvent*)
{
    if (stale())  // the session played on and no one said: drawn as it is now all the same
        layoutRows();
    QPainter painter(this);
    const bool dark = palette().color(QPalette::Base).lightness() < 128;
    painter.fillRect(rect(), palette().color(QPalette::Base));
    for (std::size_t r = 0; r < rows_.size(); ++r)
        if (r % 2 == 1)
            painter.fillRect(QRect(0, rows_[r].top, width(), rows_[r].height), palette().color(QPalette::AlternateBase));
    paintRuler(painter);

    painter.save();
    painter.setClipRect(QRect(plotLeft(), rulerHeight(), width() - plotLeft(), height() - rulerHeight()));
    for (const auto& row : rows_) {
        switch (row.kind) {
        case Row::Kind::Request: paintRequest(painter, row, dark); break;
        case Row::Kind::Slot: paintSlot(painter, row, dark); break;
        case Row::Kind::Variable: paintVariable(painter, row); break;
        case Row::Kind::Commands: paintCommands(painter, row, dark); break;
        case Row::Kind::Events: paintEvents(painter, row); break;
        }
    }
    painter.restore();

    // The frames not played yet, greyed; the cursor at the frame shown, over everything.
    if (session_) {
        const int end = std::max(plotLeft(), xOf(session_->furthest()));
        QColor grey = palette().color(QPalette::Mid);
        grey.setAlpha(70);
        painter.fillRect(QRect(end, 0, width() - end, height()), grey);
        const int cursor = xOf(session_->frame());
        if (cursor >= plotLeft()) {
            painter.setPen(QPen(palette().color(QPalette::Highlight), 2));
            painter.drawLine(cursor, 0, cursor, height());
        }
    }

    // The label column last, so that nothing drawn for the frames runs into it.
    painter.fillRect(QRect(0, 0, labelWidth, height()), palette().color(QPalette::Window));
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawLine(labelWidth - 1, 0, labelWidth - 1, height());
    painter.drawLine(0, rulerHeight() - 1, width(), rulerHeight() - 1);
    for (const auto& row : rows_) {
        // A slot no one was sent to is there to be read past. (Rows are there with a session only.)
        const bool unused = row.kind == Row::Kind::Slot && session_->record().positionSlots()[row.index].holders.empty();
        painter.setPen(palette().color(unused ? QPalette::Disabled : QPalette::Active, QPalette::WindowText));
        const QRect text(6, row.top, labelWidth - 12, row.height);
        painter.drawText(text, Qt::AlignVCenter | Qt::AlignLeft, fontMetrics().elidedText(row.label, Qt::ElideRight, text.width()));
    }
    painter.setPen(palette().color(QPalette::WindowText));
    if (session_)
        painter.drawText(QRect(6, 0, labelWidth - 12, rulerHeight()), Qt::AlignVCenter | Qt::AlignLeft,
                         tr("frame %1 / %2").arg(session_->frame()).arg(session_->furthest()));
}

void PreviewTimeline::paintRuler(QPainter& painter) const
{
    // The step between labelled ticks: whole seconds and their 1-2-5 fractions at 25 fps, the
    // smallest with room for its label.
    static constexpr std::int64_t steps[] = {1, 2, 5, 10, 25, 50, 125, 250, 500, 750, 1500, 3000, 7500, 15000, 45000};
    const double ppf = pixelsPerFrame();
    const QFontMetrics metrics = fontMetrics();
    const int room = metrics.horizontalAdvance("00000.00 s") + 8;
    std::int64_t step = steps[std::size(steps) - 1];
    for (const auto candidate : steps)
        if (double(candidate) * ppf >= room) {
            step = candidate;
            break;
        }
    const std::int64_t minor = step % 5 == 0 ? step / 5 : step % 2 == 0 ? step / 2 : step;
    const double fps = framesPerSecond();
    const int bottom = rulerHeight() - 1;
    const std::int64_t first = frameAt(plotLeft());
    const std::int64_t last = frameAt(width()) + 1;
    painter.save();
    painter.setClipRect(QRect(plotLeft(), 0, width() - plotLeft(), rulerHeight()));
    painter.setPen(palette().color(QPalette::Text));
    const int line = metrics.height();
    for (std::int64_t f = first / minor * minor; f <= last; f += minor) {
        const int x = xOf(f);
        const bool major = f % step == 0;
        painter.drawLine(x, bottom - (major ? 8 : 4), x, bottom);
        const QString seconds = tr("%1 s").arg(QString::number(double(f) / fps, 'g', 6));
        if (!major || x + 3 + metrics.horizontalAdvance(seconds) > width())
            continue;
        painter.drawText(x + 3, 2 + metrics.ascent(), QString::number(f));
        painter.drawText(x + 3, 2 + line + metrics.ascent(), seconds);
    }
    painter.restore();
}

void PreviewTimeline::paintSpan(QPainter& painter, QRect box, const QColor& fill, const QString& text) const
{
    painter.setPen(fill.darker(150));
    painter.setBrush(fill);
    painter.drawRect(box.adjusted(0, 0, -1, -1));
    // The name in the part that shows: a span begun left of a zoomed view keeps its name.
    const QRect inside = box.adjusted(3, 0, -3, 0).intersected(QRect(plotLeft() + 3, box.top(), width(), box.height()));
    if (text.isEmpty() || inside.width() < 8)
        return;
    const QString shown = fontMetrics().elidedText(text, Qt::ElideRight, inside.width());
    if (shown != text && shown.size() < 4)  // "Use…" says something, "D…" does not
        return;
    painter.setPen(textOn(fill));
    painter.drawText(inside, Qt::AlignVCenter | Qt::AlignLeft, shown);
}

void PreviewTimeline::paintRequest(QPainter& painter, const Row& row, bool dark) const
{
    const auto& record = session_->record();
    const auto& request = record.requests()[row.index];
    const int middle = row.top + row.height / 2;
    // From when it was asked to when its thread began: waiting for its user.
    if (request.request < session_->requests().size()) {
        const std::int64_t asked = session_->requests()[request.request].frame;
        const auto began = request.spans.empty() ? endOf(record, request).value_or(record.end()) : request.spans.front().from;
        if (began > asked) {
            painter.setPen(QPen(palette().color(QPalette::Mid), 1, Qt::DashLine));
            painter.drawLine(xOf(asked), middle, xOf(began), middle);
        }
    }
    for (const auto& span : request.spans)
        paintSpan(painter, spanBox(row, span.from, span.to), instructionColour(span.name, dark), QString::fromStdString(span.name));
    const auto end = endOf(record, request);
    if (!end)
        return;
    const auto name = runtime::toString(request.status);
    const QString status = QString::fromUtf8(name.data(), qsizetype(name.size()));
    const QFontMetrics metrics = fontMetrics();
    QRect badge(xOf(*end) + 3, row.top + 3, metrics.horizontalAdvance(status) + 10, row.height - 6);
    painter.setPen(Qt::NoPen);
    painter.setBrush(statusColour(request.status));
    painter.drawRoundedRect(badge, 4, 4);
    painter.setPen(Qt::white);
    painter.drawText(badge, Qt::AlignCenter, status);
}

void PreviewTimeline::paintSlot(QPainter& painter, const Row& row, bool dark) const
{
    // Users sent to the one slot at once share its row, each on a lane of its own.
    const auto& holders = session_->record().positionSlots()[row.index].holders;
    int count = 1;
    const std::vector<int> lanes = timelineLanes(holders, count);
    for (std::size_t h = 0; h < holders.size(); ++h) {
        const auto& holder = holders[h];
        const QString name = holder.user < std::uint32_t(actorNames_.size()) ? actorNames_[int(holder.user)]
                                                                            : tr("user %1").arg(holder.user);
        QRect box = spanBox(row, holder.from, holder.to);
        const int height = box.height() / count;
        box = QRect(box.left(), box.top() + lanes[h] * height, box.width(), std::max(1, height - (count > 1 ? 1 : 0)));
        paintSpan(painter, box, actorColour(holder.user, dark), name);
    }
}

void PreviewTimeline::paintVariable(QPainter& painter, const Row& row) const
{
    const auto& record = session_->record();
    const auto& variable = record.variables()[row.index];
    const int low = row.top + row.height - 5;
    const int high = row.top + 5;
    const auto yOf = [&](double value) {
        if (variable.high <= variable.low)
            return low;
        return low - int(std::lround((value - variable.low) / (variable.high - variable.low) * double(low - high)));
    };
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    const QFontMetrics metrics(small);
    painter.setFont(small);
    const QPen line(palette().color(QPalette::Link), 2);
    int previousY = -1;
    for (std::size_t s = 0; s < variable.steps.size(); ++s) {
        const auto& step = variable.steps[s];
        const std::int64_t next = s + 1 < variable.steps.size() ? variable.steps[s + 1].frame : record.end();
        const int x0 = xOf(step.frame);
        const int x1 = xOf(std::max(next, step.frame + 1));
        const int y = yOf(step.value);
        if (x1 < plotLeft()) {  // left of a zoomed view
            previousY = y;
            continue;
        }
        painter.setPen(line);
        if (previousY >= 0)
            painter.drawLine(x0, previousY, x0, y);
        painter.drawLine(x0, y, x1, y);
        previousY = y;
        // The value where it changes, on the side of the line with room, when it fits before the next.
        const QString value = QString::number(step.value, 'g', 6);
        const int at = std::max(x0, plotLeft()) + 4;  // the step begun left of a zoomed view at its edge
        if (at + metrics.horizontalAdvance(value) < x1 || s + 1 == variable.steps.size()) {
            const bool below = y < row.top + row.height / 2;
            painter.setPen(palette().color(QPalette::Text));
            painter.drawText(at, below ? y + 2 + metrics.ascent() : y - 2 - metrics.descent(), value);
        }
    }
    painter.setFont(font());
}

void PreviewTimeline::paintCommands(QPainter& painter, const Row& row, bool dark) const
{
    const auto& commands = session_->record().commands();
    for (std::size_t c = 0; c < commands.size(); ++c)
        paintSpan(painter, spanBox(row, commands[c].from, commands[c].to, commandLanes_[c]),
                  commandColour(commands[c].command, dark), QString::fromStdString(commands[c].command));
}

void PreviewTimeline::paintEvents(QPainter& painter, const Row& row) const
{
    const auto& events = session_->record().events();
    const int half = (row.height - 8) / 2;
    const int middle = row.top + row.height / 2;
    painter.setRenderHint(QPainter::Antialiasing);
    for (const auto& event : events) {
        const int x = eventX(event.frame);
        painter.setPen(eventColour(event).darker(140));
        painter.setBrush(eventColour(event));
        if (event.error) {  // a triangle pointing down at the frame: it went wrong here
            QPainterPath triangle;
            triangle.moveTo(x - half, middle - half);
            triangle.lineTo(x + half, middle - half);
            triangle.lineTo(x, middle + half);
            triangle.closeSubpath();
            painter.drawPath(triangle);
        } else {
            painter.drawEllipse(QPoint(x, middle), half * 2 / 3, half * 2 / 3);
        }
    }
    painter.setRenderHint(QPainter::Antialiasing, false);
    // What went wrong, after each cluster of markers that touch, when there is room before the
    // next: the first of the cluster's words, the cause (out of reach) before what it caused (failed).
    for (std::size_t first = 0; first < events.size();) {
        std::size_t last = first;
        while (last + 1 < events.size() && eventX(events[last + 1].frame) - eventX(events[last].frame) <= 2 * half + 1)
            ++last;
        QString word;
        QColor colour;
        for (std::size_t e = first; e <= last && word.isEmpty(); ++e) {
            word = eventWord(events[e]);
            colour = eventColour(events[e]);
        }
        const int left = eventX(events[last].frame) + half + 3;
        const int room = (last + 1 < events.size() ? eventX(events[last + 1].frame) - half - 3 : width()) - left;
        if (!word.isEmpty() && fontMetrics().horizontalAdvance(word) < room) {
            painter.setPen(colour);
            painter.drawText(QRect(left, row.top, room, row.height), Qt::AlignVCenter | Qt::AlignLeft, word);
        }
        first = last + 1;
    }
}

}  // namespace somod::editor
