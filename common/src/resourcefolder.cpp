#include "somod/common/resourcefolder.h"

#include <cstdlib>
#include <system_error>

namespace somod {
namespace {

// The running program's own path (Linux: /proc/self/exe), empty when it cannot be told.
std::filesystem::path runningProgram()
{
    std::error_code error;
    auto path = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::path() : path;
}

}  // namespace

std::vector<std::filesystem::path> resourceFolderCandidates()
{
    std::vector<std::filesystem::path> folders;
    if (const char* configured = std::getenv("SOMOD_RESOURCES"); configured && *configured)
        folders.emplace_back(configured);
    if (const auto program = runningProgram(); !program.empty())
        folders.push_back((program.parent_path() / SOMOD_DATA_FROM_BIN).lexically_normal());
    folders.emplace_back(SOMOD_INSTALLED_DATA);
    return folders;
}

std::filesystem::path resourceFolder()
{
    const auto folders = resourceFolderCandidates();
    for (const auto& folder : folders) {
        std::error_code error;
        if (std::filesystem::is_directory(folder, error))
            return folder;
    }
    return folders.front();
}

}  // namespace somod
