#include "viewerwindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QStatusBar>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <Qt3DExtras/Qt3DWindow>
#include <cmath>

#include "directhand.h"
#include "interactionpanel.h"
#include "partgeometry.h"
#include "pythonconsole.h"
#include "pythonsession.h"
#include "somod/runtime/agworld.h"
#include "scenedrawing.h"
#include "somod/formats/fileio.h"
#include "somod/runtime/scenario.h"
#include "viewersession.h"
#include "viewwindow.h"

namespace somod::viewer {
namespace {

constexpr double speeds[] = {0.25, 0.5, 1, 2, 4};

QString text(std::string_view s)
{
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

}  // namespace

ViewerWindow::ViewerWindow(QWidget* parent) : QMainWindow(parent), geometry_(view::makePartGeometry())
{
    setObjectName("soview");
    setWindowTitle("soview");
    view_ = std::make_unique<view::ViewWindow>();
    container_ = QWidget::createWindowContainer(view_->window(), this);
    container_->setObjectName("viewerWindow");
    container_->setFocusPolicy(Qt::StrongFocus);
    container_->setMinimumSize(320, 240);
    setCentralWidget(container_);
    view_->window()->installEventFilter(this);
    drawing_ = std::make_unique<view::SceneDrawing>(view_->root(), *geometry_);

    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &ViewerWindow::stepFrame);
    createToolBar();
    createPanel();
    setStandardView(view::OrbitCamera::Standard::Iso);
}

ViewerWindow::~ViewerWindow()
{
    view_->window()->removeEventFilter(this);
    world_ = nullptr;
    python_.reset();  // its world before the drawing of it
}

void ViewerWindow::createToolBar()
{
    auto* bar = addToolBar("Playback");
    bar->setObjectName("playback");
    playAction_ = bar->addAction("Play");
    playAction_->setObjectName("play");
    playAction_->setCheckable(true);
    playAction_->setShortcut(Qt::Key_Space);
    connect(playAction_, &QAction::toggled, this, [this](bool on) { on ? play() : pause(); });
    stepAction_ = bar->addAction("Step");
    stepAction_->setObjectName("step");
    stepAction_->setShortcut(Qt::Key_Period);
    stepAction_->setToolTip("One frame (.)");
    connect(stepAction_, &QAction::triggered, this, [this] {
        pause();
        stepFrame();
    });
    speedBox_ = new QComboBox(bar);
    speedBox_->setObjectName("speed");
    for (const double s : speeds)
        speedBox_->addItem(QString("%1x").arg(s), s);
    speedBox_->setCurrentIndex(2);
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this](int index) { setSpeed(speedBox_->itemData(index).toDouble()); });
    bar->addWidget(new QLabel(" Speed ", bar));
    bar->addWidget(speedBox_);
    frameLabel_ = new QLabel(bar);
    frameLabel_->setObjectName("frame");
    frameLabel_->setMinimumWidth(230);
    bar->addWidget(new QLabel("  ", bar));
    bar->addWidget(frameLabel_);

    auto* file = menuBar()->addMenu("&File");
    auto* openFiles = file->addAction("Open...");
    openFiles->setShortcut(QKeySequence::Open);
    connect(openFiles, &QAction::triggered, this, [this] {
        const QStringList chosen = QFileDialog::getOpenFileNames(
            this, "Open a scenario or smart objects", {}, "Scenarios and smart objects (*.json *.so);;All files (*)");
        if (chosen.isEmpty())
            return;
        std::vector<std::filesystem::path> files;
        for (const auto& name : chosen)
            files.emplace_back(name.toStdString());
        std::vector<Diagnostic> diagnostics;
        if (!open(files, diagnostics)) {
            QString text;
            for (const auto& d : diagnostics)
                text += QString::fromStdString(d.toString()) + '\n';
            QMessageBox::warning(this, "soview", "soview cannot open what was chosen:\n\n" + text);
        }
    });
    auto* save = file->addAction("Save as scenario...");
    save->setObjectName("saveScenario");
    save->setShortcut(QKeySequence::SaveAs);
    connect(save, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Save as scenario", {}, "Scenarios (*.json)");
        QString error;
        if (!path.isEmpty() && !saveScenario(path, error))
            statusBar()->showMessage(error);
    });
    file->addAction("Quit", QKeySequence::Quit, this, &QWidget::close);

    auto* camera = addToolBar("Camera");
    camera->setObjectName("camera");
    auto* viewMenu = menuBar()->addMenu("&View");
    const std::pair<const char*, view::OrbitCamera::Standard> presets[] = {
        {"Front", view::OrbitCamera::Standard::Front}, {"Side", view::OrbitCamera::Standard::Right},
        {"Top", view::OrbitCamera::Standard::Top}, {"Iso", view::OrbitCamera::Standard::Iso}};
    int key = Qt::Key_1;
    for (const auto& [name, standard] : presets) {
        auto* action = camera->addAction(name);
        action->setShortcut(QKeySequence(key++));
        connect(action, &QAction::triggered, this, [this, standard = standard] { setStandardView(standard); });
        viewMenu->addAction(action);
    }
    auto* frameObject = camera->addAction("Frame object");
    frameObject->setShortcut(Qt::Key_O);
    frameObject->setToolTip("The object chosen in the interaction window (O)");
    connect(frameObject, &QAction::triggered, this, &ViewerWindow::frameObject);
    viewMenu->addAction(frameObject);
    auto* frame = camera->addAction("Frame all");
    frame->setShortcut(Qt::Key_F);
    connect(frame, &QAction::triggered, this, &ViewerWindow::frameAll);
    viewMenu->addAction(frame);
    followBox_ = new QComboBox(camera);
    followBox_->setObjectName("follow");
    connect(followBox_, &QComboBox::activated, this, [this](int index) { follow(index - 1); });
    camera->addWidget(new QLabel(" Camera ", camera));
    camera->addWidget(followBox_);
    for (auto* action : {playAction_, stepAction_})
        viewMenu->addAction(action);
    auto* hand = viewMenu->addAction("Virtual hand");
    hand->setObjectName("virtualHand");
    hand->setShortcut(Qt::Key_H);
    connect(hand, &QAction::triggered, this, [this] { setDirectHand(!handOn_); });
    createConsole(file, viewMenu);
}

