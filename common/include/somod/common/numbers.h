#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace somod {

// Numbers as files hold them: an optional sign, digits with an optional fraction and an
// optional exponent. No hexadecimal, no inf or nan, nothing that is not finite.
enum class NumberProblem { None, NotANumber, OutOfRange };

struct ParsedNumber {
    double value = 0;
    NumberProblem problem = NumberProblem::NotANumber;
    bool ok() const { return problem == NumberProblem::None; }
};

ParsedNumber parseNumber(std::string_view text);

// The legacy layout: two decimals where they suffice ("1.00", "-50.00"), six where those
// suffice ("0.080000", "-826.997253"), otherwise the shortest text that reads back exactly.
// Always reads back to the same double.
std::string formatLegacyNumber(double value);

// The shortest text that reads back to the same double ("1", "0.05", "-826.997253").
std::string formatShortestNumber(double value);

// Variables are compared with a tolerance of 1e-9 relative to their size, so that sums of
// fractions (0.1 + 0.2) equal what a designer wrote (0.3).
bool valuesEqual(double a, double b);

// The integer a variable holds when it is used as an index, if it holds one.
std::optional<long long> integerValue(double value);

}  // namespace somod
