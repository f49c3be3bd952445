// The preview's timeline (issue 15; docs/modeler.md "Timeline") used as a designer would: the
// desk's open_1 read off its rows and scrubbed by dragging, three actors through the automatic
// door on three slots, what goes wrong (a request found unavailable, a gesture out of reach)
// marked at the frame it happened, the ruler at 30 s and at 30 frames, two commands at once.
#include <QHBoxLayout>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QToolTip>
#include <QVBoxLayout>
#include <set>
#include <sstream>

#include "document.h"
#include "guitest.h"
#include "objectview.h"
#include "previewpanel.h"
#include "previewtimeline.h"
#include "undocommands.h"

using namespace somod;
using Record = editor::PreviewRecord;
using Timeline = editor::PreviewTimeline;

namespace {

// somod's view and Preview dock with the timeline under them, as the main window lays them out,
// the timeline's seeks going to the panel.
struct Preview {
    std::unique_ptr<editor::Document> document;  // outlives the window
    QWidget window;
    view::ObjectView* view = new view::ObjectView;
    editor::PreviewPanel* panel = new editor::PreviewPanel(view);
    Timeline* timeline = new Timeline;
    explicit Preview(const QString& file)
    {
        std::vector<Diagnostic> diagnostics;
        document = editor::Document::open(guitest::sourcePath(file), diagnostics);
        auto* layout = new QVBoxLayout(&window);
        auto* top = new QHBoxLayout;
        top->addWidget(view, 1);
        top->addWidget(panel);
        layout->addLayout(top, 1);
        auto* scroll = new QScrollArea;
        scroll->setWidgetResizable(true);
        scroll->setWidget(timeline);
        scroll->setMinimumHeight(300);
        layout->addWidget(scroll, 1);
        window.resize(1400, 1000);
        view->setDocument(document.get());
        panel->setDocument(document.get());
        timeline->setSession(&panel->session());
        QObject::connect(timeline, &Timeline::seekRequested, panel, [this](std::int64_t frame) {
            panel->seek(frame);
            timeline->refresh();
        });
        window.show();
    }
    editor::PreviewSession& session() { return panel->session(); }
    const Record& record() { return session().record(); }
    const runtime::Scene& scene() { return session().player()->scene(); }
    void ask(std::size_t actor, const std::string& interaction)
    {
        std::string error;
        QVERIFY2(session().ask(actor, interaction, error), error.c_str());
    }
    // Steps (the panel's Step button) until every request asked has ended.
    bool playUntilTheRequestsEnd(int maxFrames = 3000)
    {
        for (int i = 0; i < maxFrames; ++i) {
            bool allEnded = scene().requestCount() == session().requests().size();
            for (std::uint32_t r = 0; r < scene().requestCount(); ++r)
                allEnded = allEnded && scene().requestState(r).ended_();
            if (allEnded) {
                timeline->refresh();
                return true;
            }
            panel->step();
        }
        return false;
    }
    int row(const QString& label) const { return int(timeline->rowLabels().indexOf(label)); }
    // The middle of frames [from, to) in a row, where a press lands on what is drawn there.
    QPoint at(const QString& rowLabel, std::int64_t from, std::int64_t to) const
    {
        return {(timeline->xOf(from) + timeline->xOf(to)) / 2, timeline->rowRect(row(rowLabel)).center().y()};
    }
    std::uint32_t behavior(const std::string& name) const
    {
        const auto& behaviors = document->object().behaviors;
        for (std::size_t b = 0; b < behaviors.size(); ++b)
            if (behaviors[b].name == name)
                return std::uint32_t(b);
        return Record::none;
    }
};

// A record in words, every row and span, to compare two records.
std::string describe(const Record& record)
{
    std::ostringstream out;
    out << "end " << record.end() << "\n";
    for (const auto& row : record.requests()) {
        out << row.label << " " << runtime::toString(row.status) << ":";
        for (const auto& span : row.spans)
            out << " " << span.name << "[" << span.from << "," << span.to << ")";
        out << "\n";
    }
    for (const auto& slot : record.positionSlots()) {
        out << slot.label << ":";
        for (const auto& holder : slot.holders)
            out << " " << holder.user << "[" << holder.from << "," << holder.to << ")";
        out << "\n";
    }
    for (const auto& variable : record.variables()) {
        out << variable.name << " " << variable.low << ".." << variable.high << ":";
        for (const auto& step : variable.steps)
            out << " " << step.frame << "=" << step.value;
        out << "\n";
    }
    for (const auto& command : record.commands())
        out << command.command << "[" << command.from << "," << command.to << ")" << (command.running ? " running" : "") << "\n";
    for (const auto& event : record.events())
        out << event.frame << " " << record.describe(event) << "\n";
    return out.str();
}

// The mouse wheel turned by `notches` over `at`, with Ctrl (zoom) or Shift (pan).
void turnWheel(QWidget* widget, QPoint at, int notches, Qt::KeyboardModifiers modifiers)
{
    QWheelEvent wheel(at, widget->mapToGlobal(at), {}, QPoint(0, 120 * notches), Qt::NoButton, modifiers,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &wheel);
}

// The instructions a request's row shows, one a span, in order.
QStringList spanNames(const Record::RequestRow& row)
{
    QStringList names;
    for (const auto& span : row.spans)
        names << QString::fromStdString(span.name);
    return names;
}

}  // namespace

