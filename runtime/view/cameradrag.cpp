#include "cameradrag.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

#include "orbitcamera.h"

namespace somod::view {
namespace {

constexpr float orbitDegreesPerPixel = 0.4f;

}  // namespace

CameraDrag::Mode CameraDrag::press(const QMouseEvent& event)
{
    pressPoint_ = lastPoint_ = event.position();
    moved_ = false;
    if (event.button() == Qt::LeftButton && !(event.modifiers() & Qt::ShiftModifier))
        mode_ = Mode::Orbit;
    else if (event.button() == Qt::MiddleButton || event.button() == Qt::LeftButton)
        mode_ = Mode::Pan;
    else if (event.button() == Qt::RightButton)
        mode_ = Mode::Zoom;
    else
        mode_ = Mode::None;
    return mode_;
}

bool CameraDrag::move(const QPointF& position, OrbitCamera& camera)
{
    const QPointF delta = position - lastPoint_;
    lastPoint_ = position;
    if ((position - pressPoint_).manhattanLength() > 3)
        moved_ = true;
    switch (mode_) {
    case Mode::None: return false;
    case Mode::Orbit: camera.orbit(-float(delta.x()) * orbitDegreesPerPixel, float(delta.y()) * orbitDegreesPerPixel); break;
    case Mode::Pan: camera.pan(delta); break;
    case Mode::Zoom: camera.zoom(std::pow(1.01f, float(delta.y()))); break;
    }
    return true;
}

CameraDrag::Mode CameraDrag::release()
{
    const Mode ended = mode_;
    mode_ = Mode::None;
    return ended;
}

void CameraDrag::wheel(const QWheelEvent& event, OrbitCamera& camera)
{
    camera.zoom(std::pow(0.9f, float(event.angleDelta().y()) / 120.f));
}

}  // namespace somod::view
