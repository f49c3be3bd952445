#include "shapes.h"

#include <QtMath>
#include <algorithm>
#include <cctype>

namespace somod::view {
namespace {

// Two unit vectors normal to `axis` and to each other.
std::pair<QVector3D, QVector3D> basisAround(const QVector3D& axis)
{
    const QVector3D a = axis.normalized();
    const QVector3D helper = std::abs(a.y()) < 0.9f ? QVector3D(0, 1, 0) : QVector3D(1, 0, 0);
    const QVector3D u = QVector3D::crossProduct(helper, a).normalized();
    return {u, QVector3D::crossProduct(a, u)};
}

constexpr float graspOffset = 120;  // mm from the wrist to where the fingers close

}  // namespace

void MeshBuilder::triangle(const QVector3D& a, const QVector3D& b, const QVector3D& c, const QVector3D& normal)
{
    mesh_.triangles.insert(mesh_.triangles.end(), {vertex(a, normal), vertex(b, normal), vertex(c, normal)});
}

std::uint32_t MeshBuilder::vertex(const QVector3D& p, const QVector3D& n)
{
    const auto index = static_cast<std::uint32_t>(mesh_.vertexCount());
    mesh_.positions.insert(mesh_.positions.end(), {p.x(), p.y(), p.z()});
    mesh_.normals.insert(mesh_.normals.end(), {n.x(), n.y(), n.z()});
    return index;
}

MeshBuilder& MeshBuilder::smoothTube(const QVector3D& from, const QVector3D& to, float radius, float toRadius, int sides)
{
    const QVector3D axis = (to - from).normalized();
    const auto [u, v] = basisAround(axis);
    const auto first = static_cast<std::uint32_t>(mesh_.vertexCount());
    for (int i = 0; i < sides; ++i) {
        const float a = 2 * float(M_PI) * float(i) / float(sides);
        const QVector3D d = u * std::cos(a) + v * std::sin(a);
        vertex(from + d * radius, d);
        vertex(to + d * toRadius, d);
    }
    for (int i = 0; i < sides; ++i) {
        const auto p0 = first + 2 * std::uint32_t(i), p1 = first + 2 * std::uint32_t((i + 1) % sides);
        mesh_.triangles.insert(mesh_.triangles.end(), {p0, p1, p1 + 1, p0, p1 + 1, p0 + 1});
    }
    return *this;
}

MeshBuilder& MeshBuilder::smoothBall(const QVector3D& center, float radius, int rings)
{
    const int around = 2 * rings;
    const QVector3D up(0, 1, 0);
    const auto top = vertex(center + up * radius, up);
    const auto first = static_cast<std::uint32_t>(mesh_.vertexCount());
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < around; ++j) {
            const float polar = float(M_PI) * float(i) / float(rings);
            const float azimuth = 2 * float(M_PI) * float(j) / float(around);
            const QVector3D n(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
            vertex(center + n * radius, n);
        }
    const auto bottom = vertex(center - up * radius, -up);
    const auto at = [&](int ring, int j) { return first + std::uint32_t((ring - 1) * around + (j % around)); };
    for (int j = 0; j < around; ++j) {
        mesh_.triangles.insert(mesh_.triangles.end(), {top, at(1, j + 1), at(1, j)});
        mesh_.triangles.insert(mesh_.triangles.end(), {bottom, at(rings - 1, j), at(rings - 1, j + 1)});
        for (int i = 1; i < rings - 1; ++i)
            mesh_.triangles.insert(mesh_.triangles.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j),
                                                          at(i + 1, j + 1), at(i + 1, j)});
    }
    return *this;
}

MeshBuilder& MeshBuilder::box(const QVector3D& lo, const QVector3D& hi, const QMatrix4x4& transform)
{
    const auto corner = [&](int i) {
        return transform.map(QVector3D(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()));
    };
    // Each face as four corners, counter-clockwise seen from outside.
    static constexpr int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : faces) {
        const QVector3D a = corner(f[0]), b = corner(f[1]), c = corner(f[2]), d = corner(f[3]);
        const QVector3D n = QVector3D::normal(a, b, c);
        triangle(a, b, c, n);
        triangle(a, c, d, n);
    }
    return *this;
}

MeshBuilder& MeshBuilder::cylinder(const QVector3D& from, const QVector3D& to, float radius, float toRadius, int sides)
{
    const QVector3D axis = (to - from).normalized();
    const auto [u, v] = basisAround(axis);
    for (int i = 0; i < sides; ++i) {
        const float a0 = 2 * float(M_PI) * float(i) / float(sides);
        const float a1 = 2 * float(M_PI) * float(i + 1) / float(sides);
        const QVector3D d0 = u * std::cos(a0) + v * std::sin(a0);
        const QVector3D d1 = u * std::cos(a1) + v * std::sin(a1);
        const QVector3D p0 = from + d0 * radius, p1 = from + d1 * radius;
        const QVector3D q0 = to + d0 * toRadius, q1 = to + d1 * toRadius;
        const QVector3D side = ((d0 + d1) * 0.5f).normalized();
        triangle(p0, p1, q1, side);
        if (toRadius > 0)
            triangle(p0, q1, q0, side);
        triangle(from, p1, p0, -axis);
        if (toRadius > 0)
            triangle(to, q0, q1, axis);
    }
    return *this;
}

