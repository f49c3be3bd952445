// somod's preview (issue 15, first part; docs/modeler.md "Preview") used as a designer would: the
// desk's open_1 rehearsed with a test actor, scrubbed back and forth, edited while it plays.
#include <QComboBox>
#include <QDir>
#include <QPainter>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include "document.h"
#include "guitest.h"
#include "objectview.h"
#include "previewdesk.h"
#include "previewpanel.h"
#include "somod/runtime/actor/articulatedactor.h"
#include "undocommands.h"
#include "viewmath.h"

using namespace somod;

namespace {

struct Desk : guitest::PreviewDesk {
    int drawer() const
    {
        const auto& parts = document->object().parts;
        for (std::size_t p = 0; p < parts.size(); ++p)
            if (parts[p].name == "drawer1")
                return int(p);
        return -1;
    }
    // How far the first drawer is drawn from where it rests (mm).
    float drawerOut()
    {
        const auto* item = view->scene().find({FeatureKind::Part, drawer()});
        const auto rest = view::partWorlds(document->object())[std::size_t(drawer())];
        return (item->world.column(3) - rest.column(3)).toVector3D().length();
    }
    QVector3D leftWrist()
    {
        const auto& actor = dynamic_cast<const runtime::ArticulatedActor&>(scene().user(0));
        const Eigen::Vector3d at = actor.handFrame(0).translation();
        return {float(at.x()), float(at.y()), float(at.z())};
    }
};

bool choose(QComboBox* box, const QString& text)
{
    const int at = box->findText(text);
    box->setCurrentIndex(at);
    return at >= 0;
}

}  // namespace

class PreviewTest : public QObject {
    Q_OBJECT
private slots:
    void rehearsesOpen1WithATestActorAndScrubs();
    void anEditWhilePreviewingPlaysAgainToTheSameFrame();
    void anInvalidEditPausesAndSaysWhy();
    void aPreviewSavesAsAScenarioThatReplaysAndLoadsBack();
};

void PreviewTest::rehearsesOpen1WithATestActorAndScrubs()
{
    Desk desk;
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    QCOMPARE(desk.panel->session().actorCount(), 1);
    QCOMPARE(desk.panel->findChild<QComboBox*>("previewWho")->currentText(), QString("test1"));
    auto* interactions = desk.panel->findChild<QComboBox*>("previewInteractions");
    QVERIFY(!choose(interactions, "close_1"));  // the drawer is closed: only open_1 is offered
    QVERIFY(choose(interactions, "open_1"));
    QTest::mouseClick(desk.panel->findChild<QPushButton*>("previewAsk"), Qt::LeftButton);
    QTest::mouseClick(desk.panel->findChild<QPushButton*>("previewPlay"), Qt::LeftButton);
    QVERIFY(desk.panel->playing());
    QVERIFY(QTest::qWaitFor([&] { return desk.scene().requestCount() > 0 && desk.scene().requestState(0).ended_(); }, 30000));
    QTRY_VERIFY_WITH_TIMEOUT(desk.drawerOut() > 100, 10000);  // the drawer drawn open
    QTest::mouseClick(desk.panel->findChild<QPushButton*>("previewPlay"), Qt::LeftButton);
    QVERIFY(!desk.panel->playing());
    QCOMPARE(runtime::toString(desk.scene().requestState(0).status), std::string_view("done"));
    QCOMPARE(desk.scene().requestState(0).user, std::optional<std::uint32_t>(0));  // by test1
    QVERIFY(desk.scene().user(0).position().z() < 1500);  // who walked to the desk
    QCOMPARE(desk.view->simulation()->actorCount(), std::size_t(1));
    // Now the drawer is open, close_1 is offered.
    QTRY_VERIFY(choose(interactions, "close_1"));
    const auto end = desk.panel->session().frame();
    const float open = desk.drawerOut();
    QDir().mkpath(SOMOD_SCREENSHOTS);
    QVERIFY(desk.view->grabWithView(&desk.window).save(QString(SOMOD_SCREENSHOTS) + "/preview-desk-open_1.png"));

    // The frame slider back to 0: the drawer at rest, the actor where it started; to the middle
    // and to the end again: the same frames as played (the preview is deterministic).
    auto* slider = desk.panel->findChild<QSlider*>("previewFrame");
    QCOMPARE(slider->maximum(), int(end));
    slider->setValue(0);
    QCOMPARE(desk.panel->session().frame(), 0);
    QCOMPARE(desk.drawerOut(), 0.f);
    slider->setValue(int(end / 2));
    const QVector3D middle = desk.leftWrist();
    slider->setValue(int(end));
    QCOMPARE(desk.panel->session().frame(), end);
    QVERIFY(std::abs(desk.drawerOut() - open) < 0.01f);
    slider->setValue(int(end / 2));  // back from the end: played again from frame 0
    QVERIFY(desk.leftWrist().distanceToPoint(middle) < 1e-3f);
}

