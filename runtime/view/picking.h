#pragma once

#include <QMatrix4x4>
#include <QVector3D>
#include <optional>

#include "rendermesh.h"

namespace somod::view {

// The distance along a ray (origin, unit direction; object coordinates) to the nearest
// triangle of `mesh` placed by `world`, or nothing. The view picks on the CPU with the
// camera's own matrices, so that a click and a test's projected point agree exactly.
std::optional<float> intersect(const RenderMesh& mesh, const QMatrix4x4& world, const QVector3D& origin,
                               const QVector3D& direction);

// The distance, on the screen, from `point` to the segment from `a` to `b`.
float distanceToSegment(const QPointF& point, const QPointF& a, const QPointF& b);

}  // namespace somod::view
