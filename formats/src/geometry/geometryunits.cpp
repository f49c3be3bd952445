// Units and up axes of geometry files (docs/geometry.md, "Units and axes").
#include "somod/formats/geometryunits.h"

#include <cmath>
#include <string>

namespace somod {

Eigen::Matrix4f GeometryFrame::matrix() const
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() = millimetresPerUnit * axes;
    return m;
}

namespace {

bool usable(const FbxAxes& a)
{
    const auto axisOk = [](int axis) { return axis >= 0 && axis <= 2; };
    const auto signOk = [](int sign) { return sign == 1 || sign == -1; };
    return axisOk(a.up) && axisOk(a.front) && axisOk(a.coord) && signOk(a.upSign) && signOk(a.frontSign) &&
           signOk(a.coordSign) && a.up != a.front && a.up != a.coord && a.front != a.coord;
}

const char* axisName(int axis, int sign)
{
    static const char* names[] = {"-x", "-y", "-z", "+x", "+y", "+z"};
    return names[(sign > 0 ? 3 : 0) + axis];
}

}  // namespace

GeometryFrame geometryFrame(std::string_view extension, std::optional<double> unitScaleFactor,
                            std::optional<FbxAxes> axes)
{
    GeometryFrame frame;
    if (extension == ".fbx") {
        // FBX counts in centimetres times UnitScaleFactor; its GlobalSettings name the axes.
        const double scale = unitScaleFactor && std::isfinite(*unitScaleFactor) && *unitScaleFactor > 0 ? *unitScaleFactor : 1.0;
        frame.millimetresPerUnit = static_cast<float>(10.0 * scale);
        frame.rule = "FBX: " + std::to_string(scale) + " cm per unit";
        if (axes && usable(*axes)) {
            frame.axes.setZero();
            frame.axes(0, axes->coord) = static_cast<float>(axes->coordSign);
            frame.axes(1, axes->up) = static_cast<float>(axes->upSign);
            frame.axes(2, axes->front) = static_cast<float>(axes->frontSign);
            frame.rule += std::string(", up ") + axisName(axes->up, axes->upSign) + ", front " +
                          axisName(axes->front, axes->frontSign) + ", right " + axisName(axes->coord, axes->coordSign);
        } else if (axes) {
            frame.rule += ", its axes are unusable (an axis named twice or out of range), so y is taken as up";
        } else {
            frame.rule += ", y up";
        }
        return frame;
    }
    if (extension == ".gltf" || extension == ".glb" || extension == ".dae" || extension == ".x3d" ||
        extension == ".x3db" || extension == ".zae") {
        // glTF and X3D are metres with y up by definition; Assimp brings Collada there from its
        // <unit> and <up_axis>.
        frame.millimetresPerUnit = 1000.0f;
        frame.rule = "metres, y up";
        return frame;
    }
    frame.rule = "no units in the file: taken as millimetres, y up";
    return frame;
}

}  // namespace somod