class TimelineTest : public QObject {
    Q_OBJECT
private slots:
    void showsTheDesksOpen1AndDraggingMovesTheFrame();
    void threeActorsOnTheAutomaticDoorShowThreeSlots();
    void aRequestFoundUnavailableIsMarkedWhereItEnded();
    void aGestureOutOfReachIsMarkedWhereTheHandStopped();
    void readsAtThirtySecondsAndZoomedToThirtyFrames();
    void overlappingCommandsGoOnLanesOfTheirOwn();
    void aCommandTakenOverEndsWhereItsThreadMovesOn();
    void aRequestAskedAfterGoingBackKeepsTheRecordAsAReplayWouldMakeIt();
};

void TimelineTest::showsTheDesksOpen1AndDraggingMovesTheFrame()
{
    Preview desk("templates/desk/desk.so");
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    desk.ask(0, "open_1");
    QVERIFY(desk.playUntilTheRequestsEnd());
    QCOMPARE(runtime::toString(desk.scene().requestState(0).status), std::string_view("done"));
    auto* timeline = desk.timeline;
    QCOMPARE(timeline->objectName(), QString("previewTimeline"));

    // A row for the request, the desk's four positions, its seven variables, commands, events.
    const QStringList expected{"test1: open_1", "slot pos_desk", "slot pos1", "slot pos2", "slot pos3",
                               "var open_1", "var open_2", "var open_3", "var open_book", "var lampmoved",
                               "var true", "var false", "commands", "events"};
    QCOMPARE(timeline->rowLabels(), expected);
    QCOMPARE(timeline->rowCount(), int(expected.size()));
    // Every row fits: the scroll area scrolls rather than squeezing them.
    QVERIFY(timeline->height() >= timeline->rowRect(timeline->rowCount() - 1).bottom());

    // open_1's plan as its thread went through it: the local instructions (CheckVar, VrClue,
    // SetVar) run within a frame; the walk, the gesture and the drawer's command take frames.
    const auto& request = desk.record().requests().at(0);
    QCOMPARE(spanNames(request), QStringList({"UserGoTo", "UserDoGest", "DoCmd"}));
    const std::uint32_t open1 = desk.behavior("open_1");
    const auto& plan = desk.document->object().behaviors[open1].plan;
    for (const auto& span : request.spans) {
        QCOMPARE(span.behavior, open1);
        QCOMPARE(plan.at(span.instruction).name, span.name);
    }
    const auto& doCmd = request.spans.back();
    QCOMPARE(doCmd.to, desk.scene().requestState(0).ended);

    // pos1 held by test1 from its UserGoTo to the end; the other positions by no one.
    const auto& positions = desk.record().positionSlots();
    QCOMPARE(positions.at(1).label, std::string("pos1"));
    QCOMPARE(positions[1].holders.size(), std::size_t(1));
    QCOMPARE(positions[1].holders[0].user, 0u);
    QCOMPARE(desk.session().scenario().actors.at(0).name, std::string("test1"));
    QCOMPARE(positions[1].holders[0].from, request.spans.front().from);
    QCOMPARE(positions[1].holders[0].to, doCmd.to);
    QVERIFY(positions[0].holders.empty() && positions[2].holders.empty() && positions[3].holders.empty());

    // The drawer's command from its DoCmd, the variable set before it, a reach within tolerance.
    QCOMPARE(desk.record().commands().size(), std::size_t(1));
    const auto& command = desk.record().commands()[0];
    QCOMPARE(command.command, std::string("open_1"));
    QCOMPARE(command.from, doCmd.from);
    QVERIFY(!command.running);
    const auto& open1Variable = desk.record().variables().at(0);
    QCOMPARE(open1Variable.steps.size(), std::size_t(2));
    QCOMPARE(open1Variable.steps[1].value, 1.0);
    QCOMPARE(open1Variable.steps[1].frame, doCmd.from);  // SetVar ran in the frame DoCmd began
    QVERIFY(!desk.record().events().empty());
    for (const auto& event : desk.record().events())
        QVERIFY2(event.kind == Record::Event::Kind::Reach && !event.error, event.message.c_str());

    // Fitted: the whole of what was played spans the width, frame boundaries land where drawn.
    const std::int64_t end = desk.session().furthest();
    QCOMPARE(end, desk.session().frame());
    QVERIFY(timeline->xOf(end) <= timeline->width());
    QVERIFY(timeline->xOf(end) > timeline->width() * 3 / 4);
    for (const std::int64_t f : {std::int64_t(0), end / 3, end})
        QCOMPARE(timeline->frameAt(timeline->xOf(f)), f);

    // Pressing at a third and dragging to the middle moves the preview to those frames, and the
    // cursor with it.
    QSignalSpy seeks(timeline, &Timeline::seekRequested);
    const int y = timeline->rowRect(desk.row("test1: open_1")).center().y();
    QTest::mousePress(timeline, Qt::LeftButton, {}, QPoint(timeline->xOf(end / 3), y));
    QCOMPARE(desk.session().frame(), end / 3);
    QTest::mouseMove(timeline, QPoint(timeline->xOf(end / 2), y));
    QCOMPARE(desk.session().frame(), end / 2);
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, QPoint(timeline->xOf(end / 2), y));
    QCOMPARE(seeks.size(), 2);
    QCOMPARE(seeks.last().at(0).value<std::int64_t>(), end / 2);
    const QImage picture = timeline->grab().toImage();
    const QColor cursor = timeline->palette().color(QPalette::Highlight);
    const int x = timeline->xOf(end / 2);
    QVERIFY(picture.pixelColor(x, y) == cursor || picture.pixelColor(x - 1, y) == cursor);
    // Past the end is the end: the timeline asks for no frame it has not played.
    QTest::mousePress(timeline, Qt::LeftButton, {}, QPoint(timeline->width() - 2, y));
    QCOMPARE(seeks.last().at(0).value<std::int64_t>(), end);
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, QPoint(timeline->width() - 2, y));
    // The arrow keys step a frame back and on.
    QTest::keyClick(timeline, Qt::Key_Left);
    QCOMPARE(desk.session().frame(), end - 1);
    QTest::keyClick(timeline, Qt::Key_Right);
    QCOMPARE(desk.session().frame(), end);

    // A double-click on the DoCmd span, or on the drawer's command, asks for that instruction.
    QSignalSpy activated(timeline, &Timeline::instructionActivated);
    const std::uint32_t doCmdIndex = doCmd.instruction;
    QCOMPARE(plan.at(doCmdIndex).name, std::string("DoCmd"));
    QTest::mouseDClick(timeline, Qt::LeftButton, {}, desk.at("test1: open_1", doCmd.from, doCmd.to));
    QCOMPARE(activated.size(), 1);
    QCOMPARE(activated[0].at(0).value<std::uint32_t>(), open1);
    QCOMPARE(activated[0].at(1).value<std::uint32_t>(), doCmdIndex);
    const auto hit = timeline->hitAt(desk.at("commands", command.from, command.to));
    QVERIFY(hit && hit->kind == Timeline::Hit::Kind::Command);
    QCOMPARE(hit->instruction, doCmdIndex);
    // The walk is the instruction before the gesture.
    const auto& walk = request.spans.front();
    QTest::mouseDClick(timeline, Qt::LeftButton, {}, desk.at("test1: open_1", walk.from, walk.to));
    QCOMPARE(activated.size(), 2);
    QCOMPARE(activated[1].at(1).value<std::uint32_t>(), walk.instruction);

    // Ctrl and the wheel zoom in about the mouse, and out again to fit.
    const double fitted = timeline->pixelsPerFrame();
    const QPoint middle = desk.at("test1: open_1", end / 2, end / 2);
    const std::int64_t under = timeline->frameAt(middle.x());
    turnWheel(timeline, middle, 2, Qt::ControlModifier);
    QVERIFY(timeline->pixelsPerFrame() > fitted * 1.4);
    QVERIFY(std::abs(timeline->frameAt(middle.x()) - under) <= 1);
    timeline->fit();
    QCOMPARE(timeline->pixelsPerFrame(), fitted);

    desk.panel->seek(end * 2 / 3);
    timeline->refresh();
    guitest::screenshot(timeline, "preview-timeline-desk");
    // And in a dark theme, to look at: the colours come from the palette.
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(0x2b, 0x2b, 0x2b));
    dark.setColor(QPalette::WindowText, QColor(0xdd, 0xdd, 0xdd));
    dark.setColor(QPalette::Base, QColor(0x1e, 0x1e, 0x1e));
    dark.setColor(QPalette::AlternateBase, QColor(0x26, 0x26, 0x26));
    dark.setColor(QPalette::Text, QColor(0xdd, 0xdd, 0xdd));
    dark.setColor(QPalette::Mid, QColor(0x60, 0x60, 0x60));
    dark.setColor(QPalette::Link, QColor(0x6a, 0xa8, 0xff));
    dark.setColor(QPalette::Highlight, QColor(0x3d, 0xae, 0xe9));
    timeline->setPalette(dark);
    guitest::screenshot(timeline, "preview-timeline-desk-dark");
}

