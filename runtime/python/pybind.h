#pragma once

// pybind11, from Debian's pybind11-dev (2.10), with the interpreter's embedding and eval. GCC 12
// at -O2 with -Wnull-dereference reports potential null dereferences in the standard containers
// that pybind11 instantiates, false positives it does not silence although the code is in system
// headers (as for CLI11, sotool/cli11.h). Include this first, before other headers bring those
// containers in.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <pybind11/embed.h>
#include <pybind11/pybind11.h>
#pragma GCC diagnostic pop
