// soview used as a person would (docs/soview.md): open the computer scenario, play it with the
// tool bar, watch the actor's hand reach the floppy, follow the actor; bad files get diagnostics.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QTreeWidget>

#include "guitest.h"
#include "interactionpanel.h"
#include "scenedrawing.h"
#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/scenario.h"
#include "directhand.h"
#include "viewerwindow.h"
#include "somod/runtime/directinteraction.h"

using namespace somod;

namespace {

std::filesystem::path source(const char* relative)
{
    return guitest::sourcePath(relative).toStdString();
}

// The box around the drawn part of `instance` called `name`, now.
view::Bounds partBounds(const view::SceneDrawing& drawing, const runtime::Scene& scene, std::size_t instance,
                        const std::string& name)
{
    const auto& parts = scene.instance(std::uint32_t(instance)).definition().model().parts;
    for (const auto& item : drawing.object(instance).items())
        if (item.id.kind == FeatureKind::Part && parts[std::size_t(item.id.index)].name == name)
            return drawing.object(instance).bounds(item);
    return {};
}

// Where the drawn wrist of the articulated actor's hand `side` (0 left) is now; it is drawn
// where the runtime has the actor's hand.
QVector3D wrist(const view::SceneDrawing& drawing, const runtime::Scene& scene, int side)
{
    const auto& actor = dynamic_cast<const runtime::ArticulatedActor&>(scene.user(0));
    const int joint = actor.kit().model->body.roles.wrist[std::size_t(side)];
    for (const auto& piece : drawing.actor(0).pieces())
        if (piece.joint == joint) {
            const QVector3D drawn = piece.world.map(QVector3D());
            const Eigen::Vector3d hand = actor.handFrame(side).translation();
            const QVector3D runtimeHand(float(hand.x()), float(hand.y()), float(hand.z()));
            if (drawn.distanceToPoint(runtimeHand) > 0.5f)
                return {1e6f, 1e6f, 1e6f};  // not where the runtime has it: the test fails
            return drawn;
        }
    return {1e6f, 1e6f, 1e6f};
}

// Saves the window with its 3D view painted in, in the build's screenshots folder.
bool saveShot(viewer::ViewerWindow& window, const QString& name)
{
    QDir().mkpath(SOMOD_SCREENSHOTS);
    const QImage shot = window.grabWithView();
    return !shot.isNull() && shot.save(QString(SOMOD_SCREENSHOTS) + "/" + name + ".png");
}

// Opens `files` in `window` and shows it at 1280 x 720, as a person starting soview would.
bool openAndShow(viewer::ViewerWindow& window, const std::vector<std::filesystem::path>& files)
{
    std::vector<Diagnostic> diagnostics;
    if (!window.open(files, diagnostics))
        return false;
    window.resize(1280, 720);
    window.show();
    return QTest::qWaitForWindowExposed(&window);
}

std::vector<std::filesystem::path> computerScenario()
{
    return {source("tests/scenarios/computer_floppy.json")};
}

}  // namespace

class SoviewTest : public QObject {
    Q_OBJECT
private slots:
    void playsTheComputerScenarioWithTheToolBar();
    void theHandReachesTheFloppyAsDrawn();
    void playsAndPausesAtTheChosenSpeed();
    void followsTheActor();
    void objectsStandInARowWithOneActor();
    void theInteractionWindowRunsTheFloppyScriptAndSavesItAsAScenario();
    void clicksChooseObjectsPlaceActorsAndSendThemWalking();
    void theThreadsPanelShowsTheInstructionEachThreadIsAt();
    void theVirtualHandOpensAClosedDrawerAtItsClue();
    void aMissingGeometryFileIsAPlaceholderThatSaysSo();
    void anEmptyWindowTakesEveryCommandWithoutAScene();
    void aMissingObjectFileIsADiagnostic();
    void aMalformedScenarioIsADiagnosticWithLineAndColumn();
};

