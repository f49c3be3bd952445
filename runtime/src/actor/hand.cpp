#include "somod/runtime/actor/hand.h"

#include "../jsonfields.h"
#include "somod/formats/fileio.h"
#include "somod/runtime/actor/bvhskeleton.h"

namespace somod::runtime::actor {

std::optional<HandShape> readHandShape(const std::filesystem::path& file, DiagnosticSink& sink)
{
    std::string bytes, error;
    if (!readFile(file, bytes, error)) {
        sink.error({}, error);
        return std::nullopt;
    }
    return parseHandShape(bytes, file, sink);
}

std::optional<HandShape> parseHandShape(std::string_view bytes, const std::filesystem::path& file, DiagnosticSink& sink)
{
    json::Document document;
    if (!runtime::detail::parseJson(bytes, document, sink))
        return std::nullopt;
    runtime::detail::JsonFields f(document, sink);
    const auto root = f.root();
    f.known(root, "a hand shape", {"format", "version", "name", "description", "modeled_for", "angles"});
    if (!f.header("somod-hand-shape", 1))
        return std::nullopt;
    HandShape shape;
    shape.file = file;
    if (const auto n = f.require(root, "name", "a hand shape"); n != json::noNode)
        f.string(n, shape.name, "\"name\"");
    if (const auto n = document.member(root, "description"); n != json::noNode)
        f.string(n, shape.description, "\"description\"");
    if (const auto n = f.require(root, "modeled_for", "a hand shape"); n != json::noNode) {
        std::string side;
        if (f.string(n, side, "\"modeled_for\"")) {
            if (side == "left" || side == "right")
                shape.modeledFor = side == "left" ? Hand::Left : Hand::Right;
            else
                f.error(n, "\"modeled_for\" is \"left\" or \"right\", found \"" + side + "\"");
        }
    }
    if (const auto n = f.require(root, "angles", "a hand shape"); n != json::noNode && f.isObject(n, "\"angles\""))
        for (auto a = document[n].first; a != json::noNode; a = document[a].next) {
            double value = 0;
            const std::string name(document.key(document[a]));
            if (!f.number(a, value, "the angle of " + name))
                continue;
            if (!(value >= -3.2 && value <= 3.2)) {
                f.error(a, "the angle of " + name + " must be from -3.2 to 3.2 radians");
                continue;
            }
            shape.angles.emplace_back(name, value);
        }
    if (sink.hasErrors())
        return std::nullopt;
    return shape;
}

void shapeHand(const ActorBody& body, const HandShape& shape, int side, double t, Eigen::VectorXd& angles)
{
    const auto& dofs = body.fingerDofs[static_cast<std::size_t>(side)];
    for (std::size_t i = 0; i < dofs.size(); ++i) {
        double goal = 0;
        for (const auto& [name, value] : shape.angles)
            if (name == body.fingerDofNames[i])
                goal = value;
        const auto d = static_cast<Eigen::Index>(dofs[i]);
        const Dof& dof = body.skeleton.dof(dofs[i]);
        goal = std::clamp(goal, dof.lower, dof.upper);
        angles[d] += (goal - angles[d]) * t;
    }
}

}  // namespace somod::runtime::actor