void ViewerWindow::createPanel()
{
    auto* dock = new QDockWidget("Simulation", this);
    dock->setObjectName("simulationPanel");
    auto* panel = new QWidget(dock);
    auto* layout = new QVBoxLayout(panel);
    requests_ = new QTreeWidget(panel);
    requests_->setObjectName("requests");
    requests_->setHeaderLabels({"Request", "Actor", "Object", "Interaction", "State"});
    requests_->setRootIsDecorated(false);
    requests_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    variables_ = new QTreeWidget(panel);
    variables_->setObjectName("variables");
    variables_->setHeaderLabels({"Object / variable", "Value"});
    variables_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(new QLabel("Requests", panel));
    layout->addWidget(requests_, 1);
    threads_ = new QTreeWidget(panel);
    threads_->setObjectName("threads");
    threads_->setHeaderLabels({"Object", "Behavior", "At", "Waiting for"});
    threads_->setRootIsDecorated(false);
    threads_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(new QLabel("Threads: the instruction each is at", panel));
    layout->addWidget(threads_, 1);
    layout->addWidget(new QLabel("Variables", panel));
    layout->addWidget(variables_, 1);
    dock->setWidget(panel);
    addDockWidget(Qt::RightDockWidgetArea, dock);

    auto* interactionDock = new QDockWidget("Interaction", this);
    interactionDock->setObjectName("interactionDock");
    interaction_ = new InteractionPanel(interactionDock);
    interactionDock->setWidget(interaction_);
    addDockWidget(Qt::LeftDockWidgetArea, interactionDock);
    resizeDocks({dock, interactionDock}, {380, 240}, Qt::Horizontal);
    connect(interaction_, &InteractionPanel::directHandToggled, this, &ViewerWindow::setDirectHand);
    connect(interaction_, &InteractionPanel::objectChosen, this, [this] {
        if (shownScene())
            updatePanel();
    });
    connect(interaction_, &InteractionPanel::distancesChanged, this, [this] {
        if (hand_) {
            hand_->interaction().options() = {interaction_->visibility(), interaction_->activation()};
            hand_->update();
            showHands();
        }
    });
    connect(interaction_, &InteractionPanel::startRequested, this,
            [this](std::size_t object, const QString& name, std::optional<std::size_t> actor) {
                startInteraction(object, name, actor);
            });
}

