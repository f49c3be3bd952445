#pragma once

// Runs the real sotool binary as a user would (SOTOOL_PATH is set by the test's CMake target).
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "testpaths.h"

namespace somod::test {

struct Outcome {
    int exit = -1;
    std::string out;
    std::string err;
};

// Runs `sotool ARGUMENTS` in `folder`, so that file names in diagnostics are short.
inline Outcome runSotool(const std::filesystem::path& folder, const std::string& arguments)
{
    const auto out = folder / "stdout.txt";
    const auto err = folder / "stderr.txt";
    const std::string command = "cd '" + folder.string() + "' && '" SOTOOL_PATH "' " + arguments + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
}

}  // namespace somod::test
