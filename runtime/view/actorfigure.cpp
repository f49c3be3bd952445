#include "actorfigure.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QParameter>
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

ActorFigure::ActorFigure(const runtime::SmartObjUser& user, Qt3DCore::QEntity* parent, const ActorShading& shading)
    : root_(new Qt3DCore::QEntity(parent)), displacement_(new Qt3DCore::QTransform(root_)), shading_(shading)
{
    root_->addComponent(displacement_);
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

void ActorFigure::addPiece(RenderMesh mesh)
{
    mesh.computeBounds();
    Piece piece;
    piece.mesh = std::make_shared<const RenderMesh>(std::move(mesh));
    const auto made = makeShadedEntity(*piece.mesh, shading_.effect, shading_.identityPlacement, piece.mesh->color, root_);
    piece.transform = made.transform;
    pieces_.push_back(piece);
}

namespace {

// `piece` appended to `into`, its vertices moving with joint slot `slot`.
void append(RenderMesh& into, const RenderMesh& piece, int slot)
{
    const auto base = std::uint32_t(into.vertexCount());
    into.positions.insert(into.positions.end(), piece.positions.begin(), piece.positions.end());
    into.normals.insert(into.normals.end(), piece.normals.begin(), piece.normals.end());
    into.joints.insert(into.joints.end(), piece.vertexCount(), float(slot));
    for (const auto index : piece.triangles)
        into.triangles.push_back(base + index);
}

}  // namespace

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
    RenderMesh body, skin;  // the pieces of each colour, drawn at once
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
            builder.smoothTube({}, to, radius, radius * 0.85f, hand ? 5 : 8);
            builder.smoothBall(to, radius * 0.85f, hand ? 2 : 4);
            any = true;
        }
        if (j == top)
            builder.smoothBall({0, -95, 0}, 105, 7);  // the head, under the top of the skull
        else if (!any && !hand)
            continue;
        if (j == 0)
            builder.smoothBall({}, 70, 5);  // the pelvis
        if (int(pieces_.size()) == maxSkinJoints)
            break;  // more pieces than the skinned effect moves: the rest are not drawn
        Piece piece;
        piece.mesh = std::make_shared<const RenderMesh>(builder.build(hand ? skinColor() : bodyColor()));
        piece.joint = j;
        append(hand ? skin : body, *piece.mesh, int(pieces_.size()));
        pieces_.push_back(piece);
    }
    jointFrames_ = QVariantList(qsizetype(pieces_.size()), QMatrix4x4());
    for (const auto& [mesh, color] : {std::pair{&body, bodyColor()}, std::pair{&skin, skinColor()}}) {
        mesh->computeBounds();
        // The joints' parameter goes in with the material: added to a material already in the scene,
        // Qt3D 6.4's parameter gathering crashed.
        jointParameters_.push_back(new Qt3DRender::QParameter(QStringLiteral("joints[0]"), jointFrames_));
        makeShadedEntity(*mesh, shading_.skinned, shading_.identityPlacement, color, root_, jointParameters_.back());
    }
}

void ActorFigure::buildKinematic()
{
    // Facing +z, feet at the origin: a column to the shoulders, a head, a nose ahead.
    MeshBuilder body;
    body.cylinder({0, 0, 0}, {0, 1450, 0}, 170, 150, 16);
    body.sphere({0, 1600, 0}, 110, 8);
    body.box({-25, 1560, 90}, {25, 1610, 150});
    addPiece(body.build(bodyColor()));
    for (int side = 0; side < 2; ++side) {
        MeshBuilder hand;
        hand.sphere({}, 45, 5);
        addPiece(hand.build(skinColor()));
    }
}

void ActorFigure::update(const runtime::SmartObjUser& user, const runtime::World& world)
{
    if (const auto* articulated = dynamic_cast<const runtime::ArticulatedActor*>(&user)) {
        std::vector<Eigen::Isometry3d> frames;
        articulated->skeleton().forward(articulated->pose().root, articulated->pose().angles, frames);
        for (std::size_t p = 0; p < pieces_.size(); ++p) {
            pieces_[p].world = toQtMatrix(frames[std::size_t(pieces_[p].joint)].matrix());
            jointFrames_[qsizetype(p)] = pieces_[p].world;
        }
        for (auto* parameter : jointParameters_)
            parameter->setValue(jointFrames_);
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
        if (piece.transform)
            piece.transform->setMatrix(piece.world);
}

void ActorFigure::setDisplacement(const QMatrix4x4& by)
{
    // The skinned pieces' joint frames are in the world, under their entity's model matrix: the
    // root's transform carries them along with the kinematic actor's pieces.
    displacement_->setMatrix(by);
}

Bounds ActorFigure::bounds() const
{
    Bounds b;
    for (const auto& piece : pieces_)
        b.add(piece.mesh->bounds.mapped(piece.world));
    return b;
}

}  // namespace somod::view
