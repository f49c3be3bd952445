#pragma once

#include <QColor>
#include <QVector3D>
#include <vector>

#include "rendermesh.h"

namespace Qt3DCore {
class QBuffer;
class QEntity;
class QNode;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
}

namespace somod::view {

// A RenderMesh as a Qt3D geometry renderer (positions, normals, indices), owned by `parent`.
// One renderer may be a component of many entities.
Qt3DRender::QGeometryRenderer* makeRenderer(const RenderMesh& mesh, Qt3DCore::QNode* parent);

// Gives a renderer of makeRenderer the per-instance placements of the shaded effect
// (shading.h): `placements` holds one column-major 4x4 float matrix per instance; the
// renderer's instance count says how many of them are drawn.
void addInstancePlacements(Qt3DRender::QGeometryRenderer* renderer, Qt3DCore::QBuffer* placements);

// Coloured line segments (pairs of points), unlit.
struct Lines {
    std::vector<QVector3D> points;  // two per segment
    std::vector<QColor> colors;     // one per point
    void add(const QVector3D& a, const QVector3D& b, const QColor& color);
};
Qt3DCore::QEntity* makeLinesEntity(const Lines& lines, Qt3DCore::QEntity* parent);

// The floor grid (a line every `step` mm out to `extent`) and the axes (x red, y green,
// z blue) at the origin.
Lines floorGrid(float extent, float step);
Lines axes(float length);

}  // namespace somod::view
