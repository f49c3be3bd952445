#include "rendermesh.h"

#include <algorithm>

namespace somod::view {

void Bounds::add(const QVector3D& p)
{
    if (empty) {
        min = max = p;
        empty = false;
        return;
    }
    min = {std::min(min.x(), p.x()), std::min(min.y(), p.y()), std::min(min.z(), p.z())};
    max = {std::max(max.x(), p.x()), std::max(max.y(), p.y()), std::max(max.z(), p.z())};
}

void Bounds::add(const Bounds& other)
{
    if (other.empty)
        return;
    add(other.min);
    add(other.max);
}

void RenderMesh::computeBounds()
{
    bounds = {};
    for (std::size_t i = 0; i < vertexCount(); ++i)
        bounds.add(vertex(i));
}

SharedShape makeShape(RenderMesh mesh)
{
    std::vector<RenderMesh> meshes;
    meshes.push_back(std::move(mesh));
    return makeShape(std::move(meshes));
}

SharedShape makeShape(std::vector<RenderMesh> meshes)
{
    auto shape = std::make_shared<Shape>();
    for (auto& mesh : meshes) {
        shape->bounds.add(mesh.bounds);
        shape->placeholder = shape->placeholder || mesh.placeholder;
        shape->meshes.push_back(std::make_shared<const RenderMesh>(std::move(mesh)));
    }
    return shape;
}

Bounds Bounds::mapped(const QMatrix4x4& transform) const
{
    Bounds b;
    for (int c = 0; !empty && c < 8; ++c)
        b.add(transform.map(QVector3D(c & 1 ? max.x() : min.x(), c & 2 ? max.y() : min.y(), c & 4 ? max.z() : min.z())));
    return b;
}

}  // namespace somod::view
