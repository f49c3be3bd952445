#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/runtime/scenario.h"

namespace somod::viewer {

// What soview opens (docs/soview.md): one scenario file (a JSON object with "objects"), played as
// `sotool play` plays it, or smart object files (.so, or their JSON form), placed in a row along
// +x, 2 m apart, with one actor 2.5 m in front of them facing them. Null, with the diagnostics in
// `sink`, when a file cannot be read or an object is not valid.
std::unique_ptr<runtime::ScenarioPlayer> openForViewing(const std::vector<std::filesystem::path>& files,
                                                        std::vector<Diagnostic>& diagnostics);

// Whether a file is a scenario rather than a smart object: a JSON file whose top level is an
// object with "objects".
bool isScenarioFile(const std::filesystem::path& file);

}  // namespace somod::viewer
