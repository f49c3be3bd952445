#include "somod/runtime/actor/bvhskeleton.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace somod::runtime::actor {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

Eigen::Quaterniond fromRotationVector(const Eigen::Vector3d& v)
{
    const double angle = v.norm();
    return angle == 0 ? Eigen::Quaterniond::Identity() : Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

int axisIndex(const Eigen::Vector3d& axis)
{
    int best = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(axis[i]) > std::fabs(axis[best]))
            best = i;
    return best;
}

std::vector<Dof> toDofs(const std::vector<MappedDof>& mapped, bool mirror)
{
    std::vector<Dof> dofs;
    for (const auto& m : mapped)
        dofs.push_back(Dof{mirror ? mirroredAxis(m.axis) : m.axis, m.lower, m.upper, m.name});
    return dofs;
}

}  // namespace

std::vector<double> splitRotation(const Eigen::Quaterniond& rotation, const std::vector<Eigen::Vector3d>& axes)
{
    // Complete the order to three distinct principal axes i, j, k: R = Ri(a) Rj(b) Rk(c).
    std::array<int, 3> order{};
    std::array<double, 3> sign{1, 1, 1};
    std::array<bool, 3> used{};
    std::size_t n = 0;
    for (const auto& axis : axes) {
        const int i = axisIndex(axis);
        if (n == 3 || used[at(i)])
            throw std::invalid_argument("splitRotation: the axes must be distinct principal axes");
        used[at(i)] = true;
        sign[n] = axis[i] < 0 ? -1 : 1;
        order[n++] = i;
    }
    for (int i = 0; i < 3 && n < 3; ++i)
        if (!used[at(i)])
            order[n++] = i;
    const int i = order[0], j = order[1], k = order[2];
    const double parity = ((j - i + 3) % 3 == 1) ? 1 : -1;  // an even permutation of x, y, z
    const Eigen::Matrix3d r = rotation.normalized().toRotationMatrix();
    const double b = std::asin(std::clamp(parity * r(i, k), -1.0, 1.0));
    const double a = std::atan2(-parity * r(j, k), r(k, k));
    const double c = std::atan2(-parity * r(i, j), r(i, i));
    const std::array<double, 3> angles{a, b, c};
    std::vector<double> out;
    for (std::size_t d = 0; d < axes.size(); ++d)
        out.push_back(sign[d] * angles[d]);
    return out;
}

Pose ActorBody::standing(const Eigen::Isometry3d& placement) const
{
    Pose pose = skeleton.restPose();
    pose.root = placement * Eigen::Translation3d(0, hipHeight, 0);
    return pose;
}

void ActorBody::clipPose(const bvh::Clip& clip, std::size_t frame, Eigen::Isometry3d& root, Eigen::VectorXd& angles) const
{
    angles = Eigen::VectorXd::Zero(skeleton.dofCount());
    std::vector<Eigen::Vector3d> axes;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int c = clipJoint[at(j)];
        if (c < 0)
            continue;
        const auto& key = clip.key(frame, at(c));
        const Eigen::Quaterniond q(key.rotation[0], key.rotation[1], key.rotation[2], key.rotation[3]);
        const Joint& joint = skeleton.joint(j);
        const Eigen::Quaterniond local = joint.restRotation.conjugate() * q;
        if (joint.parent < 0) {
            root = Eigen::Translation3d(Eigen::Vector3d(key.translation[0], key.translation[1], key.translation[2]) * scale) *
                   Eigen::Isometry3d(q * joint.restRotation.conjugate());
            continue;
        }
        if (joint.dofs.empty())
            continue;
        axes.clear();
        for (const auto& dof : joint.dofs)
            axes.push_back(dof.axis);
        const auto split = splitRotation(local, axes);
        for (std::size_t d = 0; d < split.size(); ++d)
            angles[skeleton.firstDof(j) + static_cast<int>(d)] = split[d];
    }
}

double ActorBody::height() const
{
    std::vector<Eigen::Isometry3d> world;
    skeleton.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(skeleton.dofCount()), world);
    double lowest = 0;
    for (const auto& frame : world)
        lowest = std::min(lowest, frame.translation().y());
    return world[at(top)].translation().y() - lowest;
}

int ActorBody::fingerDof(int side, std::string_view name) const
{
    for (std::size_t i = 0; i < fingerDofNames.size(); ++i)
        if (fingerDofNames[i] == name)
            return fingerDofs[at(side)][i];
    return -1;
}