void TimelineTest::threeActorsOnTheAutomaticDoorShowThreeSlots()
{
    Preview door("templates/autodoor/autodoor.so");
    QVERIFY(QTest::qWaitForWindowExposed(&door.window));
    door.panel->findChild<QSpinBox*>("previewActors")->setValue(3);
    QCOMPARE(door.session().actorCount(), 3);
    for (std::size_t actor = 0; actor < 3; ++actor)
        door.ask(actor, "enter");
    QVERIFY(door.playUntilTheRequestsEnd());
    const QStringList labels = door.timeline->rowLabels();
    QCOMPARE(labels.mid(0, 3), QStringList({"test1: enter", "test2: enter", "test3: enter"}));
    for (std::uint32_t r = 0; r < 3; ++r)
        QCOMPARE(runtime::toString(door.record().requests()[r].status), std::string_view("done"));
    // The door's 17 positions, the four of a name told apart.
    QVERIFY(labels.contains("slot pos_in #1") && labels.contains("slot pos_in #4") && labels.contains("slot pos"));
    QCOMPARE(labels.filter(QRegularExpression("^slot ")).size(), 17);

    // Each actor sent to slots of its own: at some frame three slots are held by three actors.
    const auto& positions = door.record().positionSlots();
    bool threeAtOnce = false;
    std::set<std::uint32_t> holders;
    for (std::int64_t f = 0; f < door.record().end() && !threeAtOnce; ++f) {
        std::set<std::uint32_t> now;
        int held = 0;
        for (const auto& slot : positions)
            for (const auto& holder : slot.holders)
                if (holder.from <= f && f < holder.to) {
                    now.insert(holder.user);
                    ++held;
                }
        threeAtOnce = held == 3 && now == std::set<std::uint32_t>{0, 1, 2};
    }
    QVERIFY(threeAtOnce);
    // Each request's thread went through enter and a go_ behavior, its walks on spans of their own.
    for (std::uint32_t r = 0; r < 3; ++r) {
        const QStringList names = spanNames(door.record().requests()[r]);
        QVERIFY2(names.count("UserGoTo") >= 2, qPrintable(names.join(' ')));
    }

    // The door opened and closed: its commands, and state_open's step plot going 0, 1, 0.
    QStringList commands;
    for (const auto& command : door.record().commands())
        commands << QString::fromStdString(command.command);
    QVERIFY2(commands.contains("opendoor") && commands.contains("closedoor"), qPrintable(commands.join(' ')));
    const auto& stateOpen = door.record().variables().at(0);
    QCOMPARE(stateOpen.name, std::string("state_open"));
    QCOMPARE(stateOpen.high, 1.0);
    QVERIFY(stateOpen.steps.size() >= 3);
    QCOMPARE(stateOpen.steps.back().value, 0.0);
    // The timeline gives the overlapping commands lanes of their own, within its row.
    const QRect commandsRow = door.timeline->rowRect(door.row("commands"));
    QVERIFY(commandsRow.height() >= door.timeline->rowRect(door.row("events")).height());

    door.panel->seek(door.session().furthest() / 2);
    door.timeline->refresh();
    guitest::screenshot(door.timeline, "preview-timeline-autodoor");
}

