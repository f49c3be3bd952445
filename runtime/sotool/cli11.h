#pragma once

// CLI11, from Debian's libcli11-dev (2.1.2). GCC 12 at -O2 with -Wall -Wextra -Wnull-dereference
// reports a potential null dereference in CLI::detail::split (a vector of strings growing from
// empty), a false positive it does not silence although the code is in a system header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop
