// The preview's test actors dragged on the floor (issue 15; docs/view.md, "Dragging the preview's
// actors"): the designer carries test1 aside with the mouse while it walks to the desk; the
// preview plays again to the same frame with test1 starting from there. Escape and clicks leave
// it where it was.
#include <QDir>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>
#include <QtMath>

#include "document.h"
#include "guitest.h"
#include "objectview.h"
#include "previewdesk.h"
#include "previewpanel.h"
#include "somod/runtime/scene.h"

using namespace somod;

namespace {

QVector3D toQt(const runtime::Vector& v)
{
    return {float(v.x()), float(v.y()), float(v.z())};
}

// The desk in a view with the Preview beside it, test1 asked for open_1 and some frames played.
struct DeskPreview : guitest::PreviewDesk {
    static constexpr int framesPlayed = 20;

    // Shown, framed over the desk and the actor, test1 on its way.
    bool ready()
    {
        if (!QTest::qWaitForWindowExposed(&window))
            return false;
        std::string error;
        if (!session().ask(0, "open_1", error))
            return false;
        for (int i = 0; i < framesPlayed; ++i)
            panel->step();
        view->setStandardView(view::OrbitCamera::Standard::Iso);
        view->frameAll();
        return true;
    }
    editor::PreviewSession& session() { return panel->session(); }
    QVector3D feet(std::uint32_t actor = 0) { return toQt(scene().user(actor).position()); }
    QVector3D start(std::size_t actor = 0) { return toQt(session().scenario().actors[actor].position); }
    QPoint pixel(const QVector3D& point) { return view->project(point).toPoint(); }
    bool inView(const QVector3D& point)
    {
        return QRect(QPoint(0, 0), view->renderWindow()->size()).adjusted(10, 10, -10, -10).contains(pixel(point));
    }
    // Presses at `from`, moves to `to` in steps, as a hand does.
    void pressAndMove(const QPoint& from, const QPoint& to)
    {
        auto* window3d = view->renderWindow();
        QTest::mousePress(window3d, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 8; ++i)
            QTest::mouseMove(window3d, from + (to - from) * i / 8);
    }
};

// Whether a pixel is the test actor's blue body, shaded.
bool body(QRgb p)
{
    return qBlue(p) > qRed(p) + 40 && qBlue(p) > qGreen(p) + 15;
}

}  // namespace

class ActorDragTest : public QObject {
    Q_OBJECT
private slots:
    void dragsTest1OnTheFloorAndPlaysAgain();
    void escapeAndShortClicksLeaveTheActorWhereItWas();
    void aClickOnAPartStillPicksIt();
    void moveActorChangesOneActorAndReplaysToTheSameFrame();
};

void ActorDragTest::dragsTest1OnTheFloorAndPlaysAgain()
{
    DeskPreview desk;
    QVERIFY(desk.ready());
    auto& session = desk.session();
    const auto frame = session.frame();
    QCOMPARE(frame, std::int64_t(DeskPreview::framesPlayed));
    const auto generation = session.generation();
    const QVector3D feet = desk.feet(), start = desk.start();
    QVERIFY2(feet.distanceToPoint(start) > 100, "test1 walks towards the desk");
    // A metre to its side (its left, facing along its yaw: away from the camera's corner).
    const double yaw = desk.scene().user(0).yaw();
    const QVector3D side(float(std::cos(yaw)), 0, float(-std::sin(yaw)));
    const QVector3D target = feet + side * 1000;
    QVERIFY(desk.inView(feet) && desk.inView(target));

    // Over its feet, the cursor says it can be carried.
    auto* window3d = desk.view->renderWindow();
    QTest::mouseMove(window3d, desk.pixel(feet));
    QCOMPARE(window3d->cursor().shape(), Qt::OpenHandCursor);

    QSignalSpy moved(desk.view, &view::ObjectView::actorMoved);
    desk.pressAndMove(desk.pixel(feet), desk.pixel(target));
    QCOMPARE(window3d->cursor().shape(), Qt::ClosedHandCursor);
    // Carried, it is drawn there (its chest), no longer where it stood; the simulation untouched.
    const QImage frameDragged = desk.view->capture();
    QVERIFY(!frameDragged.isNull());
    const auto pixelAt = [&](const QVector3D& point) {
        return frameDragged.pixel((desk.view->project(point) * frameDragged.devicePixelRatio()).toPoint());
    };
    QDir().mkpath(SOMOD_SCREENSHOTS);
    frameDragged.save(QString(SOMOD_SCREENSHOTS) + "/preview-drag-frame.png");
    // The middle of its head (the ball under the skull's top), where the runtime has it and carried.
    const QVector3D head = desk.view->simulation()->actor(0).head() - QVector3D(0, 100, 0);
    const QVector3D carried = head + target - feet;
    QVERIFY2(body(pixelAt(carried)), qPrintable(QColor(pixelAt(carried)).name()));
    QVERIFY2(!body(pixelAt(head)), qPrintable(QColor(pixelAt(head)).name()));
    QCOMPARE(session.generation(), generation);
    QVERIFY(desk.view->grabWithView(&desk.window).save(QString(SOMOD_SCREENSHOTS) + "/preview-drag.png"));

    QTest::mouseRelease(window3d, Qt::LeftButton, {}, desk.pixel(target));
    QCOMPARE(moved.count(), 1);
    QCOMPARE(moved.front().at(0).value<std::size_t>(), std::size_t(0));
    QVERIFY(moved.front().at(1).value<QVector3D>().distanceToPoint(target) < 50);
    QCOMPARE(window3d->cursor().shape(), Qt::ArrowCursor);

    // test1 starts a metre aside, facing the desk; played again with the same request to the same
    // frame, recorded again as far.
    qInfo() << "start" << start << "now" << desk.start() << "target" << target;
    QVERIFY2((desk.start() - start - side * 1000).length() < 50,
             qPrintable(QString("moved by %1 mm").arg((desk.start() - start - side * 1000).length())));
    const auto test1 = session.scenario().actors[0];
    QCOMPARE(test1.yaw, qRadiansToDegrees(std::atan2(-test1.position.x(), -test1.position.z())));
    QVERIFY(session.generation() != generation);
    QCOMPARE(session.frame(), frame);
    QCOMPARE(session.furthest(), frame);
    QCOMPARE(session.requests().size(), std::size_t(1));
    QVERIFY2(desk.panel->status().startsWith("test1 moved to ("), qPrintable(desk.panel->status()));
    qInfo() << "played again, test1 is" << desk.feet().distanceToPoint(target) << "mm from where it was dropped";
    // It walks from the new place.
    session.seek(1);
    QVERIFY2(desk.feet().distanceToPoint(desk.start()) < 100,
             qPrintable(QString("%1 mm from its start").arg(desk.feet().distanceToPoint(desk.start()))));
    QVERIFY(desk.feet().distanceToPoint(start) > 800);
}

void ActorDragTest::escapeAndShortClicksLeaveTheActorWhereItWas()
{
    DeskPreview desk;
    QVERIFY(desk.ready());
    auto& session = desk.session();
    const auto generation = session.generation();
    const QVector3D feet = desk.feet(), start = desk.start();
    auto* window3d = desk.view->renderWindow();
    QSignalSpy moved(desk.view, &view::ObjectView::actorMoved);

    // Escape during a drag: put back, nothing moved.
    desk.pressAndMove(desk.pixel(feet), desk.pixel(feet + QVector3D(800, 0, 0)));
    QTest::keyClick(window3d, Qt::Key_Escape);
    QCOMPARE(window3d->cursor().shape(), Qt::ArrowCursor);
    QTest::mouseRelease(window3d, Qt::LeftButton, {}, desk.pixel(feet + QVector3D(800, 0, 0)));
    // A press that moves 2 pixels is a click.
    desk.pressAndMove(desk.pixel(feet), desk.pixel(feet) + QPoint(2, 0));
    QTest::mouseRelease(window3d, Qt::LeftButton, {}, desk.pixel(feet) + QPoint(2, 0));
    QCOMPARE(moved.count(), 0);
    QCOMPARE(session.generation(), generation);
    QCOMPARE(desk.start(), start);
    QCOMPARE(desk.feet(), feet);
}

void ActorDragTest::aClickOnAPartStillPicksIt()
{
    DeskPreview desk;
    QVERIFY(desk.ready());
    // The desk's top, half-way between its centre and a corner, as the view draws it now.
    const auto* top = desk.view->scene().find({FeatureKind::Part, 0});
    QVERIFY(top);
    const view::Bounds bounds = desk.view->scene().bounds(*top);
    const QVector3D point((bounds.center().x() + bounds.max.x()) / 2, bounds.max.y() - 1,
                          (bounds.center().z() + bounds.max.z()) / 2);
    QVector3D origin, direction;
    desk.view->camera().ray(desk.view->project(point), origin, direction);
    QVERIFY(desk.view->scene().pick(origin, direction) == (view::ItemId{FeatureKind::Part, 0}));
    QSignalSpy picked(desk.view, &view::ObjectView::picked);
    QSignalSpy moved(desk.view, &view::ObjectView::actorMoved);
    QTest::mouseClick(desk.view->renderWindow(), Qt::LeftButton, {}, desk.pixel(point));
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.front().at(1).toInt(), 0);
    QVERIFY(desk.view->selection() == (view::ItemId{FeatureKind::Part, 0}));
    QCOMPARE(moved.count(), 0);
}

void ActorDragTest::moveActorChangesOneActorAndReplaysToTheSameFrame()
{
    std::vector<Diagnostic> diagnostics;
    const auto document = editor::Document::open(guitest::sourcePath("templates/desk/desk.so"), diagnostics);
    QVERIFY(document);
    editor::PreviewSession session;
    QVERIFY(session.setObject(document->object(), document->fileName().toStdString(), diagnostics));
    session.setActorCount(3);
    std::string error;
    QVERIFY2(session.ask(1, "open_1", error), error.c_str());
    session.seek(12);
    session.seek(5);
    const auto before = session.scenario().actors;
    const auto generation = session.generation();

    const runtime::Vector place(-1500, 0, 500);
    QVERIFY(session.moveActor(2, place));
    const auto after = session.scenario().actors;
    QCOMPARE(after.size(), std::size_t(3));
    QVERIFY(after[2].position == place);
    QCOMPARE(after[2].yaw, qRadiansToDegrees(std::atan2(1500., -500.)));  // facing the desk
    for (std::size_t a : {0u, 1u}) {
        QVERIFY(after[a].position == before[a].position);
        QCOMPARE(after[a].yaw, before[a].yaw);
    }
    QVERIFY(session.generation() != generation);
    QCOMPARE(session.frame(), std::int64_t(5));
    QCOMPARE(session.furthest(), std::int64_t(12));  // recorded again as far as it went
    QCOMPARE(session.requests().size(), std::size_t(1));
    QCOMPARE(session.player()->scene().userCount(), std::size_t(3));
    session.seek(0);
    QVERIFY(session.player()->scene().user(2).position() == place);
    const double turn = session.player()->scene().user(2).yaw() - qDegreesToRadians(after[2].yaw);
    QVERIFY(std::abs(std::remainder(turn, 2 * M_PI)) < 1e-9);

    // No fourth actor.
    const auto moved = session.generation();
    QVERIFY(!session.moveActor(3, place));
    QCOMPARE(session.generation(), moved);
}

QTEST_MAIN(ActorDragTest)
#include "actordrag_test.moc"