bool ViewerWindow::open(const std::vector<std::filesystem::path>& files, std::vector<Diagnostic>& diagnostics)
{
    auto player = openForViewing(files, diagnostics);
    if (!player)
        return false;
    pause();
    interaction_->setDirectHand(false);
    hand_.reset();  // its user was the old scene's
    player_ = std::move(player);
    leaveWorld();
    requests_->clear();
    variables_->clear();
    drawing_->rebuild(player_->scene());
    interaction_->reset(*player_);
    // A part whose geometry cannot be shown is a placeholder box, as in somod, and says so.
    const auto& warnings = drawing_->warnings();
    if (!warnings.isEmpty())
        statusBar()->showMessage(QString("%1 part(s) drawn as placeholders: %2").arg(warnings.size()).arg(warnings.join("; ")));
    view_->markChanged();
    setWindowTitle(QString("%1 - soview").arg(QString::fromStdString(files.front().filename().string())));
    rebuildFollowList();
    frameAll();
    showFrame();
    return true;
}

void ViewerWindow::rebuildFollowList()
{
    followBox_->clear();
    followBox_->addItem("free");
    const auto& scene = *shownScene();
    for (std::size_t u = 0; u < scene.userCount(); ++u)
        followBox_->addItem(QString("follow %1").arg(QString::fromStdString(scene.user(std::uint32_t(u)).name())));
    followed_ = -1;
}

void ViewerWindow::play()
{
    if (!shownScene()) {
        pause();  // the button stays up
        return;
    }
    setSpeed(speed_);
    timer_->start();
    const QSignalBlocker block(playAction_);
    playAction_->setChecked(true);
    playAction_->setText("Pause");
}

void ViewerWindow::pause()
{
    timer_->stop();
    const QSignalBlocker block(playAction_);
    playAction_->setChecked(false);
    playAction_->setText("Play");
}

bool ViewerWindow::playing() const
{
    return timer_->isActive();
}

void ViewerWindow::setSpeed(double factor)
{
    speed_ = factor;
    const double fps = shownScene() ? 1 / shownScene()->secondsPerFrame() : 25;
    timer_->setInterval(int(std::lround(1000 / (fps * factor))));
    for (int i = 0; i < speedBox_->count(); ++i)
        if (speedBox_->itemData(i).toDouble() == factor) {
            const QSignalBlocker block(speedBox_);
            speedBox_->setCurrentIndex(i);
        }
}

void ViewerWindow::stepFrame()
{
    if (world_) {
        stepWorld();
        return;
    }
    if (!player_)
        return;
    QElapsedTimer timer;
    timer.start();
    if (handOn_)
        hand_->update();
    const bool wasFinished = player_->finished();
    player_->playOn();
    // Where `sotool play` would stop: the requests have all ended (a scenario with none,
    // objects alone, plays on).
    if (!wasFinished && player_->finished() && !player_->scenario().requests.empty())
        pause();
    simulationNs_ += timer.nsecsElapsed();
    ++framesStepped_;
    showFrame();
}

void ViewerWindow::playHeadless(std::int64_t frames)
{
    while (player_ && !player_->finished() && player_->scene().frame() < frames)
        player_->advance();
    showFrame();
}

void ViewerWindow::showFrame()
{
    if (!shownScene())
        return;
    const auto& scene = *shownScene();
    if (world_)
        showWorldView();
    QElapsedTimer timer;
    timer.start();
    drawing_->update(scene);
    drawingNs_ += timer.nsecsElapsed();
    if (followed_ >= 0 && std::size_t(followed_) < drawing_->actorCount()) {
        camera_.target = drawing_->actor(std::size_t(followed_)).head() + followOffset_;
        updateCamera();
    }
    view_->markChanged();
    frameLabel_->setText(QString("frame %1  (%2 s)%3")
                             .arg(scene.frame())
                             .arg(double(scene.frame()) * scene.secondsPerFrame(), 0, 'f', 2)
                             .arg(player_ && player_->finished() ? "  finished" : ""));
    updatePanel();
    updateThreads();
    showHands();
    if (player_)
        interaction_->refresh(*player_);
    emit frameShown(scene.frame());
}

