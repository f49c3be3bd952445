#pragma once

// Hand shapes (resources/hands, docs/actor.md): the finger angles of a gesture's hand, by the
// finger DOF names of the actor's mapping (INDEX1_FLEX, ...), for the hand they were modeled
// for. The other hand takes the mirror image: its finger axes are mirrored, so the same
// angles curl it the same way.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::runtime::actor {

struct ActorBody;

struct HandShape {
    std::filesystem::path file;
    std::string name;
    std::string description;
    Hand modeledFor = Hand::Right;
    std::vector<std::pair<std::string, double>> angles;  // finger DOF name, radians
};

std::optional<HandShape> readHandShape(const std::filesystem::path& file, DiagnosticSink& sink);
std::optional<HandShape> parseHandShape(std::string_view bytes, const std::filesystem::path& file, DiagnosticSink& sink);

// The finger angles of `side` (0 left, 1 right) moved from what `angles` holds towards
// `shape` by `t` (0 keeps them, 1 reaches the shape): the thesis' hand action. Finger DOFs
// the shape does not name go towards 0 (straight).
void shapeHand(const ActorBody& body, const HandShape& shape, int side, double t, Eigen::VectorXd& angles);

}  // namespace somod::runtime::actor
