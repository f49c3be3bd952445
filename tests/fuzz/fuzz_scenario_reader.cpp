// A scenario file for `sotool play`: read, and when it reads, loaded and played for a few
// frames, as sotool does. The file lies two folders below a link to the templates, so that the
// seeds' "../../templates/..." objects load.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "somod/runtime/scenario.h"

namespace {

std::filesystem::path scenarioPath()
{
    const auto root = std::filesystem::temp_directory_path() / ("somod-fuzz-scenario-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root / "tests" / "scenarios");
    std::error_code ignored;
    std::filesystem::create_directory_symlink(std::filesystem::path(SOMOD_SOURCE_DIR) / "templates",
                                              root / "templates", ignored);
    return root / "tests" / "scenarios" / "fuzz.json";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const auto path = scenarioPath();
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                  static_cast<std::streamsize>(size));
    somod::DiagnosticSink sink(path.string());
    auto scenario = somod::runtime::readScenario(path, sink);
    if (!scenario)
        return 0;
    const auto frames = std::min<std::int64_t>(scenario->frames, 200);
    somod::runtime::ScenarioPlayer player(std::move(*scenario), {});
    if (player.load(sink)) {
        player.play(frames);
        (void)player.finalState();
    }
    return 0;
}