void TimelineTest::aRequestFoundUnavailableIsMarkedWhereItEnded()
{
    // test1 asks for open_1 twice: the second waits for the first, then finds the drawer open.
    Preview desk("templates/desk/desk.so");
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    desk.ask(0, "open_1");
    desk.ask(0, "open_1");
    QVERIFY(desk.playUntilTheRequestsEnd());
    QCOMPARE(desk.timeline->rowLabels().mid(0, 2), QStringList({"test1: open_1", "test1: open_1"}));
    const auto& second = desk.record().requests().at(1);
    QCOMPARE(runtime::toString(second.status), std::string_view("unavailable"));
    QVERIFY(second.spans.empty());
    const std::int64_t ended = desk.scene().requestState(1).ended;
    QVERIFY(ended >= desk.record().requests()[0].spans.back().to);

    std::optional<std::size_t> unavailable;
    for (std::size_t e = 0; e < desk.record().events().size(); ++e)
        if (desk.record().events()[e].kind == Record::Event::Kind::Unavailable)
            unavailable = e;
    QVERIFY(unavailable);
    const auto& event = desk.record().events()[*unavailable];
    QVERIFY(event.error);
    QCOMPARE(event.request, 1u);
    QCOMPARE(event.frame, ended);
    // Its marker on the events row, at that frame.
    const auto hit = desk.timeline->hitAt(desk.at("events", ended, ended + 1));
    QVERIFY(hit && hit->kind == Timeline::Hit::Kind::Event);
    QCOMPARE(hit->index, *unavailable);
    // Its tooltip says what happened.
    const QPoint marker = desk.at("events", ended, ended + 1);
    QHelpEvent help(QEvent::ToolTip, marker, desk.timeline->mapToGlobal(marker));
    QApplication::sendEvent(desk.timeline, &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QString("frame %1: test1: open_1: unavailable").arg(ended)), qPrintable(QToolTip::text()));
    guitest::screenshot(desk.timeline, "preview-timeline-unavailable");
}

