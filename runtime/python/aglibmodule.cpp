// The extension module that plain python3 imports (`import aglib`), installed in
// PREFIX/lib/python3/dist-packages (docs/aglib.md).
#include "aglib.h"  // first: pybind11 before the standard containers (pybind.h)

#include <dlfcn.h>

#include <cstdlib>

#include "somod/common/resourcefolder.h"

namespace {

// The data of the prefix the module was installed in (a build tree is laid out the same way);
// $SOMOD_RESOURCES first, as for every somod program, and somod::resourceFolder() last.
std::filesystem::path dataFolder()
{
    if (const char* configured = std::getenv("SOMOD_RESOURCES"); configured && *configured)
        return configured;
    static const int anchor = 0;  // an address inside this module
    Dl_info info{};
    if (dladdr(&anchor, &info) != 0 && info.dli_fname) {
        const auto folder = (std::filesystem::path(info.dli_fname).parent_path() / SOMOD_DATA_FROM_PYTHON).lexically_normal();
        std::error_code error;
        if (std::filesystem::is_directory(folder, error))
            return folder;
    }
    return somod::resourceFolder();
}

}  // namespace

PYBIND11_MODULE(aglib, module)
{
    somod::python::setDefaultResources(dataFolder());
    somod::python::defineAglib(module);
}
