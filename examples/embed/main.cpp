// Loads the automatic door, places it, adds a kinematic actor, asks for `enter` and steps the
// scene until it is idle, as docs/runtime.md shows; prints what happened.
//
//     embed [OBJECT.so] [INTERACTION]
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>

#include "somod/common/version.h"
#include "somod/formats/fileio.h"
#include "somod/runtime/kinematicactor.h"
#include "somod/runtime/scene.h"

int main(int argc, char** argv)
{
    using namespace somod::runtime;
    const std::string file = argc > 1 ? argv[1] : SOMOD_DATA_DIR "/templates/autodoor/autodoor.so";
    const std::string interaction = argc > 2 ? argv[2] : "enter";

    auto read = somod::readSmartObject(file);
    std::vector<somod::Diagnostic> diagnostics = read.diagnostics;
    auto door = read.object ? Definition::compile(std::move(*read.object), file, diagnostics) : nullptr;
    for (const auto& diagnostic : diagnostics)
        std::cerr << diagnostic.toString() << '\n';
    if (!door)
        return 1;

    Scene scene;  // 25 frames a second
    const auto placed = scene.place(door, "door", {0, 0, 0}, 0);
    const auto bob = scene.addUser(std::make_unique<KinematicActor>("bob", Vector(-2000, 0, 300), std::numbers::pi / 2));
    std::string error;
    const auto request = scene.request(placed, interaction, bob, error);
    if (!request) {
        std::cerr << "embed: " << error << '\n';
        return 1;
    }
    while (!scene.idle() && scene.frame() < 3000)
        scene.step();

    const auto& state = scene.requestState(*request);
    const auto& instance = scene.instance(placed);
    const auto at = scene.user(bob).position();
    std::cout << "somod " << somod::version << ": '" << interaction << "' on " << file << " is "
              << toString(state.status) << " at frame " << scene.frame() << '\n'
              << "bob is at (" << std::lround(at.x()) << ", " << std::lround(at.y()) << ", " << std::lround(at.z())
              << ")\n";
    const auto& variables = door->model().variables;
    for (std::size_t i = 0; i < variables.size(); ++i)
        std::cout << variables[i].name << " = " << instance.variables[i] << '\n';
    return state.status == RequestStatus::Done ? 0 : 1;
}