void SoviewTest::playsTheComputerScenarioWithTheToolBar()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, computerScenario()));
    auto* step = window.findChild<QAction*>("step");
    QVERIFY(step);
    // One frame at a time with the Step button, until the scenario says it is finished.
    while (!window.player().finished() && window.player().scene().frame() < 2000)
        step->trigger();
    QVERIFY(window.player().finished());
    QVERIFY(window.findChild<QLabel*>("frame")->text().contains("finished"));

    // The same requests played by the runtime alone (what `sotool play` runs) end the same.
    DiagnosticSink sink("computer_floppy.json");
    auto scenario = runtime::readScenario(source("tests/scenarios/computer_floppy.json"), sink);
    QVERIFY(scenario);
    runtime::ScenarioPlayer alone(std::move(*scenario), {});
    alone.useActors(runtime::ScenarioPlayer::Actors::Articulated);
    QVERIFY(alone.load(sink));
    alone.play();
    QCOMPARE(window.player().finalState(), alone.finalState());
    QCOMPARE(window.player().scene().frame(), alone.scene().frame());

    // The panel shows every request done and the variables as they ended.
    auto* requests = window.findChild<QTreeWidget*>("requests");
    QCOMPARE(requests->topLevelItemCount(), 5);
    for (int r = 0; r < 5; ++r)
        QCOMPARE(requests->topLevelItem(r)->text(4), QString("done"));
    auto* variables = window.findChild<QTreeWidget*>("variables");
    QCOMPARE(variables->topLevelItem(0)->text(0), QString("computer"));
    QVERIFY(variables->topLevelItem(0)->childCount() > 0);
    QVERIFY(saveShot(window, "soview-window-end"));
}

void SoviewTest::theHandReachesTheFloppyAsDrawn()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, computerScenario()));
    const auto& scene = window.player().scene();
    const QVector3D start = wrist(window.drawing(), scene, 0);
    const auto floppyAtRest = partBounds(window.drawing(), scene, 0, "floppy");
    // The closest the drawn wrist comes to where take_floppy's hand goes (the runtime's target,
    // which follows the ejected floppy), while the take request runs.
    const auto& names = scene.instance(0).definition().names();
    const auto gesture = names.find(FeatureKind::Gesture, "take_floppy");
    QVERIFY(gesture);
    const runtime::GestureTask task{0, *gesture, Hand::Left};
    float closest = 1e9f;
    std::int64_t closestFrame = -1;
    view::Bounds floppyThen;
    while (!window.player().finished()) {
        window.stepFrame();
        const auto take = window.player().requestId(1);
        if (take == runtime::none || take >= scene.requestCount() ||
            scene.requestState(take).status != runtime::RequestStatus::Running)
            continue;
        const Eigen::Vector3d target = scene.gestureTarget(task).translation();
        const float d = wrist(window.drawing(), scene, 0).distanceToPoint(
            QVector3D(float(target.x()), float(target.y()), float(target.z())));
        if (d < closest) {
            closest = d;
            closestFrame = scene.frame();
            floppyThen = partBounds(window.drawing(), scene, 0, "floppy");
        }
    }
    QVERIFY(closestFrame > 0);
    qInfo() << "closest left wrist to take_floppy's target" << closest << "mm at frame" << closestFrame;
    QVERIFY2(closest < 5, qPrintable(QString("the wrist came no closer than %1 mm").arg(closest)));
    QVERIFY(start.distanceToPoint(wrist(window.drawing(), scene, 0)) > 10);
    // The floppy is drawn where the eject command put it then: 60 mm out along +z.
    QCOMPARE(qRound(floppyThen.max.z() - floppyAtRest.max.z()), 60);

    // Again to that frame, for the picture of the hand on the floppy, seen from the side.
    std::vector<Diagnostic> diagnostics;
    QVERIFY(window.open(computerScenario(), diagnostics));
    while (window.player().scene().frame() < closestFrame)
        window.stepFrame();
    window.follow(0);
    window.setStandardView(view::OrbitCamera::Standard::Right);
    QVERIFY(saveShot(window, "soview-hand-on-floppy"));
}

