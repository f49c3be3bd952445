#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

namespace somod::editor {

class PreviewSession;

// Spans that overlap in time (commands of two users, users sent to one slot) on lanes of their
// own: the lane of each span (in order of their starts), and how many lanes there are (at least 1).
template <typename Spans>
std::vector<int> timelineLanes(const Spans& spans, int& count)
{
    std::vector<std::int64_t> laneEnds;
    std::vector<int> lanes;
    for (const auto& span : spans) {
        std::size_t lane = 0;
        while (lane < laneEnds.size() && laneEnds[lane] > span.from)
            ++lane;
        if (lane == laneEnds.size())
            laneEnds.push_back(0);
        laneEnds[lane] = span.to;
        lanes.push_back(int(lane));
    }
    count = std::max(1, int(laneEnds.size()));
    return lanes;
}

// The preview's timeline (issue 15, docs/modeler.md "Timeline"): what the session recorded, drawn
// against its frames. A row per request with the instructions its thread was at and how it ended,
// a row per position slot with who held it, each variable as a step plot, the commands, and the
// runtime's events; a cursor at the frame shown, the frames not played yet greyed. Pressing or
// dragging in it asks for a frame (seekRequested); a double-click on an instruction, a command or
// an event asks for that instruction in the behavior editor. It only reads the session: whoever
// changes the session calls refresh().
class PreviewTimeline final : public QWidget {
    Q_OBJECT
public:
    // What is under a point: an instruction span of a request, a command or an event, with the
    // instruction of the object's plans it is about (PreviewRecord::none when not known).
    struct Hit {
        enum class Kind { Instruction, Command, Event };
        Kind kind = Kind::Instruction;
        std::size_t index = 0;  // into the record's requests (Instruction), commands or events
        std::size_t span = 0;   // Instruction: into the request's spans
        std::uint32_t behavior = ~0u;
        std::uint32_t instruction = ~0u;
    };

    explicit PreviewTimeline(QWidget* parent = nullptr);

    // The session drawn (null: nothing); it must outlive the timeline or be set to null first.
    void setSession(const PreviewSession* session);
    // After the session changed: the rows made again, the height fitted to them, repainted.
    void refresh();

    int rowCount() const { return int(rows_.size()); }
    // "test1: open_1", "slot pos1", "var open_1", "commands", "events", in the order drawn.
    QStringList rowLabels() const;
    QRect rowRect(int row) const;  // the row across the whole width, label column included
    // Where the frames are drawn: right of the labels, under the ruler, short of the room kept
    // on the right for the status of a request ending at the last frame.
    QRect plotRect() const;
    // The frame boundary nearest to x (0 or more), and the x where frame `frame` begins.
    std::int64_t frameAt(int x) const;
    int xOf(std::int64_t frame) const;
    std::optional<Hit> hitAt(QPoint at) const;
    // Pixels a frame (zoomed with Ctrl and the wheel); fit() shows every frame played again.
    double pixelsPerFrame() const;
    void zoom(double factor, int anchorX);
    void fit();

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    // The designer pressed or dragged at this frame (within what was played).
    void seekRequested(std::int64_t frame);
    // A double-click on an instruction span, a DoCmd's command or an event about an instruction.
    void instructionActivated(std::uint32_t behavior, std::uint32_t instruction);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    static constexpr int labelWidth = 140;

    struct Row {
        enum class Kind { Request, Slot, Variable, Commands, Events };
        Kind kind = Kind::Request;
        std::size_t index = 0;  // into the record's requests, slots or variables
        QString label;
        int top = 0;
        int height = 0;
    };

    void layoutRows();
    // Whether the record has rows or commands the layout has not (refresh() not called yet).
    bool stale() const;
    int rulerHeight() const;
    int contentHeight() const;
    int plotLeft() const;
    int plotRight() const;
    double fittedPixelsPerFrame() const;
    double framesPerSecond() const;
    void seekTo(int x);
    void keepCursorVisible();
    QString toolTipAt(QPoint at) const;
    const Row* rowAtY(int y) const;

    // Where frames [from, to) are drawn in `row` (on lane `lane` of the commands), and an event.
    QRect spanBox(const Row& row, std::int64_t from, std::int64_t to, int lane = 0) const;
    int eventX(std::int64_t frame) const;

    void paintRuler(QPainter& painter) const;
    void paintRequest(QPainter& painter, const Row& row, bool dark) const;
    void paintSlot(QPainter& painter, const Row& row, bool dark) const;
    void paintVariable(QPainter& painter, const Row& row) const;
    void paintCommands(QPainter& painter, const Row& row, bool dark) const;
    void paintEvents(QPainter& painter, const Row& row) const;
    // A box with `text` inside when it fits.
    void paintSpan(QPainter& painter, QRect box, const QColor& fill, const QString& text) const;

    const PreviewSession* session_ = nullptr;
    std::vector<Row> rows_;
    QStringList actorNames_;  // the session's actors, by scene user index
    std::vector<int> commandLanes_;  // the lane of each command, so that overlapping ones stack
    int laneCount_ = 1;
    // Fitted: every frame played shows; zoomed: zoom_ pixels a frame from frame origin_ on.
    bool fitted_ = true;
    double zoom_ = 4;
    double origin_ = 0;
    std::int64_t lastSeek_ = -1;
};

}  // namespace somod::editor
