#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QSizeF>
#include <QVector3D>

#include "rendermesh.h"

namespace somod::view {

// A camera turning about a target (the view's orbit, pan and zoom) and the matrices it
// gives; the view sets Qt3D's camera from it and picks with the same matrices.
struct OrbitCamera {
    enum class Standard { Front, Back, Top, Bottom, Left, Right, Iso };

    QVector3D target{0, 500, 0};
    float distance = 4000;  // mm
    float yaw = 35;         // degrees about +y, 0 looks from +z towards -z
    float pitch = 25;       // degrees above the horizon
    float fieldOfView = 40;
    QSizeF viewport{800, 600};

    QVector3D eye() const;
    QVector3D up() const;
    float nearPlane() const { return distance * 0.01f; }
    float farPlane() const { return distance * 50.f; }
    QMatrix4x4 viewMatrix() const;
    QMatrix4x4 projectionMatrix() const;

    void orbit(float dYaw, float dPitch);
    // Moves the target with the mouse: `pixels` on the screen.
    void pan(const QPointF& pixels);
    // Closer (factor < 1) or farther.
    void zoom(float factor);
    void setStandard(Standard view);
    // Looks from `eye` at `target` (aglib's setcamera).
    void lookFrom(const QVector3D& eye, const QVector3D& target);
    // Keeps the direction, moves the target and distance so that `bounds` fills the view.
    void frame(const Bounds& bounds);

    // A point in object coordinates on the screen (pixels from the top left; z in [0,1]
    // is depth, > 1 behind the camera).
    QVector3D project(const QVector3D& point) const;
    // The ray under a pixel: origin on the near plane, unit direction.
    void ray(const QPointF& pixel, QVector3D& origin, QVector3D& direction) const;
};

}  // namespace somod::view
