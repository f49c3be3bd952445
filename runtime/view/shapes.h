#pragma once

#include <QMatrix4x4>
#include <string>

#include "rendermesh.h"

namespace somod::view {

// Procedural meshes of the view's glyphs: boxes, arrows, hands, handles. Millimetres, y up.
class MeshBuilder {
public:
    // A box between two corners, each face with its own normals, through `transform`.
    MeshBuilder& box(const QVector3D& min, const QVector3D& max, const QMatrix4x4& transform = {});
    // A cylinder of `radius` from `from` to `to` with `sides` faces (a cone when `toRadius` is 0).
    MeshBuilder& cylinder(const QVector3D& from, const QVector3D& to, float radius, float toRadius, int sides = 12);
    // A sphere of `radius` about `center`, `rings` bands from pole to pole (a joint of an actor).
    MeshBuilder& sphere(const QVector3D& center, float radius, int rings = 6);
    // Smooth, with shared vertices (a third to a tenth of the vertices of the faceted ones, which
    // is what a software vertex shader pays for): an open tube of `sides` from `from` (radius
    // `radius`) to `to` (`toRadius`), and a ball of `rings` bands. An actor's capsules.
    MeshBuilder& smoothTube(const QVector3D& from, const QVector3D& to, float radius, float toRadius, int sides = 8);
    MeshBuilder& smoothBall(const QVector3D& center, float radius, int rings = 4);
    // A flat ring in the plane through `center` normal to `axis`.
    MeshBuilder& torus(const QVector3D& center, const QVector3D& axis, float radius, float tube, int segments = 48);
    RenderMesh build(const QColor& color) const;

private:
    std::uint32_t vertex(const QVector3D& position, const QVector3D& normal);
    void triangle(const QVector3D& a, const QVector3D& b, const QVector3D& c, const QVector3D& normal);
    RenderMesh mesh_;
};

// The three hand shapes the view knows; a gesture's hand-shape name picks one (handShapeOf).
enum class HandShape { Flat, Point, Grasp };
HandShape handShapeOf(const std::string& name);

// A hand in its own frame: fingers along +x, back of the hand +y, thumb on the +z side
// (-z for a right hand), the place where the fingers close at the origin and the wrist
// 120 mm behind it along -x. About 190 mm long.
RenderMesh handMesh(HandShape shape, bool rightHand, const QColor& color);
// Where a Sit gesture puts the pelvis, in the seat's frame (x left, y up, z forward, the
// origin where the pelvis goes): a cushion the width of the hips under the origin, the thighs'
// direction as an arrow along +z, and a backrest bar behind.
RenderMesh seatMesh(const QColor& color);
// An arrow of `length` along +z from the origin (a position's direction).
RenderMesh arrowMesh(float length, const QColor& color);
// A placeholder box for a part whose geometry cannot be shown.
RenderMesh placeholderBox(const Bounds& bounds, const QColor& color);

}  // namespace somod::view
