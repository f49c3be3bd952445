// soview's scripts and Python console (docs/soview.md, "Scripts and the Python console"): the
// walking-in-circles script of thesis appendix 10.4 played and drawn, lines typed into the console
// as a person types them, a script that raises, setcamera, and a window closed under a script.
#include <QAction>
#include <QFile>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "guitest.h"
#include "pythonconsole.h"
#include "scenedrawing.h"
#include "somod/runtime/agworld.h"
#include "viewerwindow.h"

using namespace somod;

namespace {

bool saveShot(viewer::ViewerWindow& window, const QString& name)
{
    QDir().mkpath(SOMOD_SCREENSHOTS);
    const QImage shot = window.grabWithView();
    return !shot.isNull() && shot.save(QString(SOMOD_SCREENSHOTS) + "/" + name + ".png");
}

bool show(viewer::ViewerWindow& window)
{
    window.show();
    window.setViewSize({1024, 576});
    return QTest::qWaitForWindowExposed(&window);
}

// Types `line` into the console and presses Return, as a person would.
void type(viewer::ViewerWindow& window, const QString& line)
{
    auto* input = window.console().input();
    QTest::keyClicks(input, line);
    QTest::keyClick(input, Qt::Key_Return);
}

// The drawn actor `user` stands where the runtime has it (its head above its place on the floor).
bool drawnWhereItIs(const viewer::ViewerWindow& window, std::size_t user)
{
    const auto& scene = *window.shownScene();
    const QVector3D head = window.drawing().actor(user).head();
    const auto at = scene.user(std::uint32_t(user)).position();
    return std::hypot(double(head.x()) - at.x(), double(head.z()) - at.z()) < 250 && head.y() > 1400;
}

// `window` shown with the script `text`, written as `name` in `dir`, ready to run.
bool startScript(viewer::ViewerWindow& window, const QTemporaryDir& dir, const QString& name, const QByteArray& text)
{
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size())
        return false;
    file.close();
    window.startPython(file.fileName().toStdString());
    return show(window);
}

}  // namespace

class SoviewScriptTest : public QObject {
    Q_OBJECT
private slots:
    void walksInCirclesAsTheAppendixScriptSays();
    void theConsoleMakesBobAndWalksHim();
    void aRaisingLineShowsItsTraceback();
    void setcameraMovesTheCamera();
    void aScriptThatRaisesLeavesTheWindowWithItsTraceback();
    void closingTheWindowStopsTheScript();
};

void SoviewScriptTest::walksInCirclesAsTheAppendixScriptSays()
{
    viewer::ViewerWindow window;
    window.startPython(guitest::sourcePath("tests/python/appendix/walk_in_circles.py").toStdString());
    QVERIFY(show(window));
    int framesDrawn = 0;
    connect(&window, &viewer::ViewerWindow::frameShown, [&] { ++framesDrawn; });
    QVERIFY(window.runScriptHeadless(400));
    // Where sotool script leaves it (tests/python/test_appendix.py): 13 walks round a 2 m circle.
    const auto& world = *window.world();
    QCOMPARE(world.lastFrame(), 310);
    const auto place = world.place(0);
    QVERIFY2(std::abs(place.x - 430.24) < 0.01 && std::abs(place.z - 1953.175) < 0.01,
             qPrintable(QString("bob at %1, %2").arg(place.x).arg(place.z)));
    QVERIFY(framesDrawn >= 310 / 25);
    QCOMPARE(window.drawing().actorCount(), std::size_t(1));
    QVERIFY(drawnWhereItIs(window, 0));
    QVERIFY(window.statusBar()->currentMessage().contains("ended at frame 310"));
    QVERIFY(saveShot(window, "soview-script"));
}

