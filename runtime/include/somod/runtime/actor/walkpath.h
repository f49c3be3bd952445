#pragma once

// The walking path both actors share (the kinematic actor and the articulated one): a cubic
// Hermite curve that leaves in the walker's heading and arrives along the straight line to
// the goal, sampled by arc length so that a walker moves at a constant speed along it.

#include <array>
#include <cmath>
#include <cstddef>

#include "somod/runtime/transform.h"

namespace somod::runtime {

inline constexpr double walkPi = 3.14159265358979323846;

inline double wrapAngle(double angle)
{
    while (angle > walkPi)
        angle -= 2 * walkPi;
    while (angle < -walkPi)
        angle += 2 * walkPi;
    return angle;
}

// How a walk of `travel` (not zero) starts for an actor heading `yaw`: the heading of the
// path's start in `pathYaw`, and whether to turn on the spot first (when the goal is far off
// the heading, so that the path does not swing behind the actor).
inline bool turnBeforeWalking(const Vector& travel, double yaw, double& pathYaw)
{
    pathYaw = yawOf(travel, yaw);
    return std::fabs(wrapAngle(pathYaw - yaw)) > walkPi / 3;
}

// Turns `yaw` towards `goal` by at most `step`; returns true when it got there.
inline bool turnTowards(double& yaw, double goal, double step)
{
    const double difference = wrapAngle(goal - yaw);
    if (std::fabs(difference) <= step) {
        yaw = goal;
        return true;
    }
    yaw = wrapAngle(yaw + std::copysign(step, difference));
    return false;
}

inline Vector hermite(const Vector& p0, const Vector& m0, const Vector& p1, const Vector& m1, double u)
{
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

inline Vector hermiteTangent(const Vector& p0, const Vector& m0, const Vector& p1, const Vector& m1, double u)
{
    const double u2 = u * u;
    return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
}

// The path from `start` facing `yaw` to `end`, with its arc length at `Samples + 1` evenly
// spaced parameters.
template <std::size_t Samples>
struct WalkPath {
    Vector start = Vector::Zero(), startTangent = Vector::Zero(), end = Vector::Zero(), endTangent = Vector::Zero();
    std::array<double, Samples + 1> arc{};

    void plan(const Vector& from, double yaw, const Vector& to)
    {
        start = from;
        end = to;
        const double length = (end - start).norm();
        startTangent = Vector(std::sin(yaw), 0, std::cos(yaw)) * length;
        endTangent = (end - start).normalized() * length;
        arc[0] = 0;
        Vector previous = start;
        for (std::size_t i = 1; i <= Samples; ++i) {
            const Vector point = at(static_cast<double>(i) / Samples);
            arc[i] = arc[i - 1] + (point - previous).norm();
            previous = point;
        }
    }
    double length() const { return arc[Samples]; }
    Vector at(double u) const { return hermite(start, startTangent, end, endTangent, u); }
    Vector tangent(double u) const { return hermiteTangent(start, startTangent, end, endTangent, u); }
    // The parameter at arc length `walked`, linear between the samples; `upper` is the sample
    // index just above it (arc[upper - 1] <= walked < arc[upper]), found by the caller.
    double parameter(double walked, std::size_t upper) const
    {
        const auto i = upper < 1 ? std::size_t{1} : upper;
        const double span = arc[i] - arc[i - 1];
        const double fraction = span > 0 ? (walked - arc[i - 1]) / span : 0;
        return (static_cast<double>(i - 1) + fraction) / Samples;
    }
};

}  // namespace somod::runtime