void SoviewTest::playsAndPausesAtTheChosenSpeed()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, computerScenario()));
    auto* speed = window.findChild<QComboBox*>("speed");
    speed->setCurrentIndex(speed->findText("4x"));
    QCOMPARE(window.speed(), 4.0);
    auto* play = window.findChild<QAction*>("play");
    play->trigger();
    QVERIFY(window.playing());
    QTRY_VERIFY_WITH_TIMEOUT(window.player().scene().frame() >= 10, 10000);
    play->trigger();
    QVERIFY(!window.playing());
    const auto paused = window.player().scene().frame();
    QTest::qWait(200);
    QCOMPARE(window.player().scene().frame(), paused);
    speed->setCurrentIndex(speed->findText("0.25x"));
    QCOMPARE(window.speed(), 0.25);
}

void SoviewTest::followsTheActor()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, computerScenario()));
    auto* follow = window.findChild<QComboBox*>("follow");
    QCOMPARE(follow->count(), 2);  // free, and ann
    QCOMPARE(follow->itemText(1), QString("follow ann"));
    window.follow(0);
    // The actor walks to [1500, 0, 1500] during the third request; the camera goes with her.
    const QImage before = window.capture();
    float farthest = 0;
    while (!window.player().finished()) {
        window.stepFrame();
        const auto head = window.drawing().actor(0).head();
        farthest = std::max(farthest, head.x());
        QVERIFY(std::abs(window.camera().target.x() - head.x()) < 1);
        QVERIFY(std::abs(window.camera().target.z() - head.z()) < 1);
    }
    QVERIFY(farthest > 1000);
    const QImage after = window.capture();
    QVERIFY(!before.isNull() && !after.isNull());
    // Back to the free camera: it stays where it was.
    follow->setCurrentIndex(0);
    QMetaObject::invokeMethod(follow, "activated", Q_ARG(int, 0));
    const QVector3D target = window.camera().target;
    window.stepFrame();
    QCOMPARE(window.camera().target, target);
}

void SoviewTest::objectsStandInARowWithOneActor()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, {source("templates/desk/desk.so"), source("templates/computer/computer.so")}));
    const auto& scene = window.player().scene();
    QCOMPARE(scene.instanceCount(), std::size_t(2));
    QCOMPARE(scene.userCount(), std::size_t(1));
    QCOMPARE(window.drawing().objectCount(), std::size_t(2));
    QVERIFY(scene.instanceFrame(0).translation().x() < scene.instanceFrame(1).translation().x());
    for (int i = 0; i < 10; ++i)
        window.stepFrame();  // no requests: the scene goes on, the actor stands
    QCOMPARE(scene.frame(), 10);
    QVERIFY(saveShot(window, "soview-desk-and-computer"));
}

namespace {

// Chooses `name` in the interaction window's list and presses Start, as a person would; false
// when the object does not offer it now.
bool startFromTheList(viewer::ViewerWindow& window, const QString& name)
{
    auto* list = window.findChild<QListWidget*>("interactions");
    const auto found = list->findItems(name, Qt::MatchExactly);
    if (found.isEmpty())
        return false;
    list->setCurrentItem(found.front());
    QTest::mouseClick(window.findChild<QPushButton*>("start"), Qt::LeftButton);
    return true;
}

QStringList listed(viewer::ViewerWindow& window)
{
    QStringList names;
    auto* list = window.findChild<QListWidget*>("interactions");
    for (int i = 0; i < list->count(); ++i)
        names << list->item(i)->text();
    return names;
}

// Presses Play at 4x and waits until the requests have all ended (soview pauses there).
bool playToTheEnd(viewer::ViewerWindow& window)
{
    auto* speed = window.findChild<QComboBox*>("speed");
    speed->setCurrentIndex(speed->findText("4x"));
    window.findChild<QAction*>("play")->trigger();
    return QTest::qWaitFor([&] { return window.player().finished() && !window.playing(); }, 60000);
}

QPoint pixelOf(const viewer::ViewerWindow& window, const QVector3D& point)
{
    return window.camera().project(point).toPoint();
}

}  // namespace

