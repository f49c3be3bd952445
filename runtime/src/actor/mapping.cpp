#include "somod/runtime/actor/mapping.h"

#include <cmath>

#include "../jsonfields.h"
#include "somod/formats/fileio.h"

namespace somod::runtime::actor {
namespace {

using json::NodeId;
using json::noNode;

class MappingReader {
public:
    MappingReader(const json::Document& document, DiagnosticSink& sink) : f_(document, sink) {}

    std::optional<ActorMapping> read(const std::filesystem::path& file);

private:
    bool dofs(NodeId list, std::vector<MappedDof>& out, const std::string& joint);
    void joints(NodeId object, ActorMapping& m);
    void extras(NodeId object, std::vector<ExtraJoint>& out, std::string_view what, bool needsParent);
    void roles(NodeId object, ActorMapping& m);
    void sides(NodeId node, std::array<std::string, 2>& out, std::string_view what);
    void sides(NodeId node, std::array<Eigen::Vector3d, 2>& out, std::string_view what);

    runtime::detail::JsonFields f_;
};

bool MappingReader::dofs(NodeId list, std::vector<MappedDof>& out, const std::string& joint)
{
    const std::string what = "a DOF of '" + joint + "'";
    if (!f_.isArray(list, "\"dofs\" of '" + joint + "'"))
        return false;
    for (auto n = f_[list].first; n != noNode; n = f_[n].next) {
        if (!f_.isObject(n, what))
            continue;
        f_.known(n, what, {"name", "axis", "limits"});
        MappedDof dof;
        dof.location = f_[n].location;
        const auto name = f_.require(n, "name", what);
        const auto axis = f_.require(n, "axis", what);
        if (name == noNode || axis == noNode || !f_.string(name, dof.name, "a DOF's name") ||
            !f_.vector3(axis, dof.axis, "a DOF's \"axis\""))
            continue;
        if (dof.axis.norm() < 1e-9) {
            f_.error(axis, "a DOF's \"axis\" must not be [0, 0, 0]");
            continue;
        }
        dof.axis.normalize();
        for (const auto& other : out)
            if (std::fabs(other.axis.dot(dof.axis)) > 1 - 1e-9) {
                f_.error(axis, "joint '" + joint + "' has two DOFs about the same axis");
                return false;
            }
        if (const auto limits = f_.document().member(n, "limits"); limits != noNode)
            f_.range(limits, dof.lower, dof.upper, "\"limits\"");
        out.push_back(std::move(dof));
    }
    return true;
}

void MappingReader::joints(NodeId object, ActorMapping& m)
{
    if (!f_.isObject(object, "\"joints\""))
        return;
    for (auto n = f_[object].first; n != noNode; n = f_[n].next) {
        MappedJoint joint;
        joint.name = f_.document().key(f_[n]);
        joint.location = f_[n].keyLocation;
        const std::string what = "joint '" + joint.name + "'";
        if (!f_.isObject(n, what))
            continue;
        f_.known(n, what, {"rest", "dofs"});
        if (const auto rest = f_.document().member(n, "rest"); rest != noNode)
            f_.vector3(rest, joint.rest, "\"rest\" (a rotation vector in radians)");
        if (const auto list = f_.document().member(n, "dofs"); list != noNode)
            dofs(list, joint.dofs, joint.name);
        m.joints.push_back(std::move(joint));
    }
}

void MappingReader::extras(NodeId object, std::vector<ExtraJoint>& out, std::string_view what, bool needsParent)
{
    if (!f_.isObject(object, what))
        return;
    for (auto n = f_[object].first; n != noNode; n = f_[n].next) {
        ExtraJoint joint;
        joint.name = f_.document().key(f_[n]);
        joint.location = f_[n].keyLocation;
        const std::string about = "joint '" + joint.name + "'";
        if (!f_.isObject(n, about))
            continue;
        f_.known(n, about, {"parent", "offset", "dofs"});
        const auto parent = needsParent ? f_.require(n, "parent", about) : f_.document().member(n, "parent");
        if (parent != noNode && !f_.string(parent, joint.parent, "\"parent\""))
            continue;
        const auto offset = f_.require(n, "offset", about);
        if (offset == noNode || !f_.vector3(offset, joint.offset, "\"offset\""))
            continue;
        if (const auto list = f_.document().member(n, "dofs"); list != noNode)
            dofs(list, joint.dofs, joint.name);
        out.push_back(std::move(joint));
    }
}

void MappingReader::sides(NodeId node, std::array<std::string, 2>& out, std::string_view what)
{
    if (f_[node].kind != json::NodeKind::Array || f_[node].count != 2) {
        f_.error(node, std::string(what) + " must be [left, right], found " + json::describe(f_.document(), node));
        return;
    }
    for (std::size_t i = 0; i < 2; ++i)
        f_.string(f_.document().element(node, i), out[i], what);
}

void MappingReader::sides(NodeId node, std::array<Eigen::Vector3d, 2>& out, std::string_view what)
{
    if (f_[node].kind != json::NodeKind::Array || f_[node].count != 2) {
        f_.error(node, std::string(what) + " must be [left, right], found " + json::describe(f_.document(), node));
        return;
    }
    for (std::size_t i = 0; i < 2; ++i)
        if (f_.vector3(f_.document().element(node, i), out[i], what) && out[i].norm() == 0)
            f_.error(f_.document().element(node, i), std::string(what) + " must not be [0, 0, 0]");
}

void MappingReader::roles(NodeId object, ActorMapping& m)
{
    if (!f_.isObject(object, "\"roles\""))
        return;
    f_.known(object, "\"roles\"", {"spine_base", "vt5", "vc8", "neck", "head", "clavicle", "shoulder", "elbow", "wrist",
                                   "hip", "knee", "ankle", "toe"});
    const auto one = [&](std::string_view key, std::string& out) {
        if (const auto n = f_.document().member(object, key); n != noNode) {
            f_.string(n, out, "role \"" + std::string(key) + "\"");
            m.roleLocations[std::string(key)] = f_[n].location;
        }
    };
    one("spine_base", m.spineBase);
    one("vt5", m.vt5);
    one("vc8", m.vc8);
    one("neck", m.neck);
    one("head", m.head);
    const auto two = [&](std::string_view key, std::array<std::string, 2>& out) {
        if (const auto n = f_.document().member(object, key); n != noNode) {
            sides(n, out, "role \"" + std::string(key) + "\"");
            m.roleLocations[std::string(key)] = f_[n].location;
        }
    };
    two("clavicle", m.clavicle);
    two("shoulder", m.shoulder);
    two("elbow", m.elbow);
    two("wrist", m.wrist);
    two("hip", m.hip);
    two("knee", m.knee);
    two("ankle", m.ankle);
    two("toe", m.toe);
}

std::optional<ActorMapping> MappingReader::read(const std::filesystem::path& file)
{
    const auto root = f_.root();
    ActorMapping m;
    m.file = file;
    f_.known(root, "the mapping", {"format", "version", "name", "description", "bvh", "height_mm", "top", "roles",
                                   "hand_frame", "joints", "extra_joints", "fingers"});
    if (!f_.header("somod-actor-mapping", 1))
        return std::nullopt;
    if (const auto n = f_.require(root, "name", "the mapping"); n != noNode)
        f_.string(n, m.name, "\"name\"");
    if (const auto n = f_.document().member(root, "description"); n != noNode)
        f_.string(n, m.description, "\"description\"");
    std::string bvh;
    if (const auto n = f_.require(root, "bvh", "the mapping"); n != noNode && f_.string(n, bvh, "\"bvh\""))
        m.bvh = bvh;
    if (const auto n = f_.require(root, "height_mm", "the mapping");
        n != noNode && f_.number(n, m.heightMm, "\"height_mm\"") && !(m.heightMm >= 100 && m.heightMm <= 10000))
        f_.error(n, "\"height_mm\" must be from 100 to 10000 millimetres");
    if (const auto n = f_.require(root, "top", "the mapping"); n != noNode) {
        f_.string(n, m.top, "\"top\"");
        m.topLocation = f_[n].location;
    }
    if (const auto n = f_.require(root, "roles", "the mapping"); n != noNode)
        roles(n, m);
    if (const auto n = f_.document().member(root, "hand_frame"); n != noNode && f_.isObject(n, "\"hand_frame\"")) {
        f_.known(n, "\"hand_frame\"", {"fingers", "thumb"});
        if (const auto x = f_.require(n, "fingers", "\"hand_frame\""); x != noNode)
            sides(x, m.handFingers, "\"fingers\"");
        if (const auto y = f_.require(n, "thumb", "\"hand_frame\""); y != noNode)
            sides(y, m.handThumb, "\"thumb\"");
    }
    if (const auto n = f_.require(root, "joints", "the mapping"); n != noNode)
        joints(n, m);
    if (const auto n = f_.document().member(root, "extra_joints"); n != noNode)
        extras(n, m.extras, "\"extra_joints\"", true);
    if (const auto n = f_.document().member(root, "fingers"); n != noNode && f_.isObject(n, "\"fingers\"")) {
        f_.known(n, "\"fingers\"", {"prefix", "joints"});
        if (const auto p = f_.document().member(n, "prefix"); p != noNode)
            sides(p, m.fingerPrefix, "\"prefix\"");
        if (const auto j = f_.require(n, "joints", "\"fingers\""); j != noNode)
            extras(j, m.fingers, "\"joints\" of \"fingers\"", false);
    }
    if (f_.sink().hasErrors())
        return std::nullopt;
    return m;
}

}  // namespace

const MappedJoint* ActorMapping::joint(std::string_view jointName) const
{
    for (const auto& j : joints)
        if (j.name == jointName)
            return &j;
    return nullptr;
}

Eigen::Vector3d mirroredAxis(const Eigen::Vector3d& axis) { return {axis.x(), -axis.y(), -axis.z()}; }

std::optional<ActorMapping> readMapping(const std::filesystem::path& file, DiagnosticSink& sink)
{
    std::string bytes, error;
    if (!readFile(file, bytes, error)) {
        sink.error({}, error);
        return std::nullopt;
    }
    return parseMapping(bytes, file, sink);
}

std::optional<ActorMapping> parseMapping(std::string_view bytes, const std::filesystem::path& file, DiagnosticSink& sink)
{
    json::Document document;
    if (!runtime::detail::parseJson(bytes, document, sink))
        return std::nullopt;
    return MappingReader(document, sink).read(file);
}

}  // namespace somod::runtime::actor