void TimelineTest::aGestureOutOfReachIsMarkedWhereTheHandStopped()
{
    // The designer moves the drawer's gesture 1.5 m up, out of any hand's reach: open_1 fails at
    // its UserDoGest, and the events row says where, pointing at that instruction.
    Preview desk("templates/desk/desk.so");
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    const auto& gestures = desk.document->object().gestures;
    std::size_t gest1 = 0;
    while (gest1 < gestures.size() && gestures[gest1].name != "gest1")
        ++gest1;
    QVERIFY(gest1 < gestures.size());
    auto raised = gestures[gest1];
    raised.handMatrix.at(3, 1) += 1500;
    desk.document->undoStack()->push(
        new editor::ChangeFeature<FeatureKind::Gesture>(desk.document.get(), int(gest1), raised, "raise gest1"));
    desk.ask(0, "open_1");
    QVERIFY(desk.playUntilTheRequestsEnd());
    const auto& request = desk.record().requests().at(0);
    QCOMPARE(runtime::toString(request.status), std::string_view("failed"));
    QVERIFY2(request.reason.find("out of reach") != std::string::npos, request.reason.c_str());

    const auto& events = desk.record().events();
    const auto reach = std::find_if(events.begin(), events.end(), [](const Record::Event& e) {
        return e.kind == Record::Event::Kind::Reach;
    });
    QVERIFY(reach != events.end());
    QVERIFY(reach->error && reach->errorMm > 50);
    const std::uint32_t open1 = desk.behavior("open_1");
    QCOMPARE(reach->behavior, open1);
    QCOMPARE(desk.document->object().behaviors[open1].plan.at(reach->instruction).name, std::string("UserDoGest"));
    // In the frame after the gesture's last; the scene ends the request it failed in the next
    // frame (a thread failed while the users move is ended by the next frame's scheduler).
    QCOMPARE(reach->frame, request.spans.back().to);
    const std::int64_t ended = desk.scene().requestState(0).ended;
    QCOMPARE(ended, reach->frame + 1);
    QVERIFY(std::any_of(events.begin(), events.end(), [&](const Record::Event& e) {
        return e.kind == Record::Event::Kind::Failed && e.error && e.frame == ended && e.instruction == reach->instruction;
    }));
    QSignalSpy activated(desk.timeline, &Timeline::instructionActivated);
    QTest::mouseDClick(desk.timeline, Qt::LeftButton, {}, desk.at("events", reach->frame, reach->frame + 1));
    QCOMPARE(activated.size(), 1);
    QCOMPARE(activated[0].at(1).value<std::uint32_t>(), reach->instruction);
    guitest::screenshot(desk.timeline, "preview-timeline-out-of-reach");
}

