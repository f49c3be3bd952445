#include "actorfigure.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <QtMath>
#include <algorithm>

#include "qt3dmeshes.h"
#include "shapes.h"
#include "viewmath.h"
#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/directuser.h"
#include "somod/runtime/kinematicactor.h"

namespace somod::view {
namespace {

// Where piece `j` of a kinematic actor is: its body, then its two hands.
enum KinematicPiece { Body = 0, LeftHand = 1, RightHand = 2 };

QVector3D toQt(const Eigen::Vector3d& v)
{
    return {float(v.x()), float(v.y()), float(v.z())};
}

// A capsule's radius for a bone of `length` mm: limbs and trunk about a sixth of their length,
// fingers a few millimetres.
float boneRadius(double length, bool hand)
{
    return hand ? std::clamp(float(length) * 0.22f, 4.f, 11.f) : std::clamp(float(length) * 0.16f, 18.f, 60.f);
}

}  // namespace

ActorFigure::ActorFigure(const runtime::SmartObjUser& user, Qt3DCore::QEntity* parent, Qt3DRender::QEffect* effect,
                         Qt3DCore::QBuffer* identityPlacement)
    : root_(new Qt3DCore::QEntity(parent)), effect_(effect), identityPlacement_(identityPlacement)
{
    if (const auto* articulated = dynamic_cast<const runtime::ArticulatedActor*>(&user))
        buildSkeleton(*articulated);
    else if (!dynamic_cast<const runtime::DirectUser*>(&user))
        buildKinematic();
    // A direct user is a real person: only its hand is drawn (handclues.h).
}

ActorFigure::~ActorFigure()
{
    delete root_;
}

void ActorFigure::addPiece(RenderMesh mesh, int joint)
{
    mesh.computeBounds();
    Piece piece;
    piece.mesh = std::make_shared<const RenderMesh>(std::move(mesh));
    piece.joint = joint;
    const auto made = makeShadedEntity(*piece.mesh, effect_, identityPlacement_, piece.mesh->color, root_);
    piece.entity = made.entity;
    piece.transform = made.transform;
    pieces_.push_back(piece);
}

void ActorFigure::buildSkeleton(const runtime::ArticulatedActor& actor)
{
    const auto& skeleton = actor.skeleton();
    const auto& roles = actor.kit().model->body.roles;
    const int top = actor.kit().model->body.top;
    // A joint is the hand's from either wrist down.
    const auto inHand = [&](int joint) {
        for (const int wrist : roles.wrist)
            if (wrist >= 0 && joint != wrist && skeleton.isAncestor(wrist, joint))
                return true;
        return false;
    };
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        MeshBuilder builder;
        const bool hand = inHand(j) || std::find(roles.wrist.begin(), roles.wrist.end(), j) != roles.wrist.end();
        bool any = false;
        for (int child = j + 1; child < skeleton.jointCount(); ++child) {
            if (skeleton.joint(child).parent != j)
                continue;
            const Eigen::Vector3d offset = skeleton.joint(child).offset;
            const double length = offset.norm();
            if (length < 1)
                continue;
            const float radius = boneRadius(length, hand);
            const QVector3D to = toQt(offset);
            builder.cylinder({}, to, radius, radius * 0.85f, hand ? 6 : 10);
            builder.sphere(to, radius * 0.85f, hand ? 3 : 5);
            any = true;
        }
        if (j == top)
            builder.sphere({0, -95, 0}, 105, 8);  // the head, under the top of the skull
        else if (!any && !hand)
            continue;
        if (j == 0)
            builder.sphere({}, 70, 6);  // the pelvis
        addPiece(builder.build(hand ? skinColor() : bodyColor()), j);
    }
}

void ActorFigure::buildKinematic()
{
    // Facing +z, feet at the origin: a column to the shoulders, a head, a nose ahead.
    MeshBuilder body;
    body.cylinder({0, 0, 0}, {0, 1450, 0}, 170, 150, 16);
    body.sphere({0, 1600, 0}, 110, 8);
    body.box({-25, 1560, 90}, {25, 1610, 150});
    addPiece(body.build(bodyColor()), -1);
    for (int side = 0; side < 2; ++side) {
        MeshBuilder hand;
        hand.sphere({}, 45, 5);
        addPiece(hand.build(skinColor()), -1);
    }
}

void ActorFigure::update(const runtime::SmartObjUser& user, const runtime::World& world)
{
    if (const auto* articulated = dynamic_cast<const runtime::ArticulatedActor*>(&user)) {
        std::vector<Eigen::Isometry3d> frames;
        articulated->skeleton().forward(articulated->pose().root, articulated->pose().angles, frames);
        for (auto& piece : pieces_)
            piece.world = toQtMatrix(frames[std::size_t(piece.joint)].matrix());
        const int top = articulated->kit().model->body.top;
        head_ = toQt(frames[std::size_t(top >= 0 ? top : 0)].translation());
    } else if (!pieces_.empty()) {
        QMatrix4x4 body;
        body.translate(toQt(user.position()));
        body.rotate(float(qRadiansToDegrees(user.yaw())), 0, 1, 0);
        pieces_[Body].world = body;
        head_ = body.map(QVector3D(0, 1710, 0));
        if (const auto* kinematic = dynamic_cast<const runtime::KinematicActor*>(&user)) {
            for (const auto& [piece, hand] : {std::pair{LeftHand, Hand::Left}, std::pair{RightHand, Hand::Right}}) {
                QMatrix4x4 at;
                at.translate(toQt(kinematic->hand(hand, world)));
                pieces_[piece].world = at;
            }
        }
    }
    if (pieces_.empty())  // a direct user: a person's eyes, about
        head_ = toQt(user.position()) + QVector3D(0, 1650, 0);
    for (auto& piece : pieces_)
        piece.transform->setMatrix(piece.world);
}

Bounds ActorFigure::bounds() const
{
    Bounds b;
    for (const auto& piece : pieces_)
        b.add(piece.mesh->bounds.mapped(piece.world));
    return b;
}

}  // namespace somod::view
