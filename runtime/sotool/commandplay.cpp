#include <fstream>
#include <iostream>

#include "cli.h"
#include "somod/runtime/scenario.h"

namespace somod::cli {

// Plays a scenario (SPEC.md section 7) and prints its final state.
int play(const Arguments& args)
{
    std::string file;
    std::string tracePath;
    std::optional<std::int64_t> frames;
    bool trust = false;
    auto actors = runtime::ScenarioPlayer::Actors::Articulated;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const auto& arg = args[i];
        const auto value = [&]() -> std::optional<std::string> {
            if (i + 1 == args.size())
                return std::nullopt;
            return args[++i];
        };
        if (arg == "--trace") {
            const auto path = value();
            if (!path)
                return usageError("play: --trace needs a file");
            tracePath = *path;
        } else if (arg == "--frames") {
            const auto count = value();
            char* end = nullptr;
            const long long n = count ? std::strtoll(count->c_str(), &end, 10) : 0;
            if (!count || *end != '\0' || n <= 0)
                return usageError("play: --frames needs a positive whole number");
            frames = n;
        } else if (arg == "--actor") {
            const auto kind = value();
            if (!kind || (*kind != "kinematic" && *kind != "articulated"))
                return usageError("play: --actor takes 'kinematic' or 'articulated'");
            actors = *kind == "articulated" ? runtime::ScenarioPlayer::Actors::Articulated
                                            : runtime::ScenarioPlayer::Actors::Kinematic;
        } else if (arg == "--trust") {
            trust = true;
        } else if (arg.starts_with("--")) {
            return usageError("play: unknown option '" + arg + "'");
        } else if (file.empty()) {
            file = arg;
        } else {
            return usageError("play takes one scenario file");
        }
    }
    if (file.empty())
        return usageError("play needs a scenario file");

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
    runtime::SceneOptions options;
    options.trace = trace.get();
    options.trustPython = trust;
    runtime::ScenarioPlayer player(std::move(*scenario), options);
    player.useActors(actors);
    const bool loaded = player.load(sink);
    print(std::cerr, sink.take());
    if (!loaded)
        return failure;
    player.play(frames);
    for (const auto& note : player.scene().notes())
        std::cerr << "sotool: " << note << '\n';
    std::cout << player.finalState() << '\n';
    return success;
}

}  // namespace somod::cli