void SoviewTest::theInteractionWindowRunsTheFloppyScriptAndSavesItAsAScenario()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, {source("templates/computer/computer.so")}));
    auto& panel = window.interactionPanel();
    QCOMPARE(panel.object(), std::optional<std::size_t>(0));
    QCOMPARE(panel.actor(), std::optional<std::size_t>(0));  // the one actor, chosen
    // The thesis' diskette script (appendix 10.4) by hand: each interaction is offered only
    // once the one before has changed the computer's state.
    QVERIFY(!listed(window).contains("take_floppy"));
    for (const char* step : {"eject_floppy", "take_floppy", "put_floppy", "push_floppy"}) {
        QVERIFY2(startFromTheList(window, step), qPrintable(QString("%1 not offered; offered: %2")
                                                                 .arg(step, listed(window).join(", "))));
        QVERIFY(playToTheEnd(window));
        const auto last = window.player().requestId(window.player().scenario().requests.size() - 1);
        QCOMPARE(runtime::toString(window.player().scene().requestState(last).status), std::string_view("done"));
        if (std::string(step) == "take_floppy")
            QVERIFY(saveShot(window, "soview-interaction-window"));
    }
    QCOMPARE(window.player().scenario().requests.size(), std::size_t(4));

    // Saved as a scenario, it replays (what `sotool play` runs) to the same final state.
    QTemporaryDir dir;
    const QString saved = dir.filePath("by_hand.json");
    QString error;
    QVERIFY2(window.saveScenario(saved, error), qPrintable(error));
    QCOMPARE(guitest::replayedFinalState(saved), window.player().finalState());
}

void SoviewTest::clicksChooseObjectsPlaceActorsAndSendThemWalking()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, {source("templates/desk/desk.so"), source("templates/computer/computer.so")}));
    window.setStandardView(view::OrbitCamera::Standard::Top);
    window.frameAll();
    auto& panel = window.interactionPanel();
    const auto& scene = window.player().scene();
    auto centerOf = [&](std::size_t instance) {
        const Eigen::Vector3d at = scene.instanceFrame(std::uint32_t(instance)).translation();
        return QVector3D(float(at.x()), 700, float(at.z()));
    };
    // A click on an object chooses it.
    QTest::mouseClick(window.renderWindow(), Qt::LeftButton, {}, pixelOf(window, centerOf(1)));
    QTRY_COMPARE(panel.object(), std::optional<std::size_t>(1));
    // The panel opens the chosen object's variables and folds the others.
    auto* variables = window.findChild<QTreeWidget*>("variables");
    QVERIFY(variables->topLevelItem(1)->isExpanded());
    QVERIFY(!variables->topLevelItem(0)->isExpanded());
    QTest::mouseClick(window.renderWindow(), Qt::LeftButton, {}, pixelOf(window, centerOf(0)));
    QTRY_COMPARE(panel.object(), std::optional<std::size_t>(0));
    QVERIFY(variables->topLevelItem(0)->isExpanded());
    QVERIFY(!variables->topLevelItem(1)->isExpanded());

    // Add actor, then a click on the floor: a second actor stands there.
    QTest::mouseClick(window.findChild<QPushButton*>("addActor"), Qt::LeftButton);
    const QVector3D place(-1500, 0, 1500);
    QTest::mouseClick(window.renderWindow(), Qt::LeftButton, {}, pixelOf(window, place));
    QTRY_COMPARE(scene.userCount(), std::size_t(2));
    QVERIFY(QVector3D(float(scene.user(1).position().x()), 0, float(scene.user(1).position().z()))
                .distanceToPoint(place) < 30);
    QCOMPARE(panel.actor(), std::optional<std::size_t>(1));
    QCOMPARE(window.findChild<QComboBox*>("follow")->count(), 3);

    // Walk, then a click on the floor: the chosen actor walks there.
    QTest::mouseClick(window.findChild<QPushButton*>("walk"), Qt::LeftButton);
    const QVector3D target(1500, 0, 2000);
    QTest::mouseClick(window.renderWindow(), Qt::LeftButton, {}, pixelOf(window, target));
    QTRY_COMPARE(window.player().scenario().requests.size(), std::size_t(1));
    QVERIFY(playToTheEnd(window));
    QVERIFY(QVector3D(float(scene.user(1).position().x()), 0, float(scene.user(1).position().z()))
                .distanceToPoint(target) < 30);
    QVERIFY(saveShot(window, "soview-added-actor-walked"));
}

