#pragma once

// The units and axes of geometry files: how a file's coordinates become millimetres with y up.
// The rules, per format, are listed in docs/geometry.md.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace somod {

// FBX's GlobalSettings: which file axis (0 x, 1 y, 2 z) and sign is up, front and right ("coord").
struct FbxAxes {
    int up = 1, upSign = 1;
    int front = 2, frontSign = 1;
    int coord = 0, coordSign = 1;
};

// The conversion of one file: p_mm_y_up = millimetresPerUnit * axes * p_file.
struct GeometryFrame {
    float millimetresPerUnit = 1.0f;
    Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();  // a rotation, or a reflection when the file is left-handed
    std::string rule;  // the rule applied, in words, for Geometry::notes

    Eigen::Matrix4f matrix() const;
    bool mirrors() const { return axes.determinant() < 0.0f; }
};

// The frame of a file with this (lower-case, dotted) extension, given what the importer found
// in it: FBX's UnitScaleFactor (centimetres per unit) and axes. Unusable axes (an axis used
// twice, a number out of range) are ignored and said so in `rule`.
GeometryFrame geometryFrame(std::string_view extension, std::optional<double> unitScaleFactor = std::nullopt,
                            std::optional<FbxAxes> axes = std::nullopt);

}  // namespace somod