std::optional<ActorBody> buildBody(const bvh::Clip& clip, const ActorMapping& mapping, DiagnosticSink& sink)
{
    // The joints in order, unscaled: the clip's (with the mapping's DOFs and rest rotations),
    // the extra ones, then the fingers of each hand.
    std::vector<Joint> joints;
    std::vector<int> clipJoint;
    std::vector<SourceLocation> where;
    const auto find = [&](std::string_view name) {
        for (std::size_t j = 0; j < joints.size(); ++j)
            if (joints[j].name == name)
                return static_cast<int>(j);
        return -1;
    };
    for (const auto& mapped : mapping.joints)
        if (clip.find(mapped.name) < 0)
            sink.error(mapped.location, "the BVH (" + mapping.bvh.string() + ") has no joint '" + mapped.name + "'");
    for (std::size_t c = 0; c < clip.joints.size(); ++c) {
        const auto& source = clip.joints[c];
        Joint joint;
        joint.name = source.name;
        joint.parent = source.parent;
        joint.offset = Eigen::Vector3d(source.offset[0], source.offset[1], source.offset[2]);
        SourceLocation location;
        if (const auto* mapped = mapping.joint(source.name)) {
            joint.restRotation = fromRotationVector(mapped->rest);
            if (source.parent >= 0)
                joint.dofs = toDofs(mapped->dofs, false);
            else if (!mapped->dofs.empty())
                sink.error(mapped->location, "the root joint '" + source.name + "' takes no DOFs: the actor's "
                                             "placement moves and turns it");
            // The clip's rotations split exactly into DOFs about principal axes.
            for (const auto& dof : mapped->dofs) {
                if (std::fabs(dof.axis.cwiseAbs().maxCoeff() - 1) > 1e-12)
                    sink.error(dof.location, "a DOF of BVH joint '" + source.name + "' must turn about one of its "
                                             "axes ([1, 0, 0] to [0, 0, -1]) so that the motion splits into it");
            }
            location = mapped->location;
        }
        joints.push_back(std::move(joint));
        clipJoint.push_back(static_cast<int>(c));
        where.push_back(location);
    }
    const auto addExtra = [&](const ExtraJoint& extra, const std::string& name, const std::string& parent, bool mirror) {
        const int p = find(parent);
        if (p < 0) {
            sink.error(extra.location, "joint '" + name + "' hangs under '" + parent + "', which the skeleton does not have");
            return;
        }
        if (find(name) >= 0) {
            sink.error(extra.location, "a joint named '" + name + "' is already in the skeleton");
            return;
        }
        Joint joint;
        joint.name = name;
        joint.parent = p;
        joint.offset = mirror ? Eigen::Vector3d(-extra.offset.x(), extra.offset.y(), extra.offset.z()) : extra.offset;
        joint.dofs = toDofs(extra.dofs, mirror);
        joints.push_back(std::move(joint));
        clipJoint.push_back(-1);
        where.push_back(extra.location);
    };
    for (const auto& extra : mapping.extras)
        addExtra(extra, extra.name, extra.parent, false);
    for (int side = 0; side < 2; ++side) {
        if (!mapping.fingers.empty() && find(mapping.wrist[at(side)]) < 0) {
            const auto written = mapping.roleLocations.find("wrist");
            sink.error(written == mapping.roleLocations.end() ? SourceLocation{1, 1} : written->second,
                       "role wrist names '" + mapping.wrist[at(side)] + "', which the skeleton does not have (the " +
                           "fingers hang under it)");
            continue;
        }
        const auto& prefix = mapping.fingerPrefix[at(side)];
        for (const auto& finger : mapping.fingers)
            addExtra(finger, prefix + finger.name,
                     finger.parent.empty() ? mapping.wrist[at(side)] : prefix + finger.parent, side == 1);
    }
    if (sink.hasErrors())
        return std::nullopt;

    // The scale: the standing height from the lowest joint to the top of the head.
    std::vector<Eigen::Isometry3d> rest(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const Eigen::Isometry3d local = Eigen::Translation3d(joints[j].offset) * Eigen::Isometry3d(joints[j].restRotation);
        rest[j] = joints[j].parent < 0 ? local : rest[at(joints[j].parent)] * local;
    }
    const int top = find(mapping.top);
    if (top < 0) {
        sink.error(mapping.topLocation, "the top of the head \"" + mapping.top + "\" is not a joint of the skeleton");
        return std::nullopt;
    }
    double lowest = 0;
    for (const auto& frame : rest)
        lowest = std::min(lowest, frame.translation().y());
    const double span = rest[at(top)].translation().y() - lowest;
    if (!(span > 0)) {
        sink.error(mapping.topLocation, "the top of the head \"" + mapping.top + "\" is not above the lowest joint");
        return std::nullopt;
    }

    ActorBody body;
    body.scale = mapping.heightMm / span;
    body.hipHeight = -lowest * body.scale;
    body.top = top;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        joints[j].offset *= body.scale;
        try {
            body.skeleton.addJoint(joints[j]);
        } catch (const std::invalid_argument& e) {
            sink.error(where[j], "joint '" + joints[j].name + "': " + e.what());
            return std::nullopt;
        }
    }
    body.clipJoint = std::move(clipJoint);

    auto& roles = body.roles;
    const auto role = [&](const std::string& name, std::string_view what) {
        if (name.empty())
            return -1;
        const int j = body.skeleton.find(name);
        if (j < 0) {
            const auto written = mapping.roleLocations.find(what);
            sink.error(written == mapping.roleLocations.end() ? SourceLocation{1, 1} : written->second,
                       "role " + std::string(what) + " names '" + name + "', which the skeleton does not have");
        }
        return j;
    };
    roles.spineBase = role(mapping.spineBase, "spine_base");
    roles.vt5 = role(mapping.vt5, "vt5");
    roles.vc8 = role(mapping.vc8, "vc8");
    roles.neck = role(mapping.neck, "neck");
    roles.head = role(mapping.head, "head");
    for (std::size_t s = 0; s < 2; ++s) {
        roles.clavicle[s] = role(mapping.clavicle[s], "clavicle");
        roles.shoulder[s] = role(mapping.shoulder[s], "shoulder");
        roles.elbow[s] = role(mapping.elbow[s], "elbow");
        roles.wrist[s] = role(mapping.wrist[s], "wrist");
        roles.hip[s] = role(mapping.hip[s], "hip");
        roles.knee[s] = role(mapping.knee[s], "knee");
        roles.ankle[s] = role(mapping.ankle[s], "ankle");
        body.toes[s] = role(mapping.toe[s], "toe");
        // The gestures' hand frame: x towards the fingers, y towards the thumb, z = x * y.
        const Eigen::Vector3d x = mapping.handFingers[s].normalized();
        const Eigen::Vector3d y = (mapping.handThumb[s] - x * x.dot(mapping.handThumb[s])).normalized();
        Eigen::Matrix3d axes;
        axes << x, y, x.cross(y);
        roles.hand[s] = Eigen::Isometry3d::Identity();
        roles.hand[s].linear() = axes;
    }
    if (sink.hasErrors())
        return std::nullopt;

    for (std::size_t s = 0; s < 2; ++s)
        for (const auto& finger : mapping.fingers) {
            const int j = body.skeleton.find(mapping.fingerPrefix[s] + finger.name);
            for (int d = 0; d < static_cast<int>(finger.dofs.size()); ++d) {
                body.fingerDofs[s].push_back(body.skeleton.firstDof(j) + d);
                if (s == 0)
                    body.fingerDofNames.push_back(finger.dofs[at(d)].name);
            }
        }
    return body;
}

std::shared_ptr<const ActorModel> loadActorModel(const std::filesystem::path& mappingFile,
                                                 std::vector<Diagnostic>& diagnostics)
{
    DiagnosticSink sink(mappingFile.string());
    auto mapping = readMapping(mappingFile, sink);
    const auto done = [&]() -> std::shared_ptr<const ActorModel> {
        auto taken = sink.take();
        diagnostics.insert(diagnostics.end(), taken.begin(), taken.end());
        return nullptr;
    };
    if (!mapping)
        return done();
    auto read = bvh::read(mappingFile.parent_path() / mapping->bvh);
    diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
    if (!read.ok())
        return done();
    auto body = buildBody(*read.clip, *mapping, sink);
    if (!body)
        return done();
    auto model = std::make_shared<ActorModel>();
    model->mapping = std::move(*mapping);
    model->clip = std::move(*read.clip);
    model->body = std::move(*body);
    return model;
}

}  // namespace somod::runtime::actor
