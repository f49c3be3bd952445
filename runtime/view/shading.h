#pragma once

#include <QColor>

#include "qt3dforward.h"

namespace somod::view {

// The one effect every part, position and hand is drawn with: Qt3D's Phong model (the same
// formula, the scene's own directional lights) computed per vertex and interpolated
// (Gouraud), so that a pixel costs next to nothing: QPhongMaterial's per-pixel loop over
// eight lights made most of a frame under software OpenGL. Faces are flat and the lights
// directional, so only the small highlights differ from per-pixel lighting. Each entity's
// material gives its colours as the parameters `kd` and `ka`. The vertex shader also takes
// a per-instance placement (the attributes `placementColumn0` to `3`,
// instancePlacementAttributes): a renderer drawn with an instance count draws one copy of
// its entity at each placement.
//
// `skinned`: the vertex shader also moves each vertex by one of the `joints` (a uniform array
// of up to maxSkinJoints matrices, set per entity), picked by the vertex attribute
// `vertexJoint` (RenderMesh::joints): rigid pieces of an actor, all drawn at once.
Qt3DRender::QEffect* makeShadedEffect(float shininess, const QColor& specular, Qt3DCore::QNode* parent,
                                      bool skinned = false);
inline constexpr int maxSkinJoints = 128;

// The colours of one entity drawn with the shaded effect: its material's two parameters.
struct ShadedColor {
    Qt3DRender::QParameter* diffuse = nullptr;
    Qt3DRender::QParameter* ambient = nullptr;
    // The diffuse colour, and a third of it as the ambient one.
    void set(const QColor& color) const;
    QColor color() const;
};
// Gives `entity` a material of its own on `effect` (materials shared between entities left all
// but the first entity undrawn with Qt 6.4's OpenGL renderer), coloured `color`, with `extra`
// among its parameters if given (a parameter added to a material already in the scene crashed
// Qt3D 6.4's parameter gathering: they all go in before the material does).
ShadedColor addShadedMaterial(Qt3DCore::QEntity* entity, Qt3DRender::QEffect* effect, const QColor& color,
                              Qt3DRender::QParameter* extra = nullptr);

// The names of the four columns of the per-instance placement matrix.
inline constexpr const char* instancePlacementAttributes[4] = {"placementColumn0", "placementColumn1",
                                                               "placementColumn2", "placementColumn3"};

}  // namespace somod::view
