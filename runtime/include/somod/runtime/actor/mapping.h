#pragma once

// The joint-role mapping of an actor (docs/actor.md): one data file that says how a BVH
// skeleton becomes the actor's Skeleton: which BVH joints play the thesis' roles (appendix
// 10.5.2), each joint's DOFs (names, axes, limits) and the rotation that makes it stand
// with the arms hanging, the joints the BVH lacks (fingers, the top of the head), and the
// height the actor is scaled to. Another skeleton is plugged in by writing another mapping.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "somod/common/diagnostic.h"

namespace somod::runtime::actor {

struct MappedDof {
    std::string name;  // the thesis' name where it has one (SHOULDER_FLEXION); both sides share it
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // +-x, +-y or +-z of the joint's frame
    double lower = -3.14159265358979;
    double upper = 3.14159265358979;
    SourceLocation location;
};

// A joint of the BVH: its DOFs, and the rotation (a rotation vector, radians, in its parent's
// frame) from the BVH's rest posture to the actor's standing one.
struct MappedJoint {
    std::string name;
    Eigen::Vector3d rest = Eigen::Vector3d::Zero();
    std::vector<MappedDof> dofs;
    SourceLocation location;
};

// A joint the BVH does not have, hung under `parent` at `offset` (the BVH's units, in the
// parent's frame at the BVH's rest posture).
struct ExtraJoint {
    std::string name;
    std::string parent;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<MappedDof> dofs;
    SourceLocation location;
};

struct ActorMapping {
    std::filesystem::path file;
    std::string name;
    std::string description;
    std::filesystem::path bvh;   // relative to the mapping's folder
    double heightMm = 1750;      // from the lowest joint to `top`, standing
    std::string top;             // the joint at the top of the head
    std::vector<MappedJoint> joints;
    std::vector<ExtraJoint> extras;
    // Fingers, modeled on the left hand: `parent` is another finger joint or empty for the
    // wrist; names are prefixed with the side's prefix. The right hand gets their mirror
    // image (x negated in the wrist's frame; axes mirrored so that an angle means the same
    // movement on both hands).
    std::vector<ExtraJoint> fingers;
    std::array<std::string, 2> fingerPrefix{"Left", "Right"};
    // The hand frame of the gestures (HumanoidRoles::hand) in the wrist's frame: towards the
    // fingers and towards the thumb; by side.
    std::array<Eigen::Vector3d, 2> handFingers{Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX()};
    std::array<Eigen::Vector3d, 2> handThumb{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};

    // Roles: joint names, empty where the skeleton has none. [0] left, [1] right.
    std::string spineBase, vt5, vc8, neck, head;
    std::array<std::string, 2> clavicle, shoulder, elbow, wrist, hip, knee, ankle, toe;

    // Where each role's joint name and the top's name are written ("wrist" holds the left's).
    std::map<std::string, SourceLocation, std::less<>> roleLocations;
    SourceLocation topLocation;

    const MappedJoint* joint(std::string_view jointName) const;
};

// Reads a mapping; every mistake is reported at its line and column.
std::optional<ActorMapping> readMapping(const std::filesystem::path& file, DiagnosticSink& sink);
// The same for bytes already read (`file` names them and is where the BVH is looked for).
std::optional<ActorMapping> parseMapping(std::string_view bytes, const std::filesystem::path& file, DiagnosticSink& sink);

// The mirror image of a finger DOF's axis (x negated): the same angle moves the other hand
// in the mirrored way.
Eigen::Vector3d mirroredAxis(const Eigen::Vector3d& axis);

}  // namespace somod::runtime::actor
