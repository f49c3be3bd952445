#include "qt3dmeshes.h"

#include "shading.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QPerVertexColorMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <cstring>

namespace somod::view {
namespace {

template <typename T>
QByteArray bytesOf(const std::vector<T>& values)
{
    QByteArray bytes(qsizetype(values.size() * sizeof(T)), Qt::Uninitialized);
    if (!values.empty())
        std::memcpy(bytes.data(), values.data(), values.size() * sizeof(T));
    return bytes;
}

Qt3DCore::QAttribute* vertexAttribute(Qt3DCore::QGeometry* geometry, const QString& name, const QByteArray& data,
                                      uint count, uint size = 3)
{
    auto* buffer = new Qt3DCore::QBuffer(geometry);
    buffer->setData(data);
    auto* attribute = new Qt3DCore::QAttribute(geometry);
    attribute->setName(name);
    attribute->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    attribute->setVertexBaseType(Qt3DCore::QAttribute::Float);
    attribute->setVertexSize(size);
    attribute->setBuffer(buffer);
    attribute->setByteStride(size * sizeof(float));
    attribute->setCount(count);
    geometry->addAttribute(attribute);
    return attribute;
}

}  // namespace

Qt3DRender::QGeometryRenderer* makeRenderer(const RenderMesh& mesh, Qt3DCore::QNode* parent)
{
    auto* renderer = new Qt3DRender::QGeometryRenderer(parent);
    auto* geometry = new Qt3DCore::QGeometry(renderer);
    const auto count = uint(mesh.vertexCount());
    auto* positions =
        vertexAttribute(geometry, Qt3DCore::QAttribute::defaultPositionAttributeName(), bytesOf(mesh.positions), count);
    vertexAttribute(geometry, Qt3DCore::QAttribute::defaultNormalAttributeName(), bytesOf(mesh.normals), count);
    if (!mesh.joints.empty())
        vertexAttribute(geometry, QStringLiteral("vertexJoint"), bytesOf(mesh.joints), count, 1);
    auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
    indexBuffer->setData(bytesOf(mesh.triangles));
    auto* indices = new Qt3DCore::QAttribute(geometry);
    indices->setAttributeType(Qt3DCore::QAttribute::IndexAttribute);
    indices->setVertexBaseType(Qt3DCore::QAttribute::UnsignedInt);
    indices->setBuffer(indexBuffer);
    indices->setCount(uint(mesh.triangles.size()));
    geometry->addAttribute(indices);
    geometry->setBoundingVolumePositionAttribute(positions);
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    return renderer;
}

void addInstancePlacements(Qt3DRender::QGeometryRenderer* renderer, Qt3DCore::QBuffer* placements)
{
    auto* geometry = renderer->geometry();
    for (int column = 0; column < 4; ++column) {
        auto* attribute = new Qt3DCore::QAttribute(geometry);
        attribute->setName(QString::fromLatin1(instancePlacementAttributes[column]));
        attribute->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
        attribute->setVertexBaseType(Qt3DCore::QAttribute::Float);
        attribute->setVertexSize(4);
        attribute->setBuffer(placements);
        attribute->setByteStride(16 * sizeof(float));
        attribute->setByteOffset(uint(column) * 4 * uint(sizeof(float)));
        attribute->setDivisor(1);
        geometry->addAttribute(attribute);
    }
}

void Lines::add(const QVector3D& a, const QVector3D& b, const QColor& color)
{
    points.insert(points.end(), {a, b});
    colors.insert(colors.end(), {color, color});
}

Qt3DCore::QEntity* makeLinesEntity(const Lines& lines, Qt3DCore::QEntity* parent)
{
    auto* entity = new Qt3DCore::QEntity(parent);
    auto* renderer = new Qt3DRender::QGeometryRenderer(entity);
    auto* geometry = new Qt3DCore::QGeometry(renderer);
    std::vector<float> positions, colors;
    for (const auto& p : lines.points)
        positions.insert(positions.end(), {p.x(), p.y(), p.z()});
    for (const auto& c : lines.colors)
        colors.insert(colors.end(), {float(c.redF()), float(c.greenF()), float(c.blueF())});
    const auto count = uint(lines.points.size());
    auto* position =
        vertexAttribute(geometry, Qt3DCore::QAttribute::defaultPositionAttributeName(), bytesOf(positions), count);
    vertexAttribute(geometry, Qt3DCore::QAttribute::defaultColorAttributeName(), bytesOf(colors), count);
    geometry->setBoundingVolumePositionAttribute(position);
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    entity->addComponent(renderer);
    entity->addComponent(new Qt3DExtras::QPerVertexColorMaterial(entity));
    return entity;
}

Lines floorGrid(float extent, float step)
{
    Lines lines;
    const int count = int(extent / step);
    for (int i = -count; i <= count; ++i) {
        const float at = float(i) * step;
        const QColor color = i % 10 == 0 ? QColor(170, 172, 182) : QColor(212, 214, 220);
        if (i == 0)
            continue;  // the axes draw these two
        lines.add({at, 0, -extent}, {at, 0, extent}, color);
        lines.add({-extent, 0, at}, {extent, 0, at}, color);
    }
    lines.add({-extent, 0, 0}, {0, 0, 0}, QColor(170, 172, 182));
    lines.add({0, 0, -extent}, {0, 0, 0}, QColor(170, 172, 182));
    return lines;
}

Lines axes(float length)
{
    Lines lines;
    lines.add({0, 0, 0}, {length, 0, 0}, QColor(220, 40, 40));
    lines.add({0, 0, 0}, {0, length, 0}, QColor(40, 170, 40));
    lines.add({0, 0, 0}, {0, 0, length}, QColor(40, 80, 230));
    return lines;
}

ShadedEntity makeShadedEntity(const RenderMesh& mesh, Qt3DRender::QEffect* effect, Qt3DCore::QBuffer* placement,
                              const QColor& color, Qt3DCore::QEntity* parent, Qt3DRender::QParameter* extra)
{
    ShadedEntity made;
    made.entity = new Qt3DCore::QEntity(parent);
    made.transform = new Qt3DCore::QTransform(made.entity);
    made.entity->addComponent(made.transform);
    auto* renderer = makeRenderer(mesh, made.entity);
    addInstancePlacements(renderer, placement);
    renderer->setInstanceCount(1);
    made.entity->addComponent(renderer);
    made.color = addShadedMaterial(made.entity, effect, color, extra);
    return made;
}

}  // namespace somod::view
