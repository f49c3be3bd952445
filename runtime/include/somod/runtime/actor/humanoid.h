#pragma once

// The reference humanoid: the joints of thesis appendix 10.5.2, 1.75 m tall, standing at the
// origin of its placement facing +z (x to its left, y up), arms hanging with the thumbs
// forward. The IK tests and bench_ik use it; the test actor of `sotool play` is the BVH
// skeleton the actor helper builds, with its own roles.

#include <string>
#include <vector>

#include "somod/runtime/actor/skeleton.h"

namespace somod::runtime::actor {

// One joint limit adopted for the reference humanoid: a DOF name (both sides share it), its
// range in degrees and where the range comes from.
struct LimitEntry {
    const char* dof;
    double lowerDeg;
    double upperDeg;
    const char* source;
};

// The table of limits (docs/ik.md explains each line). tubeguy.s (SIG toolkit) gives the arm,
// forearm, hand, thigh, leg and foot ranges; its spine and clavicles are unlimited, so those
// are typical anatomical ranges.
const std::vector<LimitEntry>& referenceLimits();

struct ReferenceHumanoid {
    Skeleton skeleton;
    HumanoidRoles roles;
};

// Joint names: Root (pelvis; legs and column hang from it), VL1, VL2, VL3, VT4, VT5, VC8,
// Neck, Head, HeadTop; l_/r_clavicle, shoulder, elbow, wrist; l_/r_hip, knee, ankle, toe.
// 19 DOFs from VL1 to a wrist (spine 10, clavicle 2, shoulder 3, elbow 2, wrist 2), 3 per leg,
// 3 for the neck and head.
ReferenceHumanoid referenceHumanoid();

}  // namespace somod::runtime::actor
