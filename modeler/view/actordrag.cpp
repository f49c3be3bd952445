#include "actordrag.h"

#include <QVector2D>
#include <QtMath>
#include <algorithm>
#include <cmath>

#include "orbitcamera.h"
#include "somod/runtime/scene.h"

namespace somod::view {
namespace {

// The height of the axis a press may grab an actor by: the test actor is 1.75 m tall.
constexpr float standingHeight = 1800;
constexpr double clickPixels = 3;  // as a click of the camera's (CameraDrag::clicked)

// Where a ray comes nearest the upright segment from `feet` up `standingHeight`.
struct Approach {
    float distance = 0;
    float height = 0;  // above the feet
    float along = 0;   // along the ray
};

Approach nearestApproach(const QVector3D& origin, const QVector3D& direction, const QVector3D& feet)
{
    // With w the ray's origin from the feet, the nearest points of the two lines are at
    // along = (dy w.y - d.w) / (1 - dy^2) and height = w.y + along dy; each is clamped to its own
    // piece (the segment, the ray ahead) and the other taken again from it.
    const QVector3D w = origin - feet;
    const float dy = direction.y();
    const float level = 1 - dy * dy;
    Approach a;
    if (level > 1e-6f)
        a.along = std::max(0.f, (dy * w.y() - QVector3D::dotProduct(direction, w)) / level);
    a.height = std::clamp(w.y() + a.along * dy, 0.f, standingHeight);
    a.along = std::max(0.f, a.height * dy - QVector3D::dotProduct(direction, w));
    a.height = std::clamp(w.y() + a.along * dy, 0.f, standingHeight);
    a.distance = (w + direction * a.along - QVector3D(0, a.height, 0)).length();
    return a;
}

QVector3D feetOf(const runtime::Scene& scene, std::size_t actor)
{
    const auto at = scene.user(std::uint32_t(actor)).position();
    return {float(at.x()), float(at.y()), float(at.z())};
}

// The yaw (degrees, 0 facing +z) of facing the origin from `point`, as the preview stands actors.
float facingOrigin(const QVector3D& point)
{
    return float(qRadiansToDegrees(std::atan2(-point.x(), -point.z())));
}

}  // namespace

std::optional<std::size_t> ActorDrag::actorAt(const runtime::Scene& scene, const OrbitCamera& camera,
                                              const QPointF& pixel)
{
    QVector3D origin, direction;
    camera.ray(pixel, origin, direction);
    std::optional<std::size_t> best;
    float nearest = 0;
    for (std::size_t u = 0; u < scene.userCount(); ++u) {
        const Approach a = nearestApproach(origin, direction, feetOf(scene, u));
        if (a.distance <= reach && (!best || a.along < nearest)) {
            best = u;
            nearest = a.along;
        }
    }
    return best;
}

void ActorDrag::press(const runtime::Scene& scene, std::size_t actor, const OrbitCamera& camera, const QPointF& pixel)
{
    QVector3D origin, direction;
    camera.ray(pixel, origin, direction);
    from_ = to_ = feetOf(scene, actor);
    // Carried on the level plane through the point grabbed; a camera level with it would carry
    // it off to the horizon: then by its feet, on the floor.
    grabHeight_ = from_.y() + nearestApproach(origin, direction, from_).height;
    auto grabbed = onGrabPlane(camera, pixel);
    if (!grabbed) {
        grabHeight_ = from_.y();
        grabbed = onGrabPlane(camera, pixel);
    }
    if (!grabbed) {
        actor_.reset();
        return;
    }
    grab_ = *grabbed;
    actor_ = actor;
    pressPixel_ = pixel;
    moved_ = false;
}

bool ActorDrag::move(const OrbitCamera& camera, const QPointF& pixel)
{
    if (!actor_)
        return false;
    if ((pixel - pressPixel_).manhattanLength() > clickPixels)
        moved_ = true;
    if (!moved_)
        return false;
    if (const auto at = onGrabPlane(camera, pixel))
        to_ = QVector3D(from_.x() + at->x() - grab_.x(), 0, from_.z() + at->z() - grab_.z());
    return true;
}

std::optional<QVector3D> ActorDrag::release(const OrbitCamera& camera, const QPointF& pixel)
{
    const bool dragged = move(camera, pixel);
    actor_.reset();
    if (!dragged)
        return std::nullopt;
    return to_;
}

QMatrix4x4 ActorDrag::displacement() const
{
    QMatrix4x4 m;
    m.translate(to_);
    if (QVector2D(from_.x(), from_.z()).length() > 1 && QVector2D(to_.x(), to_.z()).length() > 1)
        m.rotate(facingOrigin(to_) - facingOrigin(from_), 0, 1, 0);
    m.translate(-from_);
    return m;
}

std::optional<QVector3D> ActorDrag::onGrabPlane(const OrbitCamera& camera, const QPointF& pixel) const
{
    QVector3D origin, direction;
    camera.ray(pixel, origin, direction);
    // Within a few degrees of level, a pixel is metres on the plane.
    if (std::abs(direction.y()) < 0.05f)
        return std::nullopt;
    const float along = (grabHeight_ - origin.y()) / direction.y();
    if (along <= 0)
        return std::nullopt;
    return origin + direction * along;
}

}  // namespace somod::view