void SoviewTest::theThreadsPanelShowsTheInstructionEachThreadIsAt()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, computerScenario()));
    for (int i = 0; i < 5; ++i)
        window.stepFrame();
    auto* threads = window.findChild<QTreeWidget*>("threads");
    QCOMPARE(threads->topLevelItemCount(), 1);
    QCOMPARE(threads->topLevelItem(0)->text(1), QString("eject_floppy"));
    QVERIFY2(threads->topLevelItem(0)->text(2).contains("UserGoTo"), qPrintable(threads->topLevelItem(0)->text(2)));
    QCOMPARE(threads->topLevelItem(0)->text(3), QString("its user"));
    while (!window.player().finished())
        window.stepFrame();
    QCOMPARE(threads->topLevelItemCount(), 0);
}

void SoviewTest::theVirtualHandOpensAClosedDrawerAtItsClue()
{
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, {source("templates/desk/desk.so")}));
    window.setStandardView(view::OrbitCamera::Standard::Front);
    window.frameAll();
    // The virtual hand, turned on as a person would.
    QTest::mouseClick(window.findChild<QCheckBox*>("directHand"), Qt::LeftButton);
    auto* hand = window.directHand();
    QVERIFY(hand);
    const auto& scene = window.player().scene();
    const auto& definition = scene.instance(0).definition();
    const auto open1 = *definition.behavior("open_1");
    const auto close1 = *definition.behavior("close_1");
    const auto task = runtime::DirectInteraction::clueOf(scene, 0, open1);
    QVERIFY(task);
    const Eigen::Vector3d at = scene.gestureTarget(*task).translation();
    const QVector3D clue(float(at.x()), float(at.y()), float(at.z()));
    auto showing = [&](std::uint32_t behavior) {
        for (const auto& c : hand->interaction().clues())
            if (c.behavior == behavior && !c.current)
                return true;
        return false;
    };

    // 250 mm to the side of the first drawer's handle: its open clue shows (drawn), its close
    // clue does not (the drawer is closed), nothing starts.
    const QVector3D forward = (window.camera().target - window.camera().eye()).normalized();
    const QVector3D right = QVector3D::crossProduct(forward, window.camera().up()).normalized();
    hand->moveTo(clue + right * 250);
    window.stepFrame();
    QVERIFY(showing(open1));
    QVERIFY(!showing(close1));
    QVERIFY(window.drawing().hands().shownClues() >= 1);
    QCOMPARE(window.drawing().hands().shownClues(), hand->interaction().clues().size());
    QVERIFY(!hand->interaction().running());
    // The picture: the desk from the side, its clues on the drawers, the hand beside the first.
    const auto camera = window.camera();
    window.setStandardView(view::OrbitCamera::Standard::Iso);
    window.frameObject();
    QVERIFY(saveShot(window, "soview-hand-clues"));
    window.setStandardView(view::OrbitCamera::Standard::Front);
    window.frameAll();
    QCOMPARE(window.camera().eye(), camera.eye());

    // The mouse moves the hand onto the clue (in the plane facing the camera): open_1 starts.
    QTest::mouseMove(window.renderWindow(), pixelOf(window, clue));
    QTRY_VERIFY(hand->position().distanceToPoint(clue) < 20);
    QVERIFY(hand->interaction().running());
    const auto started = *hand->interaction().running();
    QCOMPARE(scene.requestState(started).behavior, open1);
    for (int i = 0; i < 300 && !scene.requestState(started).ended_(); ++i)
        window.stepFrame();
    QCOMPARE(runtime::toString(scene.requestState(started).status), std::string_view("done"));
    for (int i = 0; i < 100; ++i)
        window.stepFrame();  // the drawer's command to its end
    const auto openVariable = *definition.names().find(FeatureKind::Variable, "open_1");
    QCOMPARE(scene.instance(0).variables[openVariable], 1.0);
    // Open now: its close clue shows on the drawer, its open clue is gone.
    hand->moveTo(clue + right * 250);
    window.stepFrame();
    QVERIFY(showing(close1));
    QVERIFY(!showing(open1));
    window.setStandardView(view::OrbitCamera::Standard::Iso);
    window.frameObject();
    QVERIFY(saveShot(window, "soview-hand-clues-open"));
}

