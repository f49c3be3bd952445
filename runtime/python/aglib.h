#pragma once

// The Python module aglib (thesis appendix 10.3, docs/aglib.md): the same functions for the
// extension module that plain python3 imports (aglibmodule.cpp) and for the module built into
// sotool (sotool script; later the shells and PythonFunc). Each is a few lines calling AgWorld.

#include <filesystem>
#include <memory>

#include "pybind.h"

#include "somod/runtime/agworld.h"

namespace somod::python {

// Puts the aglib functions on `module`; they act on the current world.
void defineAglib(pybind11::module_& module);

// The world the functions act on, made at the first call that needs one: with the options
// configureWorld gave, or else the arguments after the script in sys.argv and the script's folder.
runtime::AgWorld& world();
// The current world, or null when none has been made yet.
runtime::AgWorld* existingWorld();
// Options for the worlds to come (aglib's reset() makes a new one with them); the current world,
// if any, is dropped.
void configureWorld(runtime::AgWorldOptions options);
// Makes `world` the current one (a view of sotool play's scene, for its PythonFuncs).
void adoptWorld(std::unique_ptr<runtime::AgWorld> world);
// Drops the current world (before the interpreter ends: it may hold Python callbacks).
void releaseWorld();
// Where the data is when the options do not say (the extension module's own prefix).
void setDefaultResources(std::filesystem::path folder);

}  // namespace somod::python