void ViewerWindow::updatePanel()
{
    const auto& scene = *shownScene();
    while (requests_->topLevelItemCount() < int(scene.requestCount()))
        new QTreeWidgetItem(requests_);
    for (std::uint32_t r = 0; r < scene.requestCount(); ++r) {
        const auto& state = scene.requestState(r);
        auto* item = requests_->topLevelItem(int(r));
        item->setText(0, QString::number(r));
        item->setText(1, state.user ? QString::fromStdString(scene.user(*state.user).name()) : QString("(none)"));
        if (state.instance != runtime::none) {
            const auto& instance = scene.instance(state.instance);
            item->setText(2, QString::fromStdString(instance.name()));
            item->setText(3, text(instance.definition().behaviors()[state.behavior].name));
        } else {
            item->setText(2, "");
            item->setText(3, "walk");
        }
        QString status = text(runtime::toString(state.status));
        if (!state.reason.empty())
            status += ": " + QString::fromStdString(state.reason);
        item->setText(4, status);
    }
    if (variables_->topLevelItemCount() != int(scene.instanceCount())) {
        variables_->clear();
        for (std::uint32_t i = 0; i < scene.instanceCount(); ++i) {
            auto* object = new QTreeWidgetItem(variables_, {QString::fromStdString(scene.instance(i).name())});
            for (const auto& variable : scene.instance(i).definition().model().variables)
                new QTreeWidgetItem(object, {QString::fromStdString(variable.name)});
        }
        shownObject_.reset();
    }
    // The object chosen in the interaction window is the one opened, the others folded.
    if (const auto chosen = interaction_->object(); chosen != shownObject_) {
        for (int i = 0; i < variables_->topLevelItemCount(); ++i)
            variables_->topLevelItem(i)->setExpanded(chosen && std::size_t(i) == *chosen);
        if (chosen && int(*chosen) < variables_->topLevelItemCount())
            variables_->scrollToItem(variables_->topLevelItem(int(*chosen)), QAbstractItemView::PositionAtTop);
        shownObject_ = chosen;
    }
    for (std::uint32_t i = 0; i < scene.instanceCount(); ++i) {
        auto* object = variables_->topLevelItem(int(i));
        const auto& values = scene.instance(i).variables;
        for (int v = 0; v < object->childCount() && std::size_t(v) < values.size(); ++v)
            object->child(v)->setText(1, QString::number(values[std::size_t(v)], 'g', 6));
    }
}

void ViewerWindow::setDirectHand(bool on)
{
    if (on && !hand_ && player_) {
        hand_ = std::make_unique<DirectHand>(player_->scene(), camera_.eye(), camera_.target);
        hand_->interaction().options() = {interaction_->visibility(), interaction_->activation()};
    }
    handOn_ = on && hand_;
    if (interaction_->directHand() != handOn_)
        interaction_->setDirectHand(handOn_);
    if (handOn_)
        hand_->update();
    showHands();
}

void ViewerWindow::showHands()
{
    auto& hands = drawing_->hands();
    hands.showHand(handOn_, handOn_ ? hand_->frame() : QMatrix4x4());
    hands.showClues(handOn_ ? hand_->clues() : std::vector<view::HandClueDrawing::Clue>{});
    view_->markChanged();
}

// The virtual hand's share of the mouse and keys: moves without a button move it, the wheel
// pushes it along the view, Q/E and R/F turn it. True when the event was the hand's.
bool ViewerWindow::handEvent(QEvent* event)
{
    if (!handOn_)
        return false;
    const QVector3D forward = (camera_.target - camera_.eye()).normalized();
    switch (event->type()) {
    case QEvent::MouseMove: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->buttons() != Qt::NoButton)
            return false;
        QVector3D origin, direction;
        camera_.ray(mouse->position(), origin, direction);
        hand_->moveAlongRay(origin, direction, forward);
        break;
    }
    case QEvent::Wheel:
        hand_->push(forward, 50.f * float(static_cast<QWheelEvent*>(event)->angleDelta().y()) / 120.f);
        break;
    case QEvent::KeyPress: {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (key == Qt::Key_Q || key == Qt::Key_E)
            hand_->turn(key == Qt::Key_Q ? 15.f : -15.f, 0);
        else if (key == Qt::Key_R || key == Qt::Key_F)
            hand_->turn(0, key == Qt::Key_R ? 15.f : -15.f);
        else
            return false;
        break;
    }
    default: return false;
    }
    hand_->update();
    showHands();
    return true;
}