MeshBuilder& MeshBuilder::sphere(const QVector3D& center, float radius, int rings)
{
    const int around = 2 * rings;
    const auto point = [&](int i, int j) {
        const float polar = float(M_PI) * float(i) / float(rings);
        const float azimuth = 2 * float(M_PI) * float(j) / float(around);
        return QVector3D(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
    };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < around; ++j) {
            const QVector3D a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
            const QVector3D n = (a + b + c + d).normalized();
            if (i > 0)
                triangle(center + a * radius, center + d * radius, center + c * radius, n);
            if (i < rings - 1)
                triangle(center + a * radius, center + c * radius, center + b * radius, n);
        }
    return *this;
}

MeshBuilder& MeshBuilder::torus(const QVector3D& center, const QVector3D& axis, float radius, float tube, int segments)
{
    const QVector3D a = axis.normalized();
    const auto [u, v] = basisAround(a);
    constexpr int around = 6;
    const auto point = [&](int i, int j, QVector3D* normal) {
        const float s = 2 * float(M_PI) * float(i) / float(segments);
        const float t = 2 * float(M_PI) * float(j) / float(around);
        const QVector3D radial = u * std::cos(s) + v * std::sin(s);
        const QVector3D n = radial * std::cos(t) + a * std::sin(t);
        if (normal)
            *normal = n;
        return center + radial * radius + n * tube;
    };
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < around; ++j) {
            QVector3D n;
            const QVector3D p00 = point(i, j, &n), p10 = point(i + 1, j, nullptr);
            const QVector3D p11 = point(i + 1, j + 1, nullptr), p01 = point(i, j + 1, nullptr);
            triangle(p00, p10, p11, n);
            triangle(p00, p11, p01, n);
        }
    return *this;
}

RenderMesh MeshBuilder::build(const QColor& color) const
{
    RenderMesh mesh = mesh_;
    mesh.color = color;
    mesh.computeBounds();
    return mesh;
}

HandShape handShapeOf(const std::string& name)
{
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const auto has = [&](const char* word) { return lower.find(word) != std::string::npos; };
    if (has("point") || has("push") || has("press") || has("button") || has("index"))
        return HandShape::Point;
    if (has("grasp") || has("grab") || has("pull") || has("take") || has("hold") || has("fist"))
        return HandShape::Grasp;
    return HandShape::Flat;
}

RenderMesh handMesh(HandShape shape, bool rightHand, const QColor& color)
{
    MeshBuilder b;
    const float side = rightHand ? -1.f : 1.f;  // the thumb's side along z
    b.box({0, -12, -42}, {100, 12, 42});        // palm
    // Four fingers across the palm's front edge, index nearest the thumb.
    for (int f = 0; f < 4; ++f) {
        const float z = side * (30.f - float(f) * 20.f);
        const float length = f == 0 || f == 3 ? 70.f : 80.f;
        const bool straight = shape == HandShape::Flat || (shape == HandShape::Point && f == 0);
        if (straight) {
            b.box({100, -8, z - 8}, {100 + length, 8, z + 8});
        } else {
            // Curled: the first phalanx forward, the rest bent down under the palm.
            b.box({100, -8, z - 8}, {135, 8, z + 8});
            QMatrix4x4 bend;
            bend.translate(135, 0, z);
            bend.rotate(shape == HandShape::Grasp ? -75.f : -110.f, 0, 0, 1);
            b.box({0, -8, -8}, {length - 30, 8, 8}, bend);
        }
    }
    // The thumb, out to the side and forward.
    QMatrix4x4 thumb;
    thumb.translate(30, 0, side * 42);
    thumb.rotate(side * (shape == HandShape::Grasp ? -20.f : -45.f), 0, 1, 0);
    b.box({0, -9, -9}, {70, 9, 9}, thumb);
    // The hand matrix places the grasp, where the fingers close: the palm lies behind it.
    RenderMesh mesh = b.build(color);
    for (std::size_t i = 0; i < mesh.positions.size(); i += 3)
        mesh.positions[i] -= graspOffset;
    mesh.computeBounds();
    return mesh;
}

RenderMesh seatMesh(const QColor& color)
{
    MeshBuilder b;
    b.box({-170, -30, -130}, {170, 0, 130});
    b.cylinder({0, 10, 0}, {0, 10, 240}, 12, 12, 12);
    b.cylinder({0, 10, 240}, {0, 10, 330}, 36, 0, 16);
    b.box({-150, 40, -170}, {150, 160, -140});
    return b.build(color);
}

RenderMesh arrowMesh(float length, const QColor& color)
{
    MeshBuilder b;
    const float head = std::min(length * 0.3f, 120.f);
    b.cylinder({0, 0, 0}, {0, 0, length - head}, length * 0.03f, length * 0.03f, 12);
    b.cylinder({0, 0, length - head}, {0, 0, length}, length * 0.09f, 0, 16);
    // A disc on the floor marks the spot.
    b.cylinder({0, 0, 0}, {0, 2, 0}, length * 0.25f, length * 0.25f, 24);
    return b.build(color);
}

RenderMesh placeholderBox(const Bounds& bounds, const QColor& color)
{
    RenderMesh mesh = MeshBuilder().box(bounds.min, bounds.max).build(color);
    mesh.placeholder = true;
    return mesh;
}

}  // namespace somod::view
