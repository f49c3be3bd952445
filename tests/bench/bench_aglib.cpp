// aglib's overhead (issue 16 "Speed"): a script that creates 100 actors and has them walk and
// interact for 1,000 frames, against the same scenario played by the runtime's ScenarioPlayer
// (what `sotool play` runs); target: at most 1.2 times as long.
//
// The lab: 25 automatic doors on a 5 x 5 grid 4 m apart, 4 articulated actors at each (the door's
// four slots a side), each queueing 20 `enter`s (through the door to the other side and back:
// `enter` takes the nearer side), asked round robin at frame 0 in the same order on both sides.
// No actor is done before frame 1,000, so both play exactly 1,000 frames. The script is written
// as an ACE user writes one: sonew and vhnew in loops, sointeract, then `update()` frame by frame,
// counting each frame the actors walking and interacting (vhwalking and sointeracting for every
// actor: 200 calls into the module a frame). Both run in this process: the script in the embedded
// interpreter with aglib built in, as `sotool script` runs it; before timing, the program checks
// that the script's actors end where the player's do. --quick: 20 actors (5 doors), 250 frames.
#include "pybind.h"  // first: pybind11, with its false warnings silenced

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "aglib.h"
#include "benchreport.h"
#include "interleaved.h"
#include "somod/runtime/scenario.h"

PYBIND11_EMBEDDED_MODULE(aglib, module)
{
    somod::python::defineAglib(module);
}

