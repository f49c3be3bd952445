#pragma once

// The actor's resources folder (thesis 4.4.3): the hand shapes in hands/ and the descriptions
// of the action algorithms in actions/, one JSON file each, found by scanning the folder so
// that a new shape or algorithm is a new file. The runtime and the modeler read the same
// folder (docs/actor.md).

#include <filesystem>
#include <string>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/runtime/actor/hand.h"

namespace somod::runtime::actor {

// What an action algorithm of the gestures is and which of a gesture's values it reads.
struct ActionAlgorithm {
    struct Parameter {
        std::string name;         // the gesture's field: "parameter", "follow", "take", "put", "part"
        std::string description;
    };
    std::filesystem::path file;
    std::string name;
    std::string description;
    std::vector<Parameter> parameters;
};

std::optional<ActionAlgorithm> readActionAlgorithm(const std::filesystem::path& file, DiagnosticSink& sink);
std::optional<ActionAlgorithm> parseActionAlgorithm(std::string_view bytes, const std::filesystem::path& file,
                                                    DiagnosticSink& sink);

struct ActorResources {
    std::vector<HandShape> hands;          // sorted by name
    std::vector<ActionAlgorithm> actions;  // sorted by name
    const HandShape* hand(std::string_view name) const;
    const ActionAlgorithm* action(std::string_view name) const;
};

// Reads every *.json of folder/hands and folder/actions; a file that cannot be read is left
// out with its diagnostics, as is a second file with a name already found.
ActorResources discoverResources(const std::filesystem::path& folder, std::vector<Diagnostic>& diagnostics);

}  // namespace somod::runtime::actor
