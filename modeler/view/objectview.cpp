#include "objectview.h"

#include <QAction>
#include <QActionGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QSlider>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <Qt3DExtras/Qt3DWindow>

#include <utility>

#include "document.h"
#include "qt3dmeshes.h"
#include "viewwindow.h"
#include "somod/runtime/scene.h"

namespace somod::view {
namespace {

constexpr int sliderSteps = 1000;

bool shownInView(FeatureKind kind)
{
    return kind == FeatureKind::Part || kind == FeatureKind::Position || kind == FeatureKind::Gesture;
}

std::vector<std::string> shapesOf(const SmartObject& object)
{
    std::vector<std::string> shapes;
    for (const auto& part : object.parts)
        shapes.push_back(part.file);
    shapes.emplace_back("|");
    for (const auto& gesture : object.gestures)
        shapes.push_back(gesture.handShape + (gesture.modeledFor == Hand::Right ? "/r" : "/l"));
    shapes.push_back(std::to_string(object.positions.size()));
    return shapes;
}

QString name(const std::string& text)
{
    return QString::fromStdString(text);
}

}  // namespace

ObjectView::ObjectView(QWidget* parent) : QWidget(parent), geometry_(makePartGeometry())
{
    setObjectName("objectView");
    view_ = std::make_unique<ViewWindow>();
    container_ = QWidget::createWindowContainer(view_->window(), this);
    container_->setObjectName("objectViewWindow");
    container_->setFocusPolicy(Qt::StrongFocus);
    container_->setMinimumSize(200, 150);
    view_->window()->installEventFilter(this);

    scene_ = std::make_unique<ObjectScene>(view_->root(), *geometry_);
    manipulator_ = std::make_unique<Manipulator>(view_->root(), view_->overlay());

    createActions();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(createToolBar());
    layout->addWidget(container_, 1);
    setStandardView(OrbitCamera::Standard::Iso);
}

ObjectView::~ObjectView()
{
    view_->window()->removeEventFilter(this);
}

Qt3DCore::QEntity* ObjectView::rootEntity() const
{
    return view_->root();
}

void ObjectView::createActions()
{
    const auto make = [this](const QString& text, const QKeySequence& key, auto slot) {
        auto* action = new QAction(text, this);
        action->setShortcut(key);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(action, &QAction::triggered, this, slot);
        addAction(action);
        viewActions_.push_back(action);
        return action;
    };
    using Standard = OrbitCamera::Standard;
    make(tr("Front View"), QKeySequence(Qt::Key_1), [this] { setStandardView(Standard::Front); });
    make(tr("Side View"), QKeySequence(Qt::Key_3), [this] { setStandardView(Standard::Right); });
    make(tr("Top View"), QKeySequence(Qt::Key_7), [this] { setStandardView(Standard::Top); });
    make(tr("Back View"), QKeySequence(Qt::CTRL | Qt::Key_1), [this] { setStandardView(Standard::Back); });
    make(tr("Iso View"), QKeySequence(Qt::Key_0), [this] { setStandardView(Standard::Iso); });
    make(tr("Frame Selection"), QKeySequence(Qt::Key_F), [this] { frameSelection(); });
    make(tr("Frame All"), QKeySequence(Qt::Key_Home), [this] { frameAll(); });

    auto* modes = new QActionGroup(this);
    translateMode_ = make(tr("Move"), QKeySequence(Qt::Key_W), [this] {
        manipulator_->setMode(Manipulator::Mode::Translate);
        updateManipulator();
    });
    rotateMode_ = make(tr("Turn"), QKeySequence(Qt::Key_E), [this] {
        manipulator_->setMode(Manipulator::Mode::Rotate);
        updateManipulator();
    });
    for (auto* mode : {translateMode_, rotateMode_}) {
        mode->setCheckable(true);
        modes->addAction(mode);
    }
    translateMode_->setChecked(true);
    snapAction_ = make(tr("Snap"), QKeySequence(Qt::Key_S), [this](bool on) { manipulator_->snap = on; });
    snapAction_->setCheckable(true);
    snapAction_->setChecked(manipulator_->snap);
    defineAction_ = make(tr("Define Action"), QKeySequence(Qt::Key_A), [] {});
    defineAction_->setCheckable(true);
    connect(defineAction_, &QAction::toggled, this, [this](bool on) {
        if (!on)
            cancelDefinedAction();
    });
    defineAction_->setToolTip(tr("Drags of the selected part define a movement instead of moving it; "
                                 "Save Action keeps it as an action and a command"));
    saveAction_ = make(tr("Save Action"), QKeySequence(Qt::CTRL | Qt::Key_Return), [this] { saveDefinedAction(); });
    saveAction_->setEnabled(false);
}

QWidget* ObjectView::createToolBar()
{
    auto* bar = new QToolBar;
    bar->setObjectName("objectViewToolBar");
    bar->setIconSize({16, 16});
    for (int i = 0; i < 7; ++i)
        bar->addAction(viewActions_[std::size_t(i)]);
    bar->addSeparator();
    bar->addAction(translateMode_);
    bar->addAction(rotateMode_);
    bar->addAction(snapAction_);
    const auto spin = [bar](double max, double value, const QString& suffix, int decimals) {
        auto* box = new QDoubleSpinBox;
        box->setRange(-max, max);
        box->setDecimals(decimals);
        box->setValue(value);
        box->setSuffix(suffix);
        box->setKeyboardTracking(false);
        bar->addWidget(box);
        return box;
    };
    translateStep_ = spin(10000, manipulator_->translateStep, " mm", 1);
    translateStep_->setMinimum(0);
    translateStep_->setToolTip(tr("Snapping step of moves"));
    rotateStep_ = spin(180, manipulator_->rotateStep, QString::fromUtf8("\u00b0"), 1);
    rotateStep_->setMinimum(0);
    rotateStep_->setToolTip(tr("Snapping step of turns"));
    connect(translateStep_, &QDoubleSpinBox::valueChanged, this, [this](double v) { manipulator_->translateStep = v; });
    connect(rotateStep_, &QDoubleSpinBox::valueChanged, this, [this](double v) { manipulator_->rotateStep = v; });

    // Numeric entry: what a drag does as it goes, or a move to type and apply.
    auto* numbers = new QToolBar;
    numbers->setObjectName("objectViewNumbers");
    numbers->addWidget(new QLabel(tr(" Move by ")));
    const char* axesNames[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        numeric_[a] = new QDoubleSpinBox;
        numeric_[a]->setRange(-1e6, 1e6);
        numeric_[a]->setDecimals(2);
        numeric_[a]->setPrefix(QString("%1 ").arg(axesNames[a]));
        numeric_[a]->setSuffix(" mm");
        numbers->addWidget(numeric_[a]);
    }
    numbers->addWidget(new QLabel(tr(" turn ")));
    angle_ = new QDoubleSpinBox;
    angle_->setRange(-360, 360);
    angle_->setDecimals(2);
    angle_->setSuffix(QString::fromUtf8("\u00b0"));
    numbers->addWidget(angle_);
    angleAxis_ = new QComboBox;
    angleAxis_->addItems({tr("about x"), tr("about y"), tr("about z")});
    angleAxis_->setCurrentIndex(1);
    numbers->addWidget(angleAxis_);
    auto* apply = numbers->addAction(tr("Apply"));
    connect(apply, &QAction::triggered, this, [this] { applyNumericEntry(); });
    numbers->addSeparator();
    numbers->addAction(defineAction_);
    numbers->addAction(saveAction_);
    numbers->addSeparator();
    commandLabel_ = new QLabel(tr(" Command "));
    numbers->addWidget(commandLabel_);
    commandSlider_ = new QSlider(Qt::Horizontal);
    commandSlider_->setObjectName("commandSlider");
    commandSlider_->setRange(0, sliderSteps);
    commandSlider_->setMinimumWidth(120);
    commandSlider_->setEnabled(false);
    commandSlider_->setToolTip(tr("Select a command to preview it: the parts move from its ini to its end"));
    numbers->addWidget(commandSlider_);
    connect(commandSlider_, &QSlider::valueChanged, this, [this](int v) { previewCommand(double(v) / sliderSteps); });
    warningLabel_ = new QLabel;
    warningLabel_->setObjectName("objectViewWarnings");
    numbers->addWidget(warningLabel_);

    auto* bars = new QWidget;
    auto* layout = new QVBoxLayout(bars);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(bar);
    layout->addWidget(numbers);
    return bars;
}

QList<QAction*> ObjectView::viewActions() const
{
    return {viewActions_.begin(), viewActions_.end()};
}

QWindow* ObjectView::renderWindow() const
{
    return view_->window();
}

void ObjectView::setDocument(editor::Document* document)
{
    if (document_)
        disconnect(document_, nullptr, this, nullptr);
    document_ = document;
    selection_.reset();
    selectedIndex_ = -1;
    definedSteps_.clear();
    defineAction_->setChecked(false);
    if (document_)
        connect(document_, &editor::Document::changed, this, &ObjectView::documentChanged);
    rebuild();
    frameAll();
    framePending_ = true;  // again once the window has its size
}

void ObjectView::rebuild()
{
    if (!document_) {
        scene_->rebuild({}, {});
        return;
    }
    scene_->rebuild(document_->object(), document_->fileName());
    view_->markChanged();
    shownShapes_ = shapesOf(document_->object());
    const auto& warnings = scene_->warnings();
    warningLabel_->setText(warnings.isEmpty() ? QString() : tr(" %n part(s) not shown as modeled", nullptr,
                                                                int(warnings.size())));
    warningLabel_->setToolTip(warnings.join('\n'));
    scene_->setHighlight(selection_);
    replace();
    emit warningsChanged(warnings);
}

void ObjectView::documentChanged(const editor::ChangeEvent& event)
{
    using Type = editor::ChangeEvent::Type;
    if (event.type == Type::DescriptionChanged)
        return;
    // Indices shift when features come and go; the lists then say what is selected.
    if (event.type != Type::FeatureChanged && shownInView(event.kind))
        definedSteps_.clear();
    if (event.type == Type::Reset || shapesOf(document_->object()) != shownShapes_)
        rebuild();
    else
        replace();
}

// Where everything is now: the document, then the command being previewed or the action
// being defined.
void ObjectView::replace()
{
    if (!document_)
        return;
    if (selectedCommand() && commandSlider_->value() > 0)
        previewCommand(double(commandSlider_->value()) / sliderSteps);
    else if (!definedSteps_.empty())
        previewDisplacement(definedSteps_);
    else
        scene_->place(document_->object());
    updateManipulator();
}

void ObjectView::setSelection(FeatureKind kind, int index)
{
    const bool sameCommand = kind == FeatureKind::Command && selectedKind_ == kind && selectedIndex_ == index;
    selectedKind_ = kind;
    selectedIndex_ = index;
    const std::optional<ItemId> next =
        shownInView(kind) && index >= 0 ? std::optional<ItemId>(ItemId{kind, index}) : std::nullopt;
    if (next != selection_ && !definedSteps_.empty())
        defineAction_->setChecked(false);  // drops the movement being defined
    selection_ = next;
    scene_->setHighlight(selection_);
    const auto command = selectedCommand();
    commandSlider_->setEnabled(command.has_value());
    const editor::Document* document = document_.data();
    commandLabel_->setText(command && document
                               ? tr(" Command '%1' ").arg(name(document->object().commands[std::size_t(*command)].name))
                               : tr(" Command "));
    if (!sameCommand) {
        const QSignalBlocker block(commandSlider_);
        commandSlider_->setValue(0);
    }
    replace();
}

std::optional<int> ObjectView::selectedCommand() const
{
    const editor::Document* document = document_.data();
    if (!document || selectedKind_ != FeatureKind::Command || selectedIndex_ < 0 ||
        selectedIndex_ >= int(document->object().commands.size()))
        return std::nullopt;
    return selectedIndex_;
}

void ObjectView::previewCommand(double s)
{
    const auto command = selectedCommand();
    const editor::Document* document = document_.data();
    if (!command || !document)
        return;
    const auto& object = document->object();
    scene_->place(object, commandMotions(object, object.commands[std::size_t(*command)].name, s));
    updateManipulator();
}

void ObjectView::setStandardView(OrbitCamera::Standard view)
{
    framePending_ = false;
    camera_.setStandard(view);
    updateCamera();
}

void ObjectView::frameAll()
{
    framePending_ = false;
    auto bounds = scene_->bounds();
    if (shownScene_ && simulation_)
        bounds.add(simulation_->bounds());  // the preview's actors too
    if (bounds.empty) {
        bounds.add({-500, 0, -500});
        bounds.add({500, 1000, 500});
    }
    camera_.frame(bounds);
    updateCamera();
}

void ObjectView::frameSelection()
{
    framePending_ = false;
    const SceneItem* item = selection_ ? scene_->find(*selection_) : nullptr;
    if (!item) {
        frameAll();
        return;
    }
    camera_.frame(scene_->bounds(*item));
    updateCamera();
}

void ObjectView::updateCamera()
{
    view_->applyCamera(camera_);
    updateManipulator();
}

QPointF ObjectView::project(const QVector3D& point) const
{
    return camera_.project(point).toPointF();
}

void ObjectView::updateManipulator()
{
    const SceneItem* item = selection_ ? scene_->find(*selection_) : nullptr;
    view_->setOverlayOverScene(item != nullptr);
    if (!item) {
        manipulator_->hide();
        return;
    }
    // Parts turn about the middle of what they show; glyphs about their own origin.
    const QVector3D center =
        item->id.kind == FeatureKind::Part ? scene_->bounds(*item).center() : item->world.map(QVector3D());
    if (!manipulator_->dragging())
        manipulator_->show(center, camera_);
}

bool ObjectView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != view_->window())
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: mousePress(static_cast<QMouseEvent*>(event)); return true;
    case QEvent::MouseMove: mouseMove(static_cast<QMouseEvent*>(event)); return true;
    case QEvent::MouseButtonRelease: mouseRelease(static_cast<QMouseEvent*>(event)); return true;
    case QEvent::Wheel: {
        CameraDrag::wheel(*static_cast<QWheelEvent*>(event), camera_);
        updateCamera();
        return true;
    }
    case QEvent::Resize:
        if (framePending_ && !view_->window()->size().isEmpty()) {
            framePending_ = false;
            frameAll();
        }
        updateCamera();
        break;
    case QEvent::KeyPress: {
        // The Qt3D window is not a widget: its keys reach the window's shortcuts from here.
        const auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Escape && actorDrag_.pressed()) {
            endActorDrag();  // before any shortcut of Escape's: the actor back where it stands
            return true;
        }
        if (triggerShortcut(*key, viewActions() + window()->findChildren<QAction*>()))
            return true;
        if (key->key() == Qt::Key_Escape && manipulator_->dragging()) {
            manipulator_->endDrag();
            handleDrag_ = false;
            replace();
            return true;
        }
        break;
    }
    default: break;
    }
    return QWidget::eventFilter(watched, event);
}

