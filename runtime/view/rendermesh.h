#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QVector3D>
#include <cstdint>
#include <memory>
#include <vector>

namespace somod::view {

// An axis-aligned box, in the coordinates of whatever it bounds.
struct Bounds {
    QVector3D min{0, 0, 0};
    QVector3D max{0, 0, 0};
    bool empty = true;

    void add(const QVector3D& p);
    void add(const Bounds& other);
    QVector3D center() const { return (min + max) * 0.5f; }
    QVector3D size() const { return max - min; }
    float radius() const { return empty ? 0.f : size().length() * 0.5f; }
    // The box around this one's eight corners through `transform` (empty stays empty).
    Bounds mapped(const QMatrix4x4& transform) const;
};

// Triangles ready for the GPU: three floats a position and a normal per vertex, three indices
// a triangle. One mesh is shared by every part (and every instance) that shows it.
struct RenderMesh {
    std::vector<float> positions;
    std::vector<float> normals;
    std::vector<std::uint32_t> triangles;
    std::vector<float> joints;  // empty, or per vertex the joint it moves with (a skinned effect's)
    QColor color{170, 170, 170};
    Bounds bounds;
    bool placeholder = false;  // the part's file could not be shown: a box stands in

    std::size_t vertexCount() const { return positions.size() / 3; }
    QVector3D vertex(std::size_t i) const { return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]}; }
    void computeBounds();
};

using SharedMesh = std::shared_ptr<const RenderMesh>;

// What one feature shows: a part file's meshes, each with its material, or one glyph.
struct Shape {
    std::vector<SharedMesh> meshes;
    Bounds bounds;
    bool placeholder = false;
};
using SharedShape = std::shared_ptr<const Shape>;

SharedShape makeShape(RenderMesh mesh);
SharedShape makeShape(std::vector<RenderMesh> meshes);

}  // namespace somod::view