void SoviewScriptTest::theConsoleMakesBobAndWalksHim()
{
    viewer::ViewerWindow window;
    window.startPython();
    QVERIFY(show(window));
    window.pause();
    window.setPaced(false);  // update(50) draws its 50 frames without waiting for the clock
    type(window, "vh = vhnew(\"bob\")");
    QCOMPARE(window.drawing().actorCount(), std::size_t(1));  // drawn as soon as made
    QVERIFY(drawnWhereItIs(window, 0));
    type(window, "vh");
    QVERIFY(window.console().output().endsWith(">>> vh\n0\n"));  // an expression's value, echoed
    type(window, "vhwalk(vh, 1000, 0)");
    int framesDrawn = 0;
    connect(&window, &viewer::ViewerWindow::frameShown, [&] { ++framesDrawn; });
    type(window, "update(50)");
    QCOMPARE(window.world()->lastFrame(), 50);
    QVERIFY(framesDrawn >= 50);
    const auto place = window.world()->place(0);
    QVERIFY2(place.x > 500 && std::abs(place.z) < 1, qPrintable(QString("bob at %1, %2").arg(place.x).arg(place.z)));
    QVERIFY(drawnWhereItIs(window, 0));
    // A block asks for more lines, then runs.
    type(window, "for i in range(2):");
    type(window, "    print('step', i)");
    type(window, "");
    QVERIFY(window.console().output().endsWith("step 0\nstep 1\n"));
    // History: Up brings back the lines before (empty lines are not kept), Down the later ones.
    auto* input = window.console().input();
    QTest::keyClick(input, Qt::Key_Up);
    QCOMPARE(input->text(), QString("    print('step', i)"));
    QTest::keyClick(input, Qt::Key_Up);
    QCOMPARE(input->text(), QString("for i in range(2):"));
    QTest::keyClick(input, Qt::Key_Down);
    QTest::keyClick(input, Qt::Key_Down);
    QCOMPARE(input->text(), QString());
    QVERIFY(saveShot(window, "soview-console"));
}

void SoviewScriptTest::aRaisingLineShowsItsTraceback()
{
    viewer::ViewerWindow window;
    window.startPython();
    QVERIFY(show(window));
    type(window, "vhwalk(7, 0, 0)");
    const QString output = window.console().output();
    QVERIFY2(output.contains("Traceback (most recent call last):"), qPrintable(output));
    QVERIFY2(output.contains("ValueError: vhwalk: vh 7 does not exist"), qPrintable(output));
    QVERIFY(window.statusBar()->currentMessage().startsWith("ValueError: vhwalk: vh 7 does not exist"));
    type(window, "numvos()");  // the console goes on
    QVERIFY(window.console().output().endsWith(">>> numvos()\n0\n"));
}

void SoviewScriptTest::setcameraMovesTheCamera()
{
    viewer::ViewerWindow window;
    window.startPython();
    QVERIFY(show(window));
    type(window, "setcamera(0, 1700, 5000, 0, 900, 0, 0, 60)");
    const QVector3D eye = window.camera().eye(), target = window.camera().target;
    QVERIFY2(eye.distanceToPoint({0, 1700, 5000}) < 1 && target.distanceToPoint({0, 900, 0}) < 1,
             qPrintable(QString("eye %1 %2 %3").arg(eye.x()).arg(eye.y()).arg(eye.z())));
    // fovx 60 at the view's aspect (16:9) is a vertical field of 36 degrees.
    QVERIFY(std::abs(window.camera().fieldOfView - 36.f) < 0.5f);
    type(window, "viewfloor(0)");
    type(window, "viewaxis(1)");
    type(window, "setlight(0, 0, -1, 0, 1, 0.5, 0.5)");
    QVERIFY(!window.statusBar()->currentMessage().contains("Error"));
    QVERIFY(saveShot(window, "soview-setcamera"));
}

void SoviewScriptTest::aScriptThatRaisesLeavesTheWindowWithItsTraceback()
{
    QTemporaryDir dir;
    viewer::ViewerWindow window;
    QVERIFY(startScript(window, dir, "raises.py", "from aglib import *\nvh = vhnew('bob')\nupdate(5)\nsointeract(vh, vh)\n"));
    window.setPaced(false);
    QVERIFY(!window.runScript());
    const QString output = window.console().output();
    QVERIFY2(output.contains("raises.py\", line 4"), qPrintable(output));
    QVERIFY(window.statusBar()->currentMessage().contains("sointeract"));
    QVERIFY(window.isVisible());
    QCOMPARE(window.drawing().actorCount(), std::size_t(1));
    type(window, "lastframe()");  // the script's world, in the console
    QVERIFY(window.console().output().endsWith(">>> lastframe()\n5\n"));
}

void SoviewScriptTest::closingTheWindowStopsTheScript()
{
    QTemporaryDir dir;
    viewer::ViewerWindow window;
    QVERIFY(startScript(window, dir, "forever.py", "from aglib import *\nvh = vhnew('bob')\nwhile True:\n    update()\n"));
    window.setSpeed(4);
    QTimer::singleShot(600, &window, [&window] { window.close(); });
    QVERIFY(window.runScript());  // stopped, which is no failure
    QVERIFY(!window.isVisible());
    QVERIFY(window.console().output().contains("KeyboardInterrupt"));
    QVERIFY(window.world()->lastFrame() > 5);  // it played at the clock's pace until then
}

QTEST_MAIN(SoviewScriptTest)
#include "soviewscript_test.moc"