void ObjectView::mousePress(QMouseEvent* event)
{
    framePending_ = false;
    container_->setFocus();
    if (actorDrag_.pressed())
        return;  // another button while an actor is carried
    if (event->button() == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier)) {
        if (const auto axis = manipulator_->handleAt(camera_, event->position())) {
            manipulator_->beginDrag(*axis, camera_, event->position());
            handleDrag_ = true;
            return;
        }
        if (pressActor(event->position()))
            return;
    }
    cameraDrag_.press(*event);
}

void ObjectView::mouseMove(QMouseEvent* event)
{
    if (handleDrag_) {
        showDrag(manipulator_->drag(camera_, event->position()));
        return;
    }
    if (actorDrag_.pressed()) {
        if (actorDrag_.move(camera_, event->position()))
            showActorDrag();
        return;
    }
    if (cameraDrag_.move(event->position(), camera_))
        updateCamera();
    else
        hoverActors(event->position());
}

void ObjectView::mouseRelease(QMouseEvent* event)
{
    if (std::exchange(handleDrag_, false)) {
        const Displacement step = manipulator_->drag(camera_, event->position());
        manipulator_->endDrag();
        commit(step);
        return;
    }
    if (actorDrag_.pressed() && event->button() == Qt::LeftButton) {
        const std::size_t actor = *actorDrag_.actor();
        const auto moved = actorDrag_.release(camera_, event->position());
        endActorDrag();
        if (moved)
            emit actorMoved(actor, *moved);
        else
            pickAt(event->position());  // a click on an actor is one on what is behind it
        return;
    }
    if (cameraDrag_.release() != CameraDrag::Mode::Orbit || !cameraDrag_.clicked())
        return;
    pickAt(event->position());
}