void TimelineTest::readsAtThirtySecondsAndZoomedToThirtyFrames()
{
    // open_1, then the desk alone to 30 s: the whole of it fitted, then Ctrl and the wheel in to
    // about 30 frames across, about the frame under the mouse.
    Preview desk("templates/desk/desk.so");
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    desk.ask(0, "open_1");
    desk.panel->seek(750);
    desk.timeline->refresh();
    auto* timeline = desk.timeline;
    QCOMPARE(desk.session().furthest(), 750);
    QVERIFY(timeline->xOf(750) <= timeline->width());
    guitest::screenshot(timeline, "preview-timeline-30s");

    const int y = timeline->rowRect(0).center().y();
    const int x = timeline->xOf(45);
    const QRect plot = timeline->plotRect();
    for (int i = 0; i < 40 && plot.width() / timeline->pixelsPerFrame() > 30; ++i)
        turnWheel(timeline, QPoint(x, y), 1, Qt::ControlModifier);
    const std::int64_t across = timeline->frameAt(plot.right()) - timeline->frameAt(plot.left());
    QVERIFY2(across <= 32 && across >= 25, qPrintable(QString::number(across)));
    QCOMPARE(timeline->frameAt(x), 45);
    guitest::screenshot(timeline, "preview-timeline-30-frames");
    // Shift and the wheel pan it; the whole of it again when zoomed back out.
    turnWheel(timeline, QPoint(x, y), -1, Qt::ShiftModifier);
    QVERIFY(timeline->frameAt(x) > 45);
    for (int i = 0; i < 40; ++i)
        turnWheel(timeline, QPoint(x, y), -1, Qt::ControlModifier);
    QCOMPARE(timeline->xOf(0), plot.left());
    QCOMPARE(timeline->xOf(750), plot.right());
}

