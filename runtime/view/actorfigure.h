#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QVariantList>
#include <memory>
#include <vector>

#include "qt3dforward.h"
#include "rendermesh.h"
#include "shading.h"

namespace somod::runtime {
class ArticulatedActor;
class KinematicActor;
class SmartObjUser;
class World;
}  // namespace somod::runtime

namespace somod::view {

// What the actors are drawn with: the shaded effect, its skinned variant, and the one
// identity placement both read (shading.h).
struct ActorShading {
    Qt3DRender::QEffect* effect = nullptr;
    Qt3DRender::QEffect* skinned = nullptr;
    Qt3DCore::QBuffer* identityPlacement = nullptr;
};

// One actor of a simulation drawn from the runtime's state (docs/view.md, "Drawing a
// simulation"). The articulated actor is its skeleton: for each joint a piece in that joint's
// world frame, a capsule from it to each child joint (the offset is fixed in the parent's frame,
// so the pieces are built once and only their frames change), thick for the trunk and the limbs,
// thin for the fingers, skin-coloured from the wrists on; the head a ball. The pieces of one
// colour are one mesh drawn with the skinned effect, each vertex moving with its piece's joint
// (two draws an actor, not one a piece: what an actor costs is its pieces' count). The kinematic
// actor, which has no skeleton, is a column of its height with a head, a nose where it
// faces, and its two hands where the runtime puts them. A direct user, a real person, has no figure.
class ActorFigure {
public:
    ActorFigure(const runtime::SmartObjUser& user, Qt3DCore::QEntity* parent, const ActorShading& shading);
    ~ActorFigure();
    ActorFigure(const ActorFigure&) = delete;
    ActorFigure& operator=(const ActorFigure&) = delete;

    // Moves the pieces to where the user is now.
    void update(const runtime::SmartObjUser& user, const runtime::World& world);
    // Where each piece is drawn now, and what it shows (tests and picking read them).
    struct Piece {
        Qt3DCore::QTransform* transform = nullptr;  // the kinematic actor's: an entity a piece
        SharedMesh mesh;
        QMatrix4x4 world;
        int joint = -1;  // the skeleton joint whose frame it is in; -1 for the kinematic actor's
    };
    const std::vector<Piece>& pieces() const { return pieces_; }
    // The box around every piece as drawn now (world).
    Bounds bounds() const;
    // The head's top, to follow or frame the actor.
    QVector3D head() const { return head_; }
    // The whole figure drawn displaced by `by` (world) from where update() puts it, until set
    // back to the identity: an actor the designer drags, before the simulation is played with it
    // there. pieces(), bounds() and head() stay where the runtime has the actor.
    void setDisplacement(const QMatrix4x4& by);

    static QColor bodyColor() { return {70, 110, 170}; }
    static QColor skinColor() { return {225, 175, 140}; }

private:
    void addPiece(RenderMesh mesh);
    void buildSkeleton(const runtime::ArticulatedActor& actor);
    void buildKinematic();

    Qt3DCore::QEntity* root_;
    Qt3DCore::QTransform* displacement_;  // the root's, over every piece
    ActorShading shading_;
    std::vector<Piece> pieces_;
    // The articulated actor's pieces' frames, as the skinned meshes' `joints` uniform (a piece
    // is its index there), for each of the two meshes.
    std::vector<Qt3DRender::QParameter*> jointParameters_;
    QVariantList jointFrames_;
    QVector3D head_;
};

}  // namespace somod::view
