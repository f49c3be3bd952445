#pragma once

#include <QColor>
#include <QVector3D>
#include <vector>

#include "qt3dforward.h"
#include "rendermesh.h"
#include "shading.h"

namespace somod::view {

// A RenderMesh as a Qt3D geometry renderer (positions, normals, indices), owned by `parent`.
// One renderer may be a component of many entities.
Qt3DRender::QGeometryRenderer* makeRenderer(const RenderMesh& mesh, Qt3DCore::QNode* parent);

// Gives a renderer of makeRenderer the per-instance placements of the shaded effect
// (shading.h): `placements` holds one column-major 4x4 float matrix per instance; the
// renderer's instance count says how many of them are drawn.
void addInstancePlacements(Qt3DRender::QGeometryRenderer* renderer, Qt3DCore::QBuffer* placements);

// An entity that draws `mesh` once with the shaded effect (shading.h), coloured `color`, placed by
// its transform: the actors' pieces and the hands of direct interaction. `placement` holds the
// one identity placement the effect's instanced vertex shader reads.
struct ShadedEntity {
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DCore::QTransform* transform = nullptr;
    ShadedColor color;
};
ShadedEntity makeShadedEntity(const RenderMesh& mesh, Qt3DRender::QEffect* effect, Qt3DCore::QBuffer* placement,
                              const QColor& color, Qt3DCore::QEntity* parent, Qt3DRender::QParameter* extra = nullptr);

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