// A click: the feature under the mouse.
void ObjectView::pickAt(const QPointF& pixel)
{
    QVector3D origin, direction;
    camera_.ray(pixel, origin, direction);
    const auto hit = scene_->pick(origin, direction);
    if (!hit)
        return;
    setSelection(hit->kind, hit->index);
    emit picked(hit->kind, hit->index);
}

bool ObjectView::pressActor(const QPointF& pixel)
{
    const auto actor = shownScene_ ? ActorDrag::actorAt(*shownScene_, camera_, pixel) : std::nullopt;
    if (!actor)
        return false;
    actorDrag_.press(*shownScene_, *actor, camera_, pixel);
    if (actorDrag_.pressed())
        view_->window()->setCursor(Qt::ClosedHandCursor);
    return actorDrag_.pressed();
}

void ObjectView::showActorDrag()
{
    if (!simulation_ || !actorDrag_.dragging() || *actorDrag_.actor() >= simulation_->actorCount())
        return;
    simulation_->actor(*actorDrag_.actor()).setDisplacement(actorDrag_.displacement());
    view_->markChanged();
}

// The drag over (released or cancelled): the actor drawn where the simulation has it.
void ObjectView::endActorDrag()
{
    if (const auto actor = actorDrag_.actor(); actor && simulation_ && *actor < simulation_->actorCount())
        simulation_->actor(*actor).setDisplacement({});
    actorDrag_.cancel();
    overActor_ = false;
    view_->window()->unsetCursor();
    view_->markChanged();
}

