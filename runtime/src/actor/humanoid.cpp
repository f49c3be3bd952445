#include "somod/runtime/actor/humanoid.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace somod::runtime::actor {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr const char* anatomy = "typical adult range (tubeguy.s leaves it unlimited)";

const LimitEntry& limit(const char* dof)
{
    for (const LimitEntry& entry : referenceLimits())
        if (std::strcmp(entry.dof, dof) == 0)
            return entry;
    throw std::logic_error(std::string("no limit for ") + dof);
}

Dof dof(const char* name, const Eigen::Vector3d& axis)
{
    const LimitEntry& entry = limit(name);
    return Dof{axis, entry.lowerDeg * pi / 180, entry.upperDeg * pi / 180, name};
}

Joint joint(std::string name, int parent, const Eigen::Vector3d& offset, std::vector<Dof> dofs = {})
{
    return Joint{std::move(name), parent, offset, Eigen::Quaterniond::Identity(), std::move(dofs)};
}

}  // namespace

const std::vector<LimitEntry>& referenceLimits()
{
    // Degrees. Spine: per segment; four tilts give about 100 degrees of forward flexion.
    static const std::vector<LimitEntry> table{
        {"TILT", -10, 25, anatomy},
        {"ROLL", -10, 10, anatomy},
        {"TORSION", -15, 15, anatomy},
        {"CLAV_ABDUCT", -10, 30, anatomy},
        {"CLAV_ROTATE", -15, 15, anatomy},
        // tubeguy's arm swing ellipse is 110 degrees about the T-pose's forward axis (so -20 to
        // 200 degrees of abduction from hanging; capped at 180) and 150 about the vertical; the
        // sagittal flexion is not separable from it, so anatomical.
        {"SHOULDER_FLEXION", -50, 180, "typical adult range (tubeguy.s's swing ellipse does not separate it)"},
        {"SHOULDER_ABDUCT", -20, 180, "tubeguy.s LeftArm swing 110 about the T-pose, capped at 180"},
        {"SHOULDER_TWISTING", -90, 120, "tubeguy.s LeftArm twist -90..120"},
        {"ELBOW_FLEXION", 0, 160, "tubeguy.s LeftForeArm YRot -160..0 (sign of our axis)"},
        {"ELBOW_TWISTING", -45, 120, "tubeguy.s LeftForeArm ZRot -45..120"},
        {"WRIST_FLEXION", -50, 50, "tubeguy.s LeftHand swing ellipse, 50 about the palm's axis"},
        {"WRIST_PIVOT", -90, 90, "tubeguy.s LeftHand swing ellipse, 90 about the other axis"},
        {"HIP_FLEXION", -30, 120, "tubeguy.s LeftUpLeg swing 120 (extension capped at 30, anatomical)"},
        {"KNEE_FLEXION", 0, 160, "tubeguy.s LeftLeg YRot 0..160"},
        {"ANKLE_FLEXION", -60, 60, "tubeguy.s LeftFoot swing 60 about the lateral axis"},
        {"NECK_TILT", -40, 40, anatomy},
        {"NECK_TORSION", -70, 70, anatomy},
        {"HEAD_TILT", -30, 30, anatomy},
    };
    return table;
}

ReferenceHumanoid referenceHumanoid()
{
    // Heights after Winter's segment proportions for H = 1750 mm: hip joint 927, knee 499,
    // ankle 68, shoulder 1431, elbow 1102, wrist 849.
    using V = Eigen::Vector3d;
    const V x = V::UnitX(), y = V::UnitY(), z = V::UnitZ();
    ReferenceHumanoid h;
    Skeleton& s = h.skeleton;
    HumanoidRoles& r = h.roles;

    const int root = s.addJoint(joint("Root", -1, {0, 980, 0}));
    const int vl1 = s.addJoint(joint("VL1", root, {0, 20, 0}, {dof("TILT", x)}));
    const int vl2 = s.addJoint(joint("VL2", vl1, {0, 80, 0}, {dof("TILT", x), dof("ROLL", z)}));
    const int vl3 = s.addJoint(joint("VL3", vl2, {0, 80, 0}, {dof("TILT", x), dof("ROLL", z)}));
    const int vt4 = s.addJoint(joint("VT4", vl3, {0, 90, 0}, {dof("TILT", x), dof("ROLL", z), dof("TORSION", y)}));
    const int vt5 = s.addJoint(joint("VT5", vt4, {0, 90, 0}, {dof("ROLL", z), dof("TORSION", y)}));
    const int vc8 = s.addJoint(joint("VC8", vt5, {0, 110, 0}));
    const int neck = s.addJoint(joint("Neck", vc8, {0, 60, 0}, {dof("NECK_TILT", x), dof("NECK_TORSION", y)}));
    const int head = s.addJoint(joint("Head", neck, {0, 80, 0}, {dof("HEAD_TILT", x)}));
    s.addJoint(joint("HeadTop", head, {0, 160, 0}));
    r.spineBase = vl1;
    r.vt5 = vt5;
    r.vc8 = vc8;
    r.neck = neck;
    r.head = head;

    for (int side = 0; side < 2; ++side) {
        const double k = side == 0 ? 1.0 : -1.0;  // left is +x
        const std::string p = side == 0 ? "l_" : "r_";
        const auto i = static_cast<std::size_t>(side);
        r.clavicle[i] = s.addJoint(joint(p + "clavicle", vt5, {20 * k, 80, 50},
                                         {dof("CLAV_ABDUCT", k * z), dof("CLAV_ROTATE", -k * y)}));
        r.shoulder[i] = s.addJoint(joint(p + "shoulder", r.clavicle[i], {170 * k, 11, -50},
                                         {dof("SHOULDER_FLEXION", -x), dof("SHOULDER_ABDUCT", k * z),
                                          dof("SHOULDER_TWISTING", -k * y)}));
        r.elbow[i] = s.addJoint(joint(p + "elbow", r.shoulder[i], {0, -329, 0},
                                      {dof("ELBOW_FLEXION", -x), dof("ELBOW_TWISTING", -k * y)}));
        r.wrist[i] = s.addJoint(joint(p + "wrist", r.elbow[i], {0, -253, 0},
                                      {dof("WRIST_FLEXION", -k * z), dof("WRIST_PIVOT", -x)}));
        r.hand[i] = HumanoidRoles::handAtRest();
    }
    for (int side = 0; side < 2; ++side) {
        const double k = side == 0 ? 1.0 : -1.0;
        const std::string p = side == 0 ? "l_" : "r_";
        const auto i = static_cast<std::size_t>(side);
        r.hip[i] = s.addJoint(joint(p + "hip", root, {90 * k, -53, 0}, {dof("HIP_FLEXION", -x)}));
        r.knee[i] = s.addJoint(joint(p + "knee", r.hip[i], {0, -428, 0}, {dof("KNEE_FLEXION", x)}));
        r.ankle[i] = s.addJoint(joint(p + "ankle", r.knee[i], {0, -431, 0}, {dof("ANKLE_FLEXION", -x)}));
        s.addJoint(joint(p + "toe", r.ankle[i], {0, -58, 150}));
    }
    return h;
}

}  // namespace somod::runtime::actor
