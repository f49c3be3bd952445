#include "somod/common/transform.h"

#include <Eigen/SVD>
#include <cmath>

namespace somod {

Affine toAffine(const Matrix4& m)
{
    Eigen::Matrix4d rows;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            rows(r, c) = m.values[static_cast<std::size_t>(r * 4 + c)];
    Affine affine;
    affine.matrix() = rows.transpose();
    // A file may hold a last row other than 0 0 0 1 (the validator warns); keep it affine.
    affine.matrix().row(3) << 0, 0, 0, 1;
    return affine;
}

Affine placement(const Vector& position, double yaw)
{
    Affine affine = Affine::Identity();
    affine.translate(position);
    affine.rotate(Eigen::AngleAxisd(yaw, Vector::UnitY()));
    return affine;
}

bool hasYaw(const Vector& direction)
{
    // hypot(x, z) >= max(|x|, |z|): a component of 2e-9 or more decides without computing it.
    return std::fabs(direction.x()) >= 2e-9 || std::fabs(direction.z()) >= 2e-9 ||
           !(std::hypot(direction.x(), direction.z()) < 1e-9);
}

double yawOf(const Vector& direction, double fallback)
{
    if (!hasYaw(direction))
        return fallback;
    return std::atan2(direction.x(), direction.z());
}

ActionMotion::ActionMotion(const Action& action)
{
    if (action.type == ActionType::Rotation) {
        rotationAction_ = true;
        center_ = toVector(action.center);
        const Vector axis = toVector(action.axis);
        axis_ = axis.norm() > 0 ? Vector(axis.normalized()) : Vector::UnitY();
        angle_ = action.angle;
        return;
    }
    const Affine full = toAffine(action.matrix);
    translation_ = full.translation();
    const Eigen::Matrix3d linear = full.linear();
    if (linear.isIdentity(1e-12))
        return;
    translationOnly_ = false;
    // Polar decomposition: linear = rotation * stretch.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d u = svd.matrixU();
    const Eigen::Matrix3d v = svd.matrixV();
    Eigen::Vector3d sigma = svd.singularValues();
    if ((u * v.transpose()).determinant() < 0) {
        u.col(2) = -u.col(2);
        sigma(2) = -sigma(2);
    }
    rotation_ = Eigen::Quaterniond(Eigen::Matrix3d(u * v.transpose())).normalized();
    stretch_ = v * sigma.asDiagonal() * v.transpose();
}

Affine ActionMotion::at(double t) const
{
    Affine motion = Affine::Identity();
    if (rotationAction_) {
        motion.translate(center_);
        motion.rotate(Eigen::AngleAxisd(angle_ * t, axis_));
        motion.translate(-center_);
        return motion;
    }
    motion.translation() = translation_ * t;
    if (!translationOnly_) {
        const Eigen::Quaterniond turn = Eigen::Quaterniond::Identity().slerp(t, rotation_);
        motion.linear() = turn.toRotationMatrix() *
                          ((1 - t) * Eigen::Matrix3d::Identity() + t * stretch_);
    }
    return motion;
}

}  // namespace somod
