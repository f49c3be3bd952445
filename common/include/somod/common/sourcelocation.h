#pragma once

#include <cstdint>

namespace somod {

// Where a value was read from: 1-based line and column (code points, a tab counts as one).
// Zero means unknown, as for features made in memory. A location tells where a value came
// from, not what it is, so two locations always compare equal: models that differ only in
// where they were read from are the same model.
struct SourceLocation {
    std::uint32_t line = 0;
    std::uint32_t column = 0;

    constexpr bool known() const { return line != 0; }
    friend constexpr bool operator==(const SourceLocation&, const SourceLocation&) { return true; }
};

}  // namespace somod
