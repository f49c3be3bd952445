#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "somod/common/utf8.h"

namespace somod {

// Feature names are tokens: they are written between spaces in the legacy format and
// listed with commas in position lists. This says what is wrong with `name`, or returns an
// empty view when it is a valid name.
std::string_view nameProblem(std::string_view name);
inline bool isValidName(std::string_view name) { return nameProblem(name).empty(); }

// The closest of `candidates` to `name` by edit distance, or empty when none is close.
std::string_view closestName(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace somod
