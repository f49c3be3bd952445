#pragma once

// How AgWorld refuses a call (agworld.h): an AgError whose message begins with the aglib
// function's name and names the argument at fault.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "somod/runtime/agworld.h"

namespace somod::runtime::ag {

inline constexpr double pi = 3.14159265358979323846;
// A place farther than this (mm, a thousand kilometres) is taken for a mistake.
inline constexpr double farthest = 1e9;

[[noreturn]] inline void refuse(std::string_view function, const std::string& message,
                                AgError::Kind kind = AgError::Kind::Value)
{
    throw AgError(kind, std::string(function) + ": " + message);
}

// A number as a message shows it: 1500, 0.25, nan.
inline std::string text(double value)
{
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

inline void finite(std::string_view function, std::string_view argument, double value)
{
    if (!std::isfinite(value))
        refuse(function, std::string(argument) + " must be a finite number, not " + text(value));
}

inline void coordinate(std::string_view function, std::string_view argument, double value)
{
    finite(function, argument, value);
    if (std::abs(value) > farthest)
        refuse(function, std::string(argument) + " " + text(value) + " mm is farther than " + text(farthest) +
                             " mm from the origin");
}

// The yaw (degrees) a facing (ox, oz) on the floor gives; none for (0, 0).
inline std::optional<double> facing(std::string_view function, double ox, double oz)
{
    finite(function, "ox", ox);
    finite(function, "oz", oz);
    if (ox == 0 && oz == 0)
        return std::nullopt;
    return std::atan2(ox, oz) * 180 / pi;
}

}  // namespace somod::runtime::ag
