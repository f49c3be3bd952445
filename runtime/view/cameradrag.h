#pragma once

#include <QPointF>

class QMouseEvent;
class QWheelEvent;

namespace somod::view {

struct OrbitCamera;

// How the mouse moves an OrbitCamera, the same in somod's view and in soview (docs/view.md,
// "Camera and keys"): a left drag orbits, a Shift + left or a middle drag pans, a right drag
// zooms, and the wheel zooms. A press that does not move is a click.
class CameraDrag {
public:
    enum class Mode { None, Orbit, Pan, Zoom };

    // Begins the drag a press makes.
    Mode press(const QMouseEvent& event);
    // Moves the camera by the mouse's move; false when no drag is under way.
    bool move(const QPointF& position, OrbitCamera& camera);
    // Ends the drag; returns what it was.
    Mode release();
    Mode mode() const { return mode_; }
    // Whether the mouse stayed where it was pressed (within 3 pixels).
    bool clicked() const { return !moved_; }
    static void wheel(const QWheelEvent& event, OrbitCamera& camera);

private:
    Mode mode_ = Mode::None;
    QPointF pressPoint_;
    QPointF lastPoint_;
    bool moved_ = false;
};

}  // namespace somod::view
