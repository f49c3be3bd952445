#pragma once

#include <Eigen/Geometry>

#include "somod/common/matrix.h"
#include "somod/common/smartobject.h"

namespace somod {

// Transforms of the model are Eigen's, with column vectors: p' = T * p. Files keep the
// row-vector convention of Open Inventor (translation in the last row); toAffine converts.
using Affine = Eigen::Affine3d;
using Vector = Eigen::Vector3d;

inline Vector toVector(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Vec3 toVec3(const Vector& v) { return {v.x(), v.y(), v.z()}; }

Affine toAffine(const Matrix4& rowVectorMatrix);

// Where an instance stands: a translation and a turn of `yaw` radians about +y.
Affine placement(const Vector& position, double yaw);

// The yaw (radians about +y, 0 facing +z) of a horizontal direction, or `fallback` when
// the direction has no horizontal part.
double yawOf(const Vector& direction, double fallback);
// Whether yawOf takes the direction's own yaw (it has a horizontal part), not the fallback.
bool hasYaw(const Vector& direction);

// An action's movement at parameter t, decomposed once: a matrix action moves its
// translation linearly and its rotation by slerp from the identity (a scale, if any,
// linearly); a rotation action turns by angle * t about its axis through its centre.
class ActionMotion {
public:
    explicit ActionMotion(const Action& action);
    Affine at(double t) const;

private:
    bool rotationAction_ = false;
    bool translationOnly_ = true;
    Vector translation_ = Vector::Zero();
    Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
    Eigen::Matrix3d stretch_ = Eigen::Matrix3d::Identity();
    Vector center_ = Vector::Zero();
    Vector axis_ = Vector::UnitY();
    double angle_ = 0;
};

}  // namespace somod