void TimelineTest::overlappingCommandsGoOnLanesOfTheirOwn()
{
    // test1 opens the drawer while test2 moves the lamp: the two commands overlap in time.
    Preview desk("templates/desk/desk.so");
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    desk.panel->findChild<QSpinBox*>("previewActors")->setValue(2);
    desk.ask(0, "open_1");
    desk.ask(1, "move_lamp");
    QVERIFY(desk.playUntilTheRequestsEnd());
    const auto& commands = desk.record().commands();
    QCOMPARE(commands.size(), std::size_t(2));
    QCOMPARE(commands[0].command, std::string("open_1"));
    QCOMPARE(commands[1].command, std::string("move_lamp"));
    QVERIFY(commands[1].from < commands[0].to);
    // Two lanes, each command found on its own where both run.
    const QRect row = desk.timeline->rowRect(desk.row("commands"));
    QVERIFY(row.height() > desk.timeline->rowRect(desk.row("events")).height() * 3 / 2);
    const int x = (desk.timeline->xOf(commands[1].from) + desk.timeline->xOf(commands[0].to)) / 2;
    const auto upper = desk.timeline->hitAt(QPoint(x, row.top() + row.height() / 4));
    const auto lower = desk.timeline->hitAt(QPoint(x, row.bottom() - row.height() / 4));
    QVERIFY(upper && lower);
    QCOMPARE(upper->index, std::size_t(0));
    QCOMPARE(lower->index, std::size_t(1));
    QCOMPARE(desk.document->object().behaviors[desk.behavior("move_lamp")].plan.at(lower->instruction).name,
             std::string("DoCmd"));
    // Both were sent to the desk's one pos1: its row holds both, overlapping at first.
    const auto& positions = desk.record().positionSlots();
    const auto pos1 = std::find_if(positions.begin(), positions.end(), [](const Record::SlotRow& s) { return s.label == "pos1"; });
    QVERIFY(pos1 != positions.end());
    const auto heldBy = [&](std::uint32_t user, std::int64_t frame) {
        return std::any_of(pos1->holders.begin(), pos1->holders.end(), [&](const Record::HolderSpan& h) {
            return h.user == user && h.from <= frame && frame < h.to;
        });
    };
    QVERIFY(heldBy(0, 10) && heldBy(1, 10));
}

void TimelineTest::aCommandTakenOverEndsWhereItsThreadMovesOn()
{
    // The object alone opens the drawer, and three frames later closes it: close_1's command takes
    // the drawer over from open_1's, which ends then (the runtime writes no command_end for it).
    Preview desk("templates/desk/desk.so");
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    std::string error;
    QVERIFY(desk.session().ask(std::nullopt, "open_1", error));
    for (int i = 0; i < 3; ++i)
        desk.panel->step();
    QVERIFY2(desk.session().ask(std::nullopt, "close_1", error), error.c_str());
    QVERIFY(desk.playUntilTheRequestsEnd());
    const auto& commands = desk.record().commands();
    QCOMPARE(commands.size(), std::size_t(2));
    QCOMPARE(commands[0].command, std::string("open_1"));
    QVERIFY(!commands[0].running);
    QVERIFY2(commands[0].to <= commands[1].from + 2,
             qPrintable(QString("open_1 ran %1 to %2, close_1 from %3").arg(commands[0].from).arg(commands[0].to).arg(commands[1].from)));
    QVERIFY(commands[1].to > commands[1].from + 5);
}

void TimelineTest::aRequestAskedAfterGoingBackKeepsTheRecordAsAReplayWouldMakeIt()
{
    // Two actors at the automatic door; back to frame 20 and a third request there: the record is
    // cut at frame 20 and goes on with it, which must be what recording from frame 0 makes.
    Preview door("templates/autodoor/autodoor.so");
    QVERIFY(QTest::qWaitForWindowExposed(&door.window));
    door.panel->findChild<QSpinBox*>("previewActors")->setValue(2);
    door.ask(0, "enter");
    QVERIFY(door.playUntilTheRequestsEnd());
    QVERIFY(door.record().end() > 40);
    door.session().seek(20);
    door.ask(1, "enter");
    QCOMPARE(door.record().end(), 20);
    QVERIFY(door.playUntilTheRequestsEnd());
    const std::string kept = describe(door.record());
    // The same object again: the session records it anew from frame 0 to the same frame.
    std::vector<Diagnostic> errors;
    QVERIFY(door.session().setObject(door.document->object(), door.document->fileName().toStdString(), errors));
    QCOMPARE(describe(door.record()), kept);
    QVERIFY2(kept.find("test2: enter done") != std::string::npos, kept.c_str());
}

QTEST_MAIN(TimelineTest)
#include "timeline_test.moc"
