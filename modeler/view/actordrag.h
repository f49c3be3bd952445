#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QVector3D>
#include <cstddef>
#include <optional>

namespace somod::runtime {
class Scene;
}

namespace somod::view {

struct OrbitCamera;

// A test actor of somod's preview dragged over the floor (issue 15; docs/view.md, "Dragging the
// preview's actors"). A press on an actor (its body, or the floor near its feet) grabs it; the
// mouse then carries it on the level plane through the point grabbed, so that this point stays
// under the mouse, and its feet stay on the floor. A press that does not move beyond a click's
// few pixels is a click.
class ActorDrag {
public:
    // How near a press must pass to an actor's upright axis, from its feet to its head, to grab
    // it (mm): on the floor, within this of its feet.
    static constexpr float reach = 300;

    // The actor of `scene` a press at `pixel` grabs, the nearest to the camera of those in reach.
    static std::optional<std::size_t> actorAt(const runtime::Scene& scene, const OrbitCamera& camera,
                                              const QPointF& pixel);

    // Grabs `actor` of `scene` (actorAt's) under `pixel`.
    void press(const runtime::Scene& scene, std::size_t actor, const OrbitCamera& camera, const QPointF& pixel);
    // Follows the mouse; true once the drag is under way (it moved beyond a click).
    bool move(const OrbitCamera& camera, const QPointF& pixel);
    // Ends it: where the feet were dragged to (y 0), or nothing for a click.
    std::optional<QVector3D> release(const OrbitCamera& camera, const QPointF& pixel);
    void cancel() { actor_.reset(); }

    bool pressed() const { return actor_.has_value(); }
    bool dragging() const { return pressed() && moved_; }
    std::optional<std::size_t> actor() const { return actor_; }
    // Where the feet are dragged to now, and how that displaces the actor's drawing: moved there,
    // and turned by as much as facing the object's origin from there turns it (as the preview
    // stands its actors).
    QVector3D feet() const { return to_; }
    QMatrix4x4 displacement() const;

private:
    // Where the ray under `pixel` meets the level plane of the grab, if it does ahead.
    std::optional<QVector3D> onGrabPlane(const OrbitCamera& camera, const QPointF& pixel) const;

    std::optional<std::size_t> actor_;
    QVector3D from_;   // the feet when grabbed
    QVector3D to_;     // the feet now
    QVector3D grab_;   // the point grabbed
    float grabHeight_ = 0;  // of the level plane it moves on
    QPointF pressPixel_;
    bool moved_ = false;
};

}  // namespace somod::view
