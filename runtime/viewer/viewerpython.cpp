// ViewerWindow's Python part (viewerwindow.h): aglib's world drawn and played, a script run in it
// with each frame drawn at the play speed, the console, and the view settings of viewfloor,
// viewaxis, setcamera and setlight applied to the view.
#include <QAction>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDockWidget>
#include <QEventLoop>
#include <QMenu>
#include <QStatusBar>
#include <QTreeWidget>
#include <QtMath>
#include <cmath>
#include <iostream>

#include "directhand.h"
#include "interactionpanel.h"
#include "pythonconsole.h"
#include "pythonsession.h"
#include "scenedrawing.h"
#include "somod/runtime/agworld.h"
#include "somod/runtime/scenario.h"
#include "viewerwindow.h"
#include "viewwindow.h"

namespace somod::viewer {
namespace {

QVector3D toQt(const runtime::Vector& v)
{
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

bool same(const std::optional<runtime::AgView::Camera>& a, const std::optional<runtime::AgView::Camera>& b)
{
    if (a.has_value() != b.has_value())
        return false;
    return !a || (a->eye == b->eye && a->focus == b->focus && a->roll == b->roll && a->fovx == b->fovx &&
                  a->fovy == b->fovy);
}

bool same(const std::optional<runtime::AgView::Light>& a, const std::optional<runtime::AgView::Light>& b)
{
    if (a.has_value() != b.has_value())
        return false;
    return !a || (a->direction == b->direction && a->color == b->color);
}

// Nothing left to play: no actor walks and no smart object interacts.
bool idle(const runtime::AgWorld& world)
{
    for (int vo = 0; vo < world.objectCount(); ++vo)
        if (world.isActor(vo) ? world.walking(vo) : world.interacting(vo))
            return false;
    return true;
}

}  // namespace

const runtime::Scene* ViewerWindow::shownScene() const
{
    if (world_)
        return &world_->scene();
    return player_ ? &player_->scene() : nullptr;
}

void ViewerWindow::createConsole(QMenu* file, QMenu* view)
{
    consoleDock_ = new QDockWidget("Python", this);
    consoleDock_->setObjectName("pythonDock");
    console_ = new PythonConsole(consoleDock_);
    console_->setUnavailable("File > New Python world: the console acts on a world of its own");
    consoleDock_->setWidget(console_);
    addDockWidget(Qt::BottomDockWidgetArea, consoleDock_);
    view->addAction(consoleDock_->toggleViewAction());
    connect(console_, &PythonConsole::lineEntered, this, &ViewerWindow::runLine);
    connect(console_, &PythonConsole::stopRequested, this, [this] {
        if (python_)
            python_->stop();
        wake();
    });
    auto* world = new QAction("New Python world", this);
    world->setObjectName("newPythonWorld");
    world->setToolTip("An empty aglib world, drawn here, for the Python console");
    connect(world, &QAction::triggered, this, [this] {
        if (!python_ || !python_->busy())
            startPython();
    });
    file->insertAction(file->actions().value(0), world);
}

void ViewerWindow::startPython(std::filesystem::path script, std::vector<std::string> args)
{
    world_ = nullptr;
    python_.reset();  // the world shown before, if any, goes with its session
    python_ = std::make_unique<PythonSession>(std::move(script), std::move(args));
    python_->output = [this](const QString& text, bool error) {
        console_->write(text, error);
        if (headless_)
            (error ? std::cerr : std::cout) << text.toStdString() << std::flush;
    };
    python_->onFrame = [this] { scriptFrame(); };
    showWorld();
}

void ViewerWindow::showWorld()
{
    pause();
    interaction_->setDirectHand(false);
    hand_.reset();
    player_.reset();
    world_ = &python_->world();
    interaction_->setEnabled(false);  // the interaction window plays scenarios (docs/soview.md)
    console_->setUnavailable({});
    requests_->clear();
    variables_->clear();
    drawing_->rebuild(world_->scene());
    shownView_.reset();
    setWindowTitle(python_->script().empty() ? QString("Python - soview")
                                             : QString("%1 - soview").arg(QString::fromStdString(
                                                   python_->script().filename().string())));
    rebuildFollowList();
    // A script's world starts empty: the camera takes in the floor around the origin, 6 m across.
    view::Bounds floor;
    floor.add({-3000, 0, -3000});
    floor.add({3000, 1800, 3000});
    camera_.frame(floor);
    updateCamera();
    showFrame();
}

void ViewerWindow::leaveWorld()
{
    world_ = nullptr;
    interaction_->setEnabled(true);
    if (console_ && !(python_ && python_->busy()))
        console_->setUnavailable("a scenario is shown: File > New Python world for the console");
}

// The window's own frame of the world (Play, Step); while Python runs, its frames are the
// script's and this lets the next one come.
void ViewerWindow::stepWorld()
{
    if (python_->busy()) {
        frameDue_ = true;
        wake();
        return;
    }
    QElapsedTimer timer;
    timer.start();
    world_->update(1);
    simulationNs_ += timer.nsecsElapsed();
    ++framesStepped_;
    showFrame();
}

void ViewerWindow::wake()
{
    if (waiting_)
        waiting_->quit();
}

// After each frame the world plays. While Python runs: the frame drawn, then the script waits
// for the next (a tick of the play timer, or Step), the window going on meanwhile.
void ViewerWindow::scriptFrame()
{
    if (!python_ || !python_->busy())
        return;  // the window's own frame: stepWorld draws it
    ++framesStepped_;
    if (!paced_) {
        if (frameLimit_ >= 0 && world_->lastFrame() >= frameLimit_)
            python_->stop();
        if (!headless_ || world_->lastFrame() % 25 == 0) {
            showFrame();
            QCoreApplication::processEvents();
        }
        return;
    }
    showFrame();
    frameDue_ = false;
    while (!frameDue_ && !python_->stopping()) {
        QEventLoop loop;
        waiting_ = &loop;
        const int left = loop.exec();
        waiting_ = nullptr;
        if (left != 0)  // the application is quitting
            python_->stop();
    }
}

void ViewerWindow::showWorldView()
{
    const auto& wanted = world_->view();
    const bool all = !shownView_;
    if (all)
        shownView_ = std::make_unique<runtime::AgView>();
    auto& shown = *shownView_;
    if (all || wanted.floor != shown.floor)
        view_->showFloor(wanted.floor);
    if (all || wanted.axis != shown.axis)
        view_->showAxes(wanted.axis);
    if (wanted.camera && !same(wanted.camera, shown.camera)) {
        const auto& c = *wanted.camera;
        camera_.lookFrom(toQt(c.eye), toQt(c.focus));
        // Qt's field of view is vertical: fovy, or the one fovx gives at the view's aspect.
        const double aspect = camera_.viewport.height() > 0 ? camera_.viewport.width() / camera_.viewport.height() : 1;
        camera_.fieldOfView = float(c.fovy > 0 ? c.fovy
                                               : qRadiansToDegrees(2 * std::atan(std::tan(qDegreesToRadians(c.fovx) / 2) /
                                                                                 aspect)));
        followed_ = -1;
        updateCamera();
    }
    for (int id = 0; id < 2; ++id) {
        const auto& light = wanted.lights[std::size_t(id)];
        if ((all && light) || !same(light, shown.lights[std::size_t(id)])) {
            std::optional<view::ViewWindow::Light> lamp;
            if (light)
                lamp = view::ViewWindow::Light{
                    toQt(light->direction),
                    QColor::fromRgbF(float(light->color.x()), float(light->color.y()), float(light->color.z()))};
            view_->setLight(id, lamp);
        }
    }
    shown = wanted;
}

void ViewerWindow::reportScript(bool raised, bool stopped, const QString& error)
{
    const auto frame = world_ ? world_->lastFrame() : 0;
    if (stopped)
        statusBar()->showMessage(QString("stopped at frame %1").arg(frame));
    else if (raised)
        statusBar()->showMessage(error);
    else
        statusBar()->showMessage(QString("the script ended at frame %1; the scene plays on").arg(frame));
}

bool ViewerWindow::runScript()
{
    if (!python_ || python_->busy())
        return false;
    console_->setRunning(true);
    statusBar()->showMessage("running " + QString::fromStdString(python_->script().filename().string()));
    play();  // the timer's ticks bring the script's frames
    const auto outcome = python_->runScript();
    if (&python_->world() != world_)  // reset() made another
        showWorld();
    console_->setRunning(false);
    reportScript(outcome.raised, outcome.stopped, outcome.error);
    showFrame();
    if (isVisible())
        play();  // object control runs on
    return !outcome.raised || outcome.stopped;
}

bool ViewerWindow::runScriptHeadless(std::int64_t frames)
{
    headless_ = true;
    paced_ = false;
    frameLimit_ = frames;
    console_->setRunning(true);
    const auto outcome = python_->runScript();
    console_->setRunning(false);
    if (&python_->world() != world_)
        showWorld();
    if (outcome.stopped)
        std::cerr << "soview: the script was stopped at frame " << world_->lastFrame() << " (--frames)\n";
    while (!idle(*world_) && world_->lastFrame() < frames)
        world_->update(1);
    reportScript(outcome.raised, outcome.stopped, outcome.error);
    showFrame();
    return !outcome.raised || outcome.stopped;
}

void ViewerWindow::runLine(const QString& line)
{
    if (!python_ || python_->busy() || !world_)
        return;
    console_->setRunning(true);
    bool more = false;
    const auto outcome = python_->push(line, more);
    console_->setRunning(false);
    console_->setContinuation(more);
    if (&python_->world() != world_)
        showWorld();
    else
        showFrame();  // what the line made or moved
    if (outcome.raised)
        statusBar()->showMessage(outcome.stopped ? QString("stopped at frame %1").arg(world_->lastFrame())
                                                 : outcome.error);
}

void ViewerWindow::closeEvent(QCloseEvent* event)
{
    if (python_ && python_->busy()) {
        python_->stop();
        wake();
    }
    QMainWindow::closeEvent(event);
}

}  // namespace somod::viewer