void ObjectView::hoverActors(const QPointF& pixel)
{
    const bool over = shownScene_ && ActorDrag::actorAt(*shownScene_, camera_, pixel);
    if (over == std::exchange(overActor_, over))
        return;
    if (over)
        view_->window()->setCursor(Qt::OpenHandCursor);
    else
        view_->window()->unsetCursor();
}

void ObjectView::showSimulation(const runtime::Scene* scene, std::uint64_t generation)
{
    if (actorDrag_.pressed() && (!scene || *actorDrag_.actor() >= scene->userCount()))
        endActorDrag();  // its actor is gone
    if (!scene) {
        if (simulation_)
            simulation_->clear();
        shownScene_ = nullptr;
        replace();
        return;
    }
    if (!simulation_)
        simulation_ = std::make_unique<SceneDrawing>(view_->root(), *geometry_, false);
    if (scene != shownScene_ || generation != shownGeneration_) {  // a new simulation: its actors anew
        simulation_->rebuild(*scene);
        shownScene_ = scene;
        shownGeneration_ = generation;
    }
    simulation_->update(*scene);
    showActorDrag();  // a new simulation's figure too, while the preview plays on under a drag
    if (document_ && scene->instanceCount() > 0)
        scene_->placeParts(SceneDrawing::partWorldsNow(*scene, 0, partWorlds(document_->object())));
    view_->markChanged();
}

QImage ObjectView::capture(int timeoutMs)
{
    return view_->capture(timeoutMs);
}

QImage ObjectView::grabWithView(QWidget* top)
{
    QImage shot = top->grab().toImage();
    if (!isVisible())
        return shot;
    return view_->paintedInto(shot, QRect(container_->mapTo(top, QPoint(0, 0)), container_->size()));
}

}  // namespace somod::view
