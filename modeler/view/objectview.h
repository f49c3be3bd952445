#pragma once

#include <QImage>
#include <QPointer>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "actordrag.h"
#include "cameradrag.h"
#include "manipulator.h"
#include "objectscene.h"
#include "orbitcamera.h"
#include "partgeometry.h"
#include "scenedrawing.h"
#include "viewwindow.h"

class QAction;
class QActionGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QWindow;

namespace Qt3DCore {
class QEntity;
}

namespace somod::runtime {
class Scene;
}
namespace somod::editor {
class Document;
struct ChangeEvent;
}  // namespace somod::editor

namespace somod::view {

// The 3D view of the modeler (thesis 4.4.2 and 4.4.3): the object drawn from its document in
// a Qt3D window inside the widget tree, orbit, pan and zoom with the mouse, standard views,
// a floor grid and axes; picking and highlighting of the selected feature; translate and
// rotate manipulators whose every drag is one undo step; defining an action by displacing a
// part; a slider that previews a command. See docs/view.md.
class ObjectView final : public QWidget {
    Q_OBJECT
public:
    explicit ObjectView(QWidget* parent = nullptr);
    ~ObjectView() override;

    void setDocument(editor::Document* document);
    editor::Document* document() const { return document_; }

    // The feature the lists show; parts, positions and gestures are highlighted, a command
    // gets the preview slider. Does not emit picked().
    void setSelection(FeatureKind kind, int index);
    std::optional<ItemId> selection() const { return selection_; }

    OrbitCamera& camera() { return camera_; }
    void setStandardView(OrbitCamera::Standard view);
    void frameSelection();
    void frameAll();
    // The Qt3D window (mouse and key events for tests go there) and a point of the object
    // in its pixels.
    QWindow* renderWindow() const;
    QPointF project(const QVector3D& point) const;

    ObjectScene& scene() { return *scene_; }
    Qt3DCore::QEntity* rootEntity() const;
    Manipulator& manipulator() { return *manipulator_; }
    QList<QAction*> viewActions() const;
    QAction* defineActionAction() const { return defineAction_; }
    QAction* saveActionAction() const { return saveAction_; }
    QSlider* commandSlider() const { return commandSlider_; }

    // Moves the selection by the numbers in the numeric fields (one undo step).
    void applyNumericEntry();
    // The parts as the selected command leaves them at `s` in [0, 1] (ini to end).
    void previewCommand(double s);

    // Draws a simulation of the document's object instead of the object at rest (somod's preview,
    // issue 15): its first instance's parts where the runtime has them, and its actors, with the
    // drawing soview uses; null: the document as it is again. `generation` tells one simulation
    // from the next (a new Scene may sit where the last one was).
    void showSimulation(const runtime::Scene* scene, std::uint64_t generation = 0);
    const SceneDrawing* simulation() const { return simulation_.get(); }

    // The next frame as rendered (Qt3D's render capture); null after `timeoutMs`.
    QImage capture(int timeoutMs = 5000);
    // `top` grabbed with the 3D view drawn in (a widget grab leaves the Qt3D window out).
    QImage grabWithView(QWidget* top);

    QSize sizeHint() const override { return {720, 560}; }

signals:
    // A click in the view chose this feature.
    void picked(somod::FeatureKind kind, int index);
    // A test actor of the simulation shown was dragged (the drag is drawn, the simulation
    // untouched): its feet, which stood where the simulation had them, to `floorPoint` (y 0).
    void actorMoved(std::size_t actor, QVector3D floorPoint);
    // The view's warnings changed (parts shown as placeholders).
    void warningsChanged(const QStringList& warnings);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    QWidget* createToolBar();
    void documentChanged(const editor::ChangeEvent& event);
    void rebuild();
    void replace();
    void updateCamera();
    void updateManipulator();
    void mousePress(QMouseEvent* event);
    void mouseMove(QMouseEvent* event);
    void mouseRelease(QMouseEvent* event);
    void pickAt(const QPointF& pixel);
    // The simulation's actors under the mouse: dragged, or shown as draggable by the cursor.
    bool pressActor(const QPointF& pixel);
    void showActorDrag();
    void endActorDrag();
    void hoverActors(const QPointF& pixel);
    // Applies a displacement to the selection: one undo step, or a step of the action being defined.
    void commit(const Displacement& step);
    void showDrag(const Displacement& step);
    void previewDisplacement(const std::vector<Displacement>& steps);
    void saveDefinedAction();
    void cancelDefinedAction();
    std::optional<int> selectedCommand() const;

    QPointer<editor::Document> document_;
    std::unique_ptr<ViewWindow> view_;
    QWidget* container_ = nullptr;
    std::unique_ptr<PartGeometry> geometry_;
    std::unique_ptr<ObjectScene> scene_;
    std::unique_ptr<SceneDrawing> simulation_;
    const runtime::Scene* shownScene_ = nullptr;
    std::uint64_t shownGeneration_ = 0;
    std::unique_ptr<Manipulator> manipulator_;
    OrbitCamera camera_;
    std::optional<ItemId> selection_;
    FeatureKind selectedKind_ = FeatureKind::Part;
    int selectedIndex_ = -1;

    // The mouse: what the press began.
    CameraDrag cameraDrag_;
    ActorDrag actorDrag_;
    bool overActor_ = false;  // the cursor says an actor can be dragged
    bool handleDrag_ = false;  // a manipulator's handle is being dragged
    bool framePending_ = false;

    // The action being defined: the displacements so far, shown but not in the document.
    std::vector<Displacement> definedSteps_;

    QAction* defineAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* translateMode_ = nullptr;
    QAction* rotateMode_ = nullptr;
    QAction* snapAction_ = nullptr;
    std::vector<QAction*> viewActions_;
    QDoubleSpinBox* translateStep_ = nullptr;
    QDoubleSpinBox* rotateStep_ = nullptr;
    QDoubleSpinBox* numeric_[3] = {};
    QDoubleSpinBox* angle_ = nullptr;
    QComboBox* angleAxis_ = nullptr;
    QSlider* commandSlider_ = nullptr;
    QLabel* commandLabel_ = nullptr;
    QLabel* warningLabel_ = nullptr;
    // What the parts and gestures look like, to tell a move from a change of shape.
    std::vector<std::string> shownShapes_;
};

}  // namespace somod::view
