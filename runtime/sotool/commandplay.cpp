#include <charconv>
#include <fstream>
#include <iostream>

#include "callerrors.h"
#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/runtime/scenario.h"
#include "trustedpython.h"

namespace somod::cli {
namespace {

struct PlayOptions {
    std::string file;
    std::string tracePath;
    std::optional<std::int64_t> frames;
    bool trust = false;
    runtime::ScenarioPlayer::Actors actors = runtime::ScenarioPlayer::Actors::Articulated;
};

bool isPositiveWholeNumber(const std::string& text)
{
    std::int64_t n = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
    return error == std::errc() && end == text.data() + text.size() && n > 0;
}

// Plays a scenario (SPEC.md section 7) and prints its final state.
int play(const PlayOptions& options)
{
    const auto& file = options.file;
    const auto& tracePath = options.tracePath;
    DiagnosticSink sink(file);
    auto scenario = runtime::readScenario(file, sink);
    if (!scenario) {
        auto diagnostics = sink.take();
        sortByLocation(diagnostics);
        print(std::cerr, diagnostics);
        return failure;
    }
    std::ofstream traceFile;
    std::unique_ptr<runtime::JsonLinesTrace> trace;
    if (!tracePath.empty()) {
        traceFile.open(tracePath);
        if (!traceFile) {
            std::cerr << "sotool: cannot write the trace to " << tracePath << '\n';
            return failure;
        }
        trace = std::make_unique<runtime::JsonLinesTrace>(traceFile);
    }
    runtime::SceneOptions sceneOptions;
    sceneOptions.trace = trace.get();
    sceneOptions.trustPython = options.trust;
    // Only a trusted play starts Python. Made before the player, it ends after the scene whose
    // hook calls it (its view of the scene reads nothing once the play is over).
    std::unique_ptr<TrustedPython> python;
    if (options.trust) {
        python = std::make_unique<TrustedPython>();
        sceneOptions.python = python->hook();
    }
    runtime::ScenarioPlayer player(std::move(*scenario), sceneOptions);
    player.useActors(options.actors);
    const bool loaded = player.load(sink);
    print(std::cerr, sink.take());
    if (!loaded)
        return failure;
    if (python)
        python->view(player.scene());
    player.play(options.frames);
    for (const auto& note : player.scene().notes())
        std::cerr << "sotool: " << note << '\n';
    std::cout << player.finalState() << '\n';
    return success;
}

}  // namespace

Command playCommand(CLI::App& sotool)
{
    using Actors = runtime::ScenarioPlayer::Actors;
    auto options = std::make_shared<PlayOptions>();
    auto* command = sotool.add_subcommand("play", "play a scenario and print its final state as JSON");
    command->add_option("SCENARIO.json", options->file,
                        "the objects, actors and requests to play; the file names in it are relative to it")
        ->required();
    command
        ->add_option("--trace", options->tracePath,
                     "write a JSON line per executed instruction and event to FILE.jsonl")
        ->type_name("FILE.jsonl")
        ->check(expects("needs a file", [](const std::string& path) { return !path.empty(); }));
    command
        ->add_option_function<std::int64_t>(
            "--frames", [options](std::int64_t frames) { options->frames = frames; },
            "stop after N frames at most, even with requests still running")
        ->type_name("N")
        ->check(expects("needs a positive whole number", isPositiveWholeNumber));
    command
        ->add_option_function<std::string>(
            "--actor",
            [options](const std::string& kind) {
                options->actors = kind == "kinematic" ? Actors::Kinematic : Actors::Articulated;
            },
            "who performs the requests: the articulated test actor, a skeleton that walks and reaches with its "
            "joints (the default), or the kinematic actor, which follows the same paths without a body")
        ->type_name("kinematic|articulated")
        ->check(expects("takes 'kinematic' or 'articulated'",
                        [](const std::string& kind) { return kind == "kinematic" || kind == "articulated"; }));
    command->add_flag("--trust", options->trust,
                      "let the scenario's PythonFunc instructions run, in the Python interpreter built into sotool "
                      "with aglib (what they print goes to standard error); without it each is skipped and reported");
    command->footer(
        "It plays until every request has ended and only object control is left, or until the frames run out "
        "(the scenario's \"frames\", or --frames). The scenario format, the final state and the trace are "
        "described in docs/runtime.md.\n\n"
        "Exit codes: 0 played, 1 the scenario or an object in it is wrong (each mistake located), 2 an unusable "
        "call.");
    return {command, [options] { return play(*options); }, "a scenario file", "one scenario file"};
}

}  // namespace somod::cli