void PreviewTest::anEditWhilePreviewingPlaysAgainToTheSameFrame()
{
    Desk desk;
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    std::string error;
    QVERIFY2(desk.panel->session().ask(0, "open_1", error), error.c_str());
    // To the frame where the hand has reached the drawer's handle (the request's gesture ends).
    auto& session = desk.panel->session();
    std::int64_t reached = -1;
    const auto gesture = *desk.scene().instance(0).definition().names().find(FeatureKind::Gesture, "gest1");
    const runtime::GestureTask task{0, gesture, Hand::Left};
    for (int i = 0; i < 600 && reached < 0; ++i) {
        desk.panel->step();
        const Eigen::Vector3d target = desk.scene().gestureTarget(task).translation();
        if (desk.leftWrist().distanceToPoint(QVector3D(float(target.x()), float(target.y()), float(target.z()))) < 5)
            reached = session.frame();
    }
    QVERIFY(reached > 0);
    const QVector3D before = desk.leftWrist();

    // The designer moves the gesture's hand 80 mm up while the preview is there: the object is
    // compiled anew and played again to the same frame, with the hand where the gesture now is.
    auto gest1 = desk.document->object().gestures[gesture];
    gest1.handMatrix.at(3, 1) += 80;
    desk.document->undoStack()->push(
        new editor::ChangeFeature<FeatureKind::Gesture>(desk.document.get(), int(gesture), gest1, "move gest1"));
    QCOMPARE(session.frame(), reached);
    QCOMPARE(session.requests().size(), std::size_t(1));
    const QVector3D after = desk.leftWrist();
    qInfo() << "wrist before" << before << "after" << after;
    QVERIFY2(after.y() - before.y() > 40, qPrintable(QString("the hand rose %1 mm").arg(after.y() - before.y())));
    // Undo: back where it was.
    desk.document->undoStack()->undo();
    QCOMPARE(session.frame(), reached);
    QVERIFY(desk.leftWrist().distanceToPoint(before) < 1e-3f);
}

void PreviewTest::anInvalidEditPausesAndSaysWhy()
{
    Desk desk;
    QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
    std::string error;
    QVERIFY(desk.panel->session().ask(0, "open_1", error));
    desk.panel->play();
    // A command that names a part the object does not have makes it invalid.
    auto& object = desk.document->object();
    std::size_t command = 0;
    while (command < object.commands.size() && object.commands[command].name != "open_1")
        ++command;
    QVERIFY(command < object.commands.size());
    auto broken = object.commands[command];
    broken.part = "no_such_part";
    desk.document->undoStack()->push(
        new editor::ChangeFeature<FeatureKind::Command>(desk.document.get(), int(command), broken, "break"));
    QVERIFY(!desk.panel->playing());
    QVERIFY2(desk.panel->status().contains("not valid"), qPrintable(desk.panel->status()));
    QVERIFY(desk.panel->status().contains("no_such_part"));
    // The preview keeps the last valid object; undo makes it whole again.
    QVERIFY(desk.panel->session().player());
    desk.document->undoStack()->undo();
    QVERIFY(desk.panel->status().isEmpty());
}

void PreviewTest::aPreviewSavesAsAScenarioThatReplaysAndLoadsBack()
{
    QTemporaryDir dir;
    const QString saved = dir.filePath("desk_preview.json");
    std::string finalState;
    std::int64_t frame = 0;
    {
        Desk desk;
        QVERIFY(QTest::qWaitForWindowExposed(&desk.window));
        std::string error;
        QVERIFY(desk.panel->session().ask(0, "open_1", error));
        for (int i = 0; i < 600 && !desk.panel->session().player()->finished(); ++i)
            desk.panel->step();
        QVERIFY(desk.panel->session().player()->finished());
        finalState = desk.panel->session().player()->finalState();
        frame = desk.panel->session().frame();
        QString why;
        QVERIFY2(desk.panel->saveTo(saved, why), qPrintable(why));
    }
    // What `sotool play` runs replays it to the same final state.
    QCOMPARE(guitest::replayedFinalState(saved), finalState);
    // And a new preview of the desk loads it back, at its frame.
    Desk again;
    QString why;
    QVERIFY2(again.panel->loadFrom(saved, why), qPrintable(why));
    QCOMPARE(again.panel->session().frame(), frame);
    QCOMPARE(again.panel->session().requests().size(), std::size_t(1));
    QCOMPARE(again.panel->findChild<QSpinBox*>("previewActors")->value(), 1);
    QCOMPARE(again.panel->session().player()->finalState(), finalState);
}

QTEST_MAIN(PreviewTest)
#include "preview_test.moc"