void ViewerWindow::updateThreads()
{
    const auto& scene = *shownScene();
    const auto states = scene.threadStates();
    while (threads_->topLevelItemCount() > int(states.size()))
        delete threads_->topLevelItem(threads_->topLevelItemCount() - 1);
    while (threads_->topLevelItemCount() < int(states.size()))
        new QTreeWidgetItem(threads_);
    for (std::size_t t = 0; t < states.size(); ++t) {
        const auto& state = states[t];
        const auto& instance = scene.instance(state.instance);
        const auto& behavior = instance.definition().model().behaviors[state.behavior];
        QString at;
        if (state.instruction < behavior.plan.size()) {
            const auto& instruction = behavior.plan[state.instruction];
            at = QString("line %1: %2").arg(instruction.location.line).arg(QString::fromStdString(instruction.name));
            for (const auto& arg : instruction.args)
                at += ' ' + QString::fromStdString(arg.text);
        }
        auto* item = threads_->topLevelItem(int(t));
        item->setText(0, QString::fromStdString(instance.name()));
        item->setText(1, QString::fromStdString(behavior.name));
        item->setText(2, at);
        item->setText(3, text(state.waitingFor));
    }
}

bool ViewerWindow::startInteraction(std::size_t object, const QString& interaction, std::optional<std::size_t> actor)
{
    runtime::Scenario::Request request;
    request.object = object;
    request.actor = actor;
    request.interaction = interaction.toStdString();
    std::string error;
    if (!player_ || !player_->addRequest(std::move(request), error)) {
        statusBar()->showMessage(QString::fromStdString(error));
        return false;
    }
    const auto& actors = player_->scenario().actors;
    statusBar()->showMessage(
        QString("%1 asked for %2").arg(actor ? QString::fromStdString(actors[*actor].name) : QString("nobody"), interaction));
    return true;
}

bool ViewerWindow::addActorAt(const QVector3D& floor)
{
    if (!player_)
        return false;
    runtime::Scenario::Actor actor;
    for (int n = int(player_->scene().userCount()) + 1;; ++n) {
        actor.name = "actor" + std::to_string(n);
        bool taken = false;
        for (std::uint32_t u = 0; u < player_->scene().userCount(); ++u)
            taken = taken || player_->scene().user(u).name() == actor.name;
        if (!taken)
            break;
    }
    actor.position = runtime::Vector(floor.x(), 0, floor.z());
    // Facing the chosen object (yaw 0 faces +z).
    if (const auto object = interaction_->object()) {
        const Eigen::Vector3d at = player_->scene().instanceFrame(std::uint32_t(*object)).translation();
        actor.yaw = std::atan2(at.x() - double(floor.x()), at.z() - double(floor.z())) * 180 / M_PI;
    }
    std::string error;
    const auto added = player_->addActor(actor, error);
    if (!added) {
        statusBar()->showMessage(QString::fromStdString(error));
        return false;
    }
    showFrame();
    rebuildFollowList();
    interaction_->selectActor(*added);
    return true;
}

bool ViewerWindow::walkTo(std::size_t actor, const QVector3D& floor)
{
    runtime::Scenario::Request request;
    request.actor = actor;
    request.walk = runtime::Vector(floor.x(), 0, floor.z());
    std::string error;
    if (!player_ || !player_->addRequest(std::move(request), error)) {
        statusBar()->showMessage(QString::fromStdString(error));
        return false;
    }
    return true;
}

bool ViewerWindow::saveScenario(const QString& path, QString& error)
{
    if (!player_) {
        error = world_ ? "a Python world is not a scenario: save the script instead" : "nothing is open";
        return false;
    }
    // It ends where the window is now: requests still running stay running in the replay.
    runtime::Scenario scenario = player_->scenario();
    scenario.frames = player_->scene().frame();
    const std::filesystem::path file = path.toStdString();
    std::string why;
    if (!writeFileAtomically(file, runtime::writeScenario(scenario, std::filesystem::absolute(file).parent_path()), why)) {
        error = QString::fromStdString(why);
        return false;
    }
    statusBar()->showMessage("saved " + path +
                             (hand_ && hand_->started() > 0
                                  ? QString(" (without the %1 interactions of the virtual hand: a scenario has no direct users)")
                                        .arg(hand_->started())
                                  : QString()));
    return true;
}