namespace {

namespace py = pybind11;
using namespace somod;

constexpr int actorsPerDoor = 4;
constexpr int entersEach = 20;
constexpr double spacing = 4000;  // mm between doors
// Where a door's actors start, relative to it (the three actors' scenario's places, and one more).
constexpr double start[actorsPerDoor][2] = {{-2500, 150}, {-2700, 600}, {-2900, 300}, {-3100, 450}};

struct Lab {
    int doors = 25;
    int frames = 1000;
    std::filesystem::path door = std::filesystem::path(SOMOD_SOURCE_DIR) / "templates/autodoor/autodoor.so";
    double doorX(int k) const { return (k % 5) * spacing; }
    double doorZ(int k) const { return (k / 5) * spacing; }
    int actors() const { return doors * actorsPerDoor; }
};

// The script, as an ACE user would write it.
std::string script(const Lab& lab)
{
    std::ostringstream s;
    s << "from aglib import *\n"
      << "doors = [sonew('door%d' % k, " << '"' << lab.door.string() << '"' << ", (k % 5) * " << spacing << ", (k // 5) * "
      << spacing << ") for k in range(" << lab.doors << ")]\n"
      << "start = [" ;
    for (const auto& place : start)
        s << "(" << place[0] << ", " << place[1] << "), ";
    s << "]\n"
      << "actors = []\n"
      << "for k in range(" << lab.doors << "):\n"
      << "    for a, (x, z) in enumerate(start):\n"
      << "        actors.append((k, vhnew('a%d_%d' % (k, a), '', (k % 5) * " << spacing << " + x, (k // 5) * " << spacing
      << " + z, 1, 0)))\n"
      << "for r in range(" << entersEach << "):\n"
      << "    for k, vh in actors:\n"
      << "        sointeract(doors[k], vh, 'enter')\n"
      << "busy = 0\n"
      << "for f in range(" << lab.frames << "):\n"
      << "    update()\n"
      << "    for k, vh in actors:\n"
      << "        busy += vhwalking(vh) or sointeracting(doors[k], vh)\n"
      << "places = [vogetpos(vh)[:2] for k, vh in actors]\n";
    return s.str();
}

// The same as a scenario for the runtime's player.
runtime::Scenario scenario(const Lab& lab)
{
    runtime::Scenario s;
    s.file = lab.door.parent_path() / "bench_aglib.json";
    s.frames = lab.frames;
    for (int k = 0; k < lab.doors; ++k) {
        runtime::Scenario::Object door;
        door.name = "door" + std::to_string(k);
        door.file = lab.door;
        door.position = runtime::Vector(lab.doorX(k), 0, lab.doorZ(k));
        s.objects.push_back(door);
        for (int a = 0; a < actorsPerDoor; ++a) {
            runtime::Scenario::Actor actor;
            actor.name = "a" + std::to_string(k) + "_" + std::to_string(a);
            actor.position = runtime::Vector(lab.doorX(k) + start[a][0], 0, lab.doorZ(k) + start[a][1]);
            actor.yaw = 90;  // facing +x, as (ox, oz) = (1, 0)
            s.actors.push_back(actor);
        }
    }
    for (int r = 0; r < entersEach; ++r)
        for (int a = 0; a < lab.actors(); ++a) {
            runtime::Scenario::Request request;
            request.frame = 0;
            request.actor = std::size_t(a);
            request.object = std::size_t(a / actorsPerDoor);
            request.interaction = "enter";
            s.requests.push_back(request);
        }
    return s;
}

// Plays the scenario to its end; the player, to compare with.
std::unique_ptr<runtime::ScenarioPlayer> play(const Lab& lab)
{
    auto player = std::make_unique<runtime::ScenarioPlayer>(scenario(lab), runtime::SceneOptions{});
    player->useActors(runtime::ScenarioPlayer::Actors::Articulated);
    DiagnosticSink sink(lab.door.string());
    if (!player->load(sink))
        throw std::runtime_error("the lab does not load: " +
                                 (sink.diagnostics().empty() ? std::string() : sink.diagnostics().front().toString()));
    player->play();
    return player;
}

// Runs the script in a new world; its globals, to look at.
py::dict runScript(const std::string& text)
{
    runtime::AgWorldOptions options;
    options.scriptFolder = std::filesystem::current_path();
    python::configureWorld(std::move(options));
    py::dict globals;
    globals["__builtins__"] = py::module_::import("builtins");
    py::exec(text, globals);
    return globals;
}

// The script's actors end where the player's do (to a micrometre), both at the last frame.
void checkTheSame(const Lab& lab, const std::string& text)
{
    const auto player = play(lab);
    if (player->scene().frame() != lab.frames)
        throw std::runtime_error("the player stopped at frame " + std::to_string(player->scene().frame()) +
                                 ": the actors are done before the last frame");
    const py::dict globals = runScript(text);
    if (python::world().lastFrame() != lab.frames)
        throw std::runtime_error("the script played " + std::to_string(python::world().lastFrame()) + " frames");
    const py::list places = globals["places"];
    for (int a = 0; a < lab.actors(); ++a) {
        const auto at = player->scene().user(std::uint32_t(a)).position();
        const auto place = places[std::size_t(a)].cast<py::tuple>();
        const double dx = place[0].cast<double>() - at.x(), dz = place[1].cast<double>() - at.z();
        if (std::hypot(dx, dz) > 1e-3)
            throw std::runtime_error("actor " + std::to_string(a) + " ends elsewhere in the script than in the player");
    }
    std::cerr << "The script and the player end alike: " << lab.actors() << " actors, " << lab.frames << " frames, "
              << py::cast<long>(globals["busy"]) << " actor-frames busy of " << lab.actors() * lab.frames << ".\n";
}

}  // namespace

int main(int argc, char** argv)
{
    const bool quick = bench::takeQuickFlag(argc, argv);
    benchmark::Initialize(&argc, argv);
    Lab lab;
    if (quick) {
        lab.doors = 5;
        lab.frames = 250;
    }
    py::scoped_interpreter interpreter;
    std::vector<bench::Comparison> results;
    try {
        const std::string text = script(lab);
        checkTheSame(lab, text);
        bench::Interleaved runs(benchmark::kMillisecond);
        const double minTime = quick ? 0.2 : 1.0;
        runs.add("script", [&] { runScript(text); }, minTime);
        runs.add("player", [&] { play(lab); }, minTime);
        const auto medians = runs.run(quick ? 3 : 7);
        const std::string what = std::to_string(lab.actors()) + " actors walking and entering doors for " +
                                 std::to_string(lab.frames) + " frames";
        results.push_back({"aglib script: " + what + " (update() a frame, " + std::to_string(2 * lab.actors()) +
                               " calls a frame)",
                           medians.at("script"),
                           medians.at("player"), "ScenarioPlayer (sotool play), the same scenario", "ms", 1.2});
        python::releaseWorld();
    } catch (const std::exception& error) {
        std::cerr << "bench_aglib: " << error.what() << "\n";
        python::releaseWorld();
    }
    return bench::printReport("bench_aglib", results);
}