void SoviewTest::aMissingGeometryFileIsAPlaceholderThatSaysSo()
{
    // The computer without its Open Inventor files beside it.
    QTemporaryDir dir;
    const QString copy = dir.filePath("computer.so");
    QVERIFY(QFile::copy(guitest::sourcePath("templates/computer/computer.so"), copy));
    viewer::ViewerWindow window;
    QVERIFY(openAndShow(window, {copy.toStdString()}));
    const auto& warnings = window.drawing().warnings();
    QCOMPARE(warnings.size(), 3);  // case, floppy, button
    QVERIFY2(warnings.front().startsWith("computer: part 'computer':"), qPrintable(warnings.front()));
    QVERIFY(window.statusBar()->currentMessage().contains("3 part(s) drawn as placeholders"));
    for (const auto& item : window.drawing().object(0).items())
        QVERIFY(item.shape->placeholder);
    // It still plays: the actor walks to the placeholder button and ejects the floppy.
    QVERIFY(startFromTheList(window, "eject_floppy"));
    QVERIFY(playToTheEnd(window));
    QCOMPARE(runtime::toString(window.player().scene().requestState(0).status), std::string_view("done"));
}

void SoviewTest::anEmptyWindowTakesEveryCommandWithoutAScene()
{
    // soview started without files: every button and key does nothing, and nothing breaks.
    viewer::ViewerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (const char* name : {"play", "step", "virtualHand"})
        window.findChild<QAction*>(name)->trigger();
    QVERIFY(!window.playing());
    QVERIFY(!window.findChild<QAction*>("play")->isChecked());
    QVERIFY(!window.directHand());
    window.follow(0);
    window.frameAll();
    window.frameObject();
    QTest::mouseClick(window.findChild<QPushButton*>("start"), Qt::LeftButton);
    QTest::mouseClick(window.renderWindow(), Qt::LeftButton, {}, QPoint(100, 100));
    QString error;
    QVERIFY(!window.saveScenario(QDir::temp().filePath("never.json"), error));
    QCOMPARE(error, QString("nothing is open"));
    QVERIFY(!window.capture().isNull());
}

void SoviewTest::aMissingObjectFileIsADiagnostic()
{
    viewer::ViewerWindow window;
    std::vector<Diagnostic> diagnostics;
    QVERIFY(!window.open({"no/such/object.so"}, diagnostics));
    QVERIFY(hasErrors(diagnostics));
    bool named = false;
    for (const auto& d : diagnostics)
        named = named || d.toString().find("no/such/object.so") != std::string::npos;
    QVERIFY(named);
}

void SoviewTest::aMalformedScenarioIsADiagnosticWithLineAndColumn()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\n  \"objects\": [{\"name\": \"c\", \"file\": \"x.so\"}],\n  \"frames\": \"many\"\n}\n");
    file.close();
    viewer::ViewerWindow window;
    std::vector<Diagnostic> diagnostics;
    QVERIFY(!window.open({path.toStdString()}, diagnostics));
    QVERIFY(!diagnostics.empty());
    const std::string first = diagnostics.front().toString();
    QVERIFY2(first.find("bad.json:3:") != std::string::npos, first.c_str());
}

QTEST_MAIN(SoviewTest)
#include "soview_test.moc"
