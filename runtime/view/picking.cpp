#include "picking.h"

#include <QPointF>
#include <algorithm>
#include <cmath>

namespace somod::view {
namespace {

// Möller and Trumbore's ray-triangle test; the distance along the ray, or < 0.
float rayTriangle(const QVector3D& o, const QVector3D& d, const QVector3D& a, const QVector3D& b, const QVector3D& c)
{
    const QVector3D e1 = b - a, e2 = c - a;
    const QVector3D p = QVector3D::crossProduct(d, e2);
    const float det = QVector3D::dotProduct(e1, p);
    if (std::abs(det) < 1e-12f)
        return -1;
    const float inv = 1 / det;
    const QVector3D s = o - a;
    const float u = QVector3D::dotProduct(s, p) * inv;
    if (u < 0 || u > 1)
        return -1;
    const QVector3D q = QVector3D::crossProduct(s, e1);
    const float v = QVector3D::dotProduct(d, q) * inv;
    if (v < 0 || u + v > 1)
        return -1;
    return QVector3D::dotProduct(e2, q) * inv;
}

bool rayHitsBox(const QVector3D& o, const QVector3D& d, const Bounds& box)
{
    float near = -1e30f, far = 1e30f;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) < 1e-12f) {
            if (o[axis] < box.min[axis] || o[axis] > box.max[axis])
                return false;
            continue;
        }
        float t0 = (box.min[axis] - o[axis]) / d[axis], t1 = (box.max[axis] - o[axis]) / d[axis];
        if (t0 > t1)
            std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far || far < 0)
            return false;
    }
    return true;
}

}  // namespace

std::optional<float> intersect(const RenderMesh& mesh, const QMatrix4x4& world, const QVector3D& origin,
                               const QVector3D& direction)
{
    bool invertible = false;
    const QMatrix4x4 inverse = world.inverted(&invertible);
    if (!invertible || mesh.bounds.empty)
        return std::nullopt;
    // In the mesh's own coordinates; the distance found there is measured back in the world's.
    const QVector3D o = inverse.map(origin);
    const QVector3D d = inverse.mapVector(direction);
    // Slightly grown, so that flat meshes are not missed.
    Bounds grown = mesh.bounds;
    const QVector3D margin = QVector3D(1, 1, 1) * std::max(1e-3f, mesh.bounds.radius() * 1e-3f);
    grown.min -= margin;
    grown.max += margin;
    if (!rayHitsBox(o, d, grown))
        return std::nullopt;
    float best = -1;
    for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
        const float hit = rayTriangle(o, d, mesh.vertex(mesh.triangles[t]), mesh.vertex(mesh.triangles[t + 1]),
                                      mesh.vertex(mesh.triangles[t + 2]));
        if (hit > 0 && (best < 0 || hit < best))
            best = hit;
    }
    if (best < 0)
        return std::nullopt;
    return (world.map(o + d * best) - origin).length();
}

float distanceToSegment(const QPointF& point, const QPointF& a, const QPointF& b)
{
    const QPointF ab = b - a;
    const double length2 = QPointF::dotProduct(ab, ab);
    double t = length2 > 0 ? QPointF::dotProduct(point - a, ab) / length2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const QPointF nearest = a + ab * t;
    return float(std::hypot(point.x() - nearest.x(), point.y() - nearest.y()));
}

}  // namespace somod::view