std::optional<QVector3D> ViewerWindow::floorPoint(const QPointF& pixel) const
{
    QVector3D origin, direction;
    camera_.ray(pixel, origin, direction);
    if (std::abs(direction.y()) < 1e-6f)
        return std::nullopt;
    const float t = -origin.y() / direction.y();
    if (t <= 0)
        return std::nullopt;
    return origin + direction * t;
}

void ViewerWindow::click(const QPointF& pixel)
{
    if (!shownScene())
        return;
    const auto armed = interaction_->armed();
    if (armed != InteractionPanel::FloorClick::None) {
        const auto floor = floorPoint(pixel);
        if (!floor)
            return;
        interaction_->disarm();
        if (armed == InteractionPanel::FloorClick::PlaceActor)
            addActorAt(*floor);
        else if (const auto actor = interaction_->actor())
            walkTo(*actor, *floor);
        else
            statusBar()->showMessage("choose the actor who walks");
        return;
    }
    QVector3D origin, direction;
    camera_.ray(pixel, origin, direction);
    if (const auto instance = drawing_->pickInstance(origin, direction))
        interaction_->selectObject(*instance);
}

void ViewerWindow::follow(int actor)
{
    followed_ = actor;
    if (actor >= 0 && std::size_t(actor) < drawing_->actorCount())
        followOffset_ = QVector3D(0, -600, 0);
    const QSignalBlocker block(followBox_);
    followBox_->setCurrentIndex(actor + 1);
    showFrame();
}

void ViewerWindow::setStandardView(view::OrbitCamera::Standard standard)
{
    camera_.setStandard(standard);
    updateCamera();
}

void ViewerWindow::frameAll()
{
    auto bounds = drawing_->bounds();
    if (bounds.empty) {
        bounds.add({-1000, 0, -1000});
        bounds.add({1000, 1800, 1000});
    }
    camera_.frame(bounds);
    updateCamera();
}

void ViewerWindow::frameObject()
{
    const auto object = interaction_->object();
    if (!object || *object >= drawing_->objectCount())
        return;
    const auto bounds = drawing_->object(*object).bounds();
    if (bounds.empty)
        return;
    followed_ = -1;
    camera_.frame(bounds);
    updateCamera();
}

void ViewerWindow::updateCamera()
{
    view_->applyCamera(camera_);
}

QImage ViewerWindow::capture()
{
    return view_->capture();
}

QImage ViewerWindow::grabWithView()
{
    return view_->paintedInto(grab().toImage(), QRect(container_->mapTo(this, QPoint(0, 0)), container_->size()));
}

QWindow* ViewerWindow::renderWindow() const
{
    return view_->window();
}

void ViewerWindow::setViewSize(const QSize& size)
{
    for (int attempt = 0; attempt < 3 && view_->window()->size() != size; ++attempt) {
        resize(this->size() + size - view_->window()->size());
        QApplication::processEvents();
    }
    updateCamera();
}

Qt3DCore::QEntity* ViewerWindow::rootEntity() const
{
    return view_->root();
}

bool ViewerWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != view_->window())
        return QMainWindow::eventFilter(watched, event);
    if (handEvent(event))
        return true;
    switch (event->type()) {
    case QEvent::MouseButtonPress:
        container_->setFocus();
        cameraDrag_.press(*static_cast<QMouseEvent*>(event));
        return true;
    case QEvent::MouseMove:
        if (cameraDrag_.move(static_cast<QMouseEvent*>(event)->position(), camera_)) {
            if (followed_ >= 0)
                followOffset_ = camera_.target - drawing_->actor(std::size_t(followed_)).head();
            updateCamera();
        }
        return true;
    case QEvent::MouseButtonRelease:
        if (cameraDrag_.release() == view::CameraDrag::Mode::Orbit && cameraDrag_.clicked())
            click(static_cast<QMouseEvent*>(event)->position());
        return true;
    case QEvent::Wheel:
        view::CameraDrag::wheel(*static_cast<QWheelEvent*>(event), camera_);
        updateCamera();
        return true;
    case QEvent::Resize: updateCamera(); break;
    case QEvent::KeyPress: {
        if (view::triggerShortcut(*static_cast<QKeyEvent*>(event), findChildren<QAction*>()))
            return true;
        break;
    }
    default: break;
    }
    return QMainWindow::eventFilter(watched, event);
}

}  // namespace somod::viewer
