#pragma once

#include <QColor>
#include <QMatrix4x4>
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

// One actor of a simulation drawn from the runtime's state (docs/view.md, "Actors"). The
// articulated actor is its skeleton: for each joint a piece in that joint's world frame, a
// capsule from it to each child joint (the offset is fixed in the parent's frame, so the
// pieces are built once and only their frames change), thick for the trunk and the limbs,
// thin for the fingers, skin-coloured from the wrists on; the head a ball. The kinematic
// actor, which has no skeleton, is a column of its height with a head, a nose where it
// faces, and its two hands where the runtime puts them. A direct user, a real person, has no figure.
class ActorFigure {
public:
    ActorFigure(const runtime::SmartObjUser& user, Qt3DCore::QEntity* parent, Qt3DRender::QEffect* effect,
                Qt3DCore::QBuffer* identityPlacement);
    ~ActorFigure();
    ActorFigure(const ActorFigure&) = delete;
    ActorFigure& operator=(const ActorFigure&) = delete;

    // Moves the pieces to where the user is now.
    void update(const runtime::SmartObjUser& user, const runtime::World& world);
    // Where each piece is drawn now, and what it shows (tests and picking read them).
    struct Piece {
        Qt3DCore::QEntity* entity = nullptr;
        Qt3DCore::QTransform* transform = nullptr;
        SharedMesh mesh;
        QMatrix4x4 world;
        int joint = -1;  // the skeleton joint whose frame it is in; -1 for the kinematic actor's
    };
    const std::vector<Piece>& pieces() const { return pieces_; }
    // The box around every piece as drawn now (world).
    Bounds bounds() const;
    // The head's top, to follow or frame the actor.
    QVector3D head() const { return head_; }

    static QColor bodyColor() { return {70, 110, 170}; }
    static QColor skinColor() { return {225, 175, 140}; }

private:
    void addPiece(RenderMesh mesh, int joint);
    void buildSkeleton(const runtime::ArticulatedActor& actor);
    void buildKinematic();

    Qt3DCore::QEntity* root_;
    Qt3DRender::QEffect* effect_;
    Qt3DCore::QBuffer* identityPlacement_;
    std::vector<Piece> pieces_;
    std::vector<QMatrix4x4> joints_;  // scratch: the joints' world frames
    QVector3D head_;
};

}  // namespace somod::view
