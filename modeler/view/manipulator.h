#pragma once

#include <QPointF>
#include <QVector3D>
#include <optional>

#include "orbitcamera.h"
#include "viewmath.h"

namespace Qt3DCore {
class QEntity;
class QTransform;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QLayer;
}

namespace somod::view {

// The translate and rotate handles drawn over the selection (three arrows or three rings
// along the object's axes, a constant size on the screen), and what a drag on one makes:
// a Displacement, snapped when asked. The view turns a finished drag into one undo step.
class Manipulator {
public:
    enum class Mode { Translate, Rotate };

    Manipulator(Qt3DCore::QEntity* parent, Qt3DRender::QLayer* layer);

    void setMode(Mode mode);
    Mode mode() const { return mode_; }
    // Shown at `center`, sized for the camera; hidden with nothing selected.
    void show(const QVector3D& center, const OrbitCamera& camera);
    void hide();
    bool visible() const { return visible_; }
    const QVector3D& center() const { return center_; }

    // Snapping steps: millimetres and degrees (0: free).
    double translateStep = 10;
    double rotateStep = 15;
    bool snap = true;

    // The axis (0 x, 1 y, 2 z) whose handle is under `pixel`, if any.
    std::optional<int> handleAt(const OrbitCamera& camera, const QPointF& pixel) const;
    // The handle's screen end point (for tests and for the cursor).
    QPointF handlePoint(const OrbitCamera& camera, int axis) const;

    void beginDrag(int axis, const OrbitCamera& camera, const QPointF& pixel);
    // The displacement from the start of the drag to `pixel`; a turn adds up as the mouse
    // goes round, so one drag may turn more than half a turn.
    Displacement drag(const OrbitCamera& camera, const QPointF& pixel);
    bool dragging() const { return dragAxis_.has_value(); }
    void endDrag() { dragAxis_.reset(); }

private:
    float handleLength(const OrbitCamera& camera) const;
    double snapped(double value, double step) const;

    Mode mode_ = Mode::Translate;
    bool visible_ = false;
    QVector3D center_;
    float size_ = 100;
    Qt3DCore::QEntity* translateHandles_ = nullptr;
    Qt3DCore::QEntity* rotateHandles_ = nullptr;
    Qt3DCore::QTransform* transform_ = nullptr;
    Qt3DCore::QEntity* root_ = nullptr;
    std::optional<int> dragAxis_;
    QPointF dragStart_;
    QPointF dragLast_;
    double turned_ = 0;  // degrees on the screen since the drag began, unsnapped
};

}  // namespace somod::view
