#include "orbitcamera.h"

#include <QtMath>
#include <algorithm>

namespace somod::view {

QVector3D OrbitCamera::eye() const
{
    const float y = qDegreesToRadians(yaw), p = qDegreesToRadians(pitch);
    return target + distance * QVector3D(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
}

void OrbitCamera::lookFrom(const QVector3D& from, const QVector3D& at)
{
    const QVector3D offset = from - at;
    target = at;
    distance = std::max(offset.length(), 1.f);
    pitch = qRadiansToDegrees(std::asin(std::clamp(offset.y() / distance, -1.f, 1.f)));
    if (offset.x() != 0 || offset.z() != 0)
        yaw = qRadiansToDegrees(std::atan2(offset.x(), offset.z()));
}

QVector3D OrbitCamera::up() const
{
    // Straight down or up, the screen's top is towards -z turned by the yaw.
    if (std::abs(pitch) > 89.f) {
        const float y = qDegreesToRadians(yaw);
        return QVector3D(-std::sin(y), 0, -std::cos(y)) * (pitch > 0 ? 1.f : -1.f);
    }
    return {0, 1, 0};
}

QMatrix4x4 OrbitCamera::viewMatrix() const
{
    QMatrix4x4 m;
    m.lookAt(eye(), target, up());
    return m;
}

QMatrix4x4 OrbitCamera::projectionMatrix() const
{
    QMatrix4x4 m;
    const double aspect = viewport.height() > 0 ? viewport.width() / viewport.height() : 1.0;
    m.perspective(fieldOfView, float(aspect), nearPlane(), farPlane());
    return m;
}

void OrbitCamera::orbit(float dYaw, float dPitch)
{
    yaw = std::fmod(yaw + dYaw, 360.f);
    pitch = std::clamp(pitch + dPitch, -90.f, 90.f);
}

void OrbitCamera::pan(const QPointF& pixels)
{
    const QVector3D forward = (target - eye()).normalized();
    const QVector3D right = QVector3D::crossProduct(forward, up()).normalized();
    const QVector3D screenUp = QVector3D::crossProduct(right, forward);
    // A pixel at the target's depth.
    const float perPixel =
        2.f * distance * std::tan(qDegreesToRadians(fieldOfView) / 2) / float(std::max(1.0, viewport.height()));
    target += (-right * float(pixels.x()) + screenUp * float(pixels.y())) * perPixel;
}

void OrbitCamera::zoom(float factor)
{
    distance = std::clamp(distance * factor, 1.f, 1e6f);
}

void OrbitCamera::setStandard(Standard view)
{
    switch (view) {
    case Standard::Front: yaw = 0, pitch = 0; break;
    case Standard::Back: yaw = 180, pitch = 0; break;
    case Standard::Top: yaw = 0, pitch = 90; break;
    case Standard::Bottom: yaw = 0, pitch = -90; break;
    case Standard::Right: yaw = 90, pitch = 0; break;
    case Standard::Left: yaw = -90, pitch = 0; break;
    case Standard::Iso: yaw = 35, pitch = 30; break;
    }
}

void OrbitCamera::frame(const Bounds& bounds)
{
    if (bounds.empty)
        return;
    target = bounds.center();
    const float radius = std::max(bounds.radius(), 50.f);
    const double aspect = viewport.height() > 0 ? viewport.width() / viewport.height() : 1.0;
    const float half = qDegreesToRadians(fieldOfView) / 2 * float(std::min(1.0, aspect));
    distance = radius / std::sin(half) * 1.05f;
}

QVector3D OrbitCamera::project(const QVector3D& point) const
{
    const QVector4D clip = projectionMatrix() * viewMatrix() * QVector4D(point, 1);
    if (clip.w() <= 0)
        return {0, 0, 2};
    const QVector3D ndc = clip.toVector3DAffine();
    return {float((double(ndc.x()) + 1) / 2 * viewport.width()), float((1 - double(ndc.y())) / 2 * viewport.height()),
            (ndc.z() + 1) / 2};
}

void OrbitCamera::ray(const QPointF& pixel, QVector3D& origin, QVector3D& direction) const
{
    const QMatrix4x4 inverse = (projectionMatrix() * viewMatrix()).inverted();
    const float x = float(2 * pixel.x() / viewport.width() - 1);
    const float y = float(1 - 2 * pixel.y() / viewport.height());
    origin = inverse.map(QVector3D(x, y, -1));
    direction = (inverse.map(QVector3D(x, y, 1)) - origin).normalized();
}

}  // namespace somod::view
