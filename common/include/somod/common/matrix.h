#pragma once

#include <array>
#include <cstddef>

namespace somod {

using Vec3 = std::array<double, 3>;

// A 4x4 transform in the file convention of somod and Open Inventor: stored row by row,
// points are row vectors multiplied on the left, so the translation is the last row.
struct Matrix4 {
    std::array<double, 16> values{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

    static constexpr Matrix4 identity() { return {}; }
    constexpr double at(std::size_t row, std::size_t column) const { return values[row * 4 + column]; }
    constexpr double& at(std::size_t row, std::size_t column) { return values[row * 4 + column]; }
    constexpr Vec3 translation() const { return {values[12], values[13], values[14]}; }
    bool isIdentity() const { return *this == identity(); }

    friend constexpr bool operator==(const Matrix4&, const Matrix4&) = default;
};

}  // namespace somod
