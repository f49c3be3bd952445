#pragma once

// The actor's body built from a BVH clip and its joint-role mapping (mapping.h): the
// Skeleton the IK works on (scaled to the mapping's height, standing with the arms hanging at
// rest, with fingers), its HumanoidRoles, and the conversion of the clip's frames into poses
// of that skeleton (docs/actor.md).

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/formats/bvh.h"
#include "somod/runtime/actor/mapping.h"
#include "somod/runtime/actor/skeleton.h"

namespace somod::runtime::actor {

struct ActorBody {
    Skeleton skeleton;
    HumanoidRoles roles;
    double scale = 1;       // millimetres per BVH unit
    double hipHeight = 0;   // the root joint above the ground, standing at rest (mm)
    std::vector<int> clipJoint;  // per skeleton joint: the clip's joint it plays, or -1
    // Per side: the finger DOFs, and their names without the side (the hand shapes' names).
    std::array<std::vector<int>, 2> fingerDofs;
    std::vector<std::string> fingerDofNames;  // aligned with fingerDofs[side]

    // The standing pose at a placement on the ground (the feet at its origin).
    Pose standing(const Eigen::Isometry3d& placement) const;
    // The angles of clip frame `frame`, and the root's transform in the clip's space
    // (millimetres, the clip's ground not removed).
    void clipPose(const bvh::Clip& clip, std::size_t frame, Eigen::Isometry3d& root, Eigen::VectorXd& angles) const;
    // The height from the lowest joint to the top of the head, standing at rest (mm).
    double height() const;
    // The finger DOF of `side` named `name` (a hand shape's), or -1.
    int fingerDof(int side, std::string_view name) const;

    int top = -1;  // the joint at the top of the head
    std::array<int, 2> toes{-1, -1};  // the joints a standing foot rests on (the walk keeps them planted)
};

// Builds the body; every mistake of the mapping against the clip is reported (in the
// mapping's file, at the place that names the joint).
std::optional<ActorBody> buildBody(const bvh::Clip& clip, const ActorMapping& mapping, DiagnosticSink& sink);

// A mapping with its clip and body, loaded once and shared by the actors that use it.
struct ActorModel {
    ActorMapping mapping;
    bvh::Clip clip;
    ActorBody body;
};

// Reads the mapping file, its BVH and builds the body; null with diagnostics on failure.
std::shared_ptr<const ActorModel> loadActorModel(const std::filesystem::path& mappingFile,
                                                 std::vector<Diagnostic>& diagnostics);

// Splits `rotation` into angles about the principal `axes` (each +-x, +-y or +-z, distinct),
// first axis outermost: rotation = R(axes[0], a0) * R(axes[1], a1) * ... With fewer than three
// axes the part about the others is dropped.
std::vector<double> splitRotation(const Eigen::Quaterniond& rotation, const std::vector<Eigen::Vector3d>& axes);

}  // namespace somod::runtime::actor
