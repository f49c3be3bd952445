#include "somod/runtime/actor/ik.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace somod::runtime::actor {

namespace {

// The root's height is solved for in units of this many mm, so that its Jacobian column is
// of the size of a joint's (mm per radian) and damping treats both alike.
constexpr double rootScale = 500;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

int taskRows(TaskKind kind)
{
    switch (kind) {
    case TaskKind::Frame: return 6;
    case TaskKind::Position: return 3;
    case TaskKind::Direction: return 2;
    }
    return 0;
}

// The rotation vector taking orientation `from` to `to` (world frame): angle * axis.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& to, const Eigen::Matrix3d& from)
{
    const Eigen::AngleAxisd difference(Eigen::Quaterniond(to * from.transpose()).normalized());
    double angle = difference.angle();
    Eigen::Vector3d axis = difference.axis();
    if (angle > 3.14159265358979323846) {
        angle = 2 * 3.14159265358979323846 - angle;
        axis = -axis;
    }
    return axis * angle;
}

// Two unit vectors orthogonal to the unit vector w and to each other.
void orthogonalPair(const Eigen::Vector3d& w, Eigen::Vector3d& b1, Eigen::Vector3d& b2)
{
    const Eigen::Vector3d other = std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    b1 = w.cross(other).normalized();
    b2 = w.cross(b1);
}

}  // namespace

IkSolver::IkSolver(const Skeleton& skeleton) : skeleton_(&skeleton) {}

void IkSolver::configure(std::vector<int> dofs, std::vector<IkTask> tasks, RootHeight root)
{
    const Skeleton& s = *skeleton_;
    for (const int d : dofs)
        if (d < 0 || d >= s.dofCount())
            throw std::invalid_argument("the IK solver was given a degree of freedom the skeleton does not have");
    std::sort(dofs.begin(), dofs.end());
    dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
    root_ = root;
    variables_ = static_cast<int>(dofs.size()) + (root.enabled ? 1 : 0);
    for (const IkTask& task : tasks)
        if (task.joint < 0 || task.joint >= s.jointCount())
            throw std::invalid_argument("an IK task names a joint the skeleton does not have");
    dofs_ = std::move(dofs);
    variableOfDof_.assign(at(s.dofCount()), -1);
    for (std::size_t v = 0; v < dofs_.size(); ++v)
        variableOfDof_[at(dofs_[v])] = static_cast<int>(v);

    // Tasks by priority, stable; order_ maps configure()'s index to the sorted one.
    std::vector<int> sorted(tasks.size());
    std::iota(sorted.begin(), sorted.end(), 0);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](int a, int b) { return tasks[at(a)].priority < tasks[at(b)].priority; });
    tasks_.clear();
    order_.assign(tasks.size(), 0);
    for (std::size_t k = 0; k < sorted.size(); ++k) {
        tasks_.push_back(tasks[at(sorted[k])]);
        order_[at(sorted[k])] = static_cast<int>(k);
    }
    levels_.clear();
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
        if (levels_.empty() || tasks_[at(levels_.back().firstTask)].priority != tasks_[k].priority)
            levels_.push_back(Level{static_cast<int>(k), 0, 0, false});
        Level& level = levels_.back();
        ++level.taskCount;
        level.required = level.required || tasks_[k].required;
        level.rows += taskRows(tasks_[k].kind);
    }

    // The links: every ancestor of a task's joint, in skeleton order (parents first).
    std::vector<std::uint8_t> needed(at(s.jointCount()), 0);
    for (const IkTask& task : tasks_)
        for (int j = task.joint; j >= 0 && !needed[at(j)]; j = s.joint(j).parent)
            needed[at(j)] = 1;
    links_.clear();
    linkOfJoint_.assign(at(s.jointCount()), -1);
    for (int j = 0; j < s.jointCount(); ++j) {
        if (!needed[at(j)])
            continue;
        const int parent = s.joint(j).parent;
        linkOfJoint_[at(j)] = static_cast<int>(links_.size());
        links_.push_back(Link{j, parent < 0 ? -1 : linkOfJoint_[at(parent)], s.firstDof(j),
                              static_cast<int>(s.joint(j).dofs.size())});
    }
    affects_.assign(tasks_.size() * at(variables_), 0);
    for (std::size_t k = 0; k < tasks_.size(); ++k)
        for (std::size_t v = 0; v < dofs_.size(); ++v)
            affects_[k * at(variables_) + v] = s.isAncestor(s.jointOf(dofs_[v]), tasks_[k].joint) ? 1 : 0;

    rotation_.assign(links_.size(), Eigen::Matrix3d::Identity());
    origin_.assign(links_.size(), Eigen::Vector3d::Zero());
    axis_.assign(dofs_.size(), Eigen::Vector3d::Zero());
    pivot_.assign(dofs_.size(), Eigen::Vector3d::Zero());
    jacobians_.assign(levels_.size(), MatrixRN());
    errors_.assign(levels_.size(), VectorR());
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        jacobians_[l].resize(levels_[l].rows, variables_);
        errors_[l].resize(levels_[l].rows);
    }
    angles_.resize(variables_);
    lower_.resize(variables_);
    upper_.resize(variables_);
    for (std::size_t v = 0; v < dofs_.size(); ++v) {
        lower_[static_cast<Eigen::Index>(v)] = s.dof(dofs_[v]).lower;
        upper_[static_cast<Eigen::Index>(v)] = s.dof(dofs_[v]).upper;
    }
    if (root_.enabled) {
        lower_[variables_ - 1] = root_.lower / rootScale;
        upper_[variables_ - 1] = root_.upper / rootScale;
    }
    active_.assign(at(variables_), 1);
    int basisRows = 0, levelRows = 1;
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        if (l + 1 < levels_.size())
            basisRows += levels_[l].rows;
        levelRows = std::max(levelRows, levels_[l].rows);
    }
    basis_.resize(std::max(basisRows, 1), variables_);
    projected_.resize(levelRows, variables_);
    gram_.resize(levelRows, levelRows);
    factor_.resize(levelRows, levelRows);
    residual_.resize(levelRows);
    for (VectorN* v : {&step_, &contribution_, &fixed_, &moved_})
        v->resize(variables_);

    // How each DOF turns: about a signed coordinate axis of its joint (most do), or another.
    dofTurn_.assign(at(s.dofCount()), 0);
    for (int d = 0; d < s.dofCount(); ++d) {
        const Eigen::Vector3d& axis = s.dof(d).axis;
        for (int k = 0; k < 3; ++k)
            if (std::abs(std::abs(axis[k]) - 1) < 1e-15)
                dofTurn_[at(d)] = static_cast<std::int8_t>(axis[k] > 0 ? k + 1 : -(k + 1));
    }
    restRotation_.clear();
    restIdentity_.clear();
    for (const Link& link : links_) {
        const Eigen::Quaterniond& rest = s.joint(link.joint).restRotation;
        restRotation_.push_back(rest.toRotationMatrix());
        restIdentity_.push_back(rest.isApprox(Eigen::Quaterniond::Identity(), 1e-15) ? 1 : 0);
    }
}

namespace {

// r = r * R(axis k, angle), k = 0, 1, 2 for x, y, z: two columns change.
void turnAbout(Eigen::Matrix3d& r, int k, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const Eigen::Vector3d ca = r.col(a), cb = r.col(b);
    r.col(a) = c * ca + s * cb;
    r.col(b) = c * cb - s * ca;
}

}  // namespace

void IkSolver::forward(const Pose& pose, double height)
{
    const Skeleton& s = *skeleton_;
    if (root_.enabled) {
        rootRotation_ = root_.standing.linear();
        rootOrigin_ = root_.standing.translation() + Eigen::Vector3d(0, height, 0);
    } else {
        rootRotation_ = pose.root.linear();
        rootOrigin_ = pose.root.translation();
    }
    for (std::size_t l = 0; l < links_.size(); ++l) {
        const Link& link = links_[l];
        const Joint& joint = s.joint(link.joint);
        const Eigen::Matrix3d& parentRotation = link.parent < 0 ? rootRotation_ : rotation_[at(link.parent)];
        const Eigen::Vector3d& parentOrigin = link.parent < 0 ? rootOrigin_ : origin_[at(link.parent)];
        origin_[l].noalias() = parentRotation * joint.offset;
        origin_[l] += parentOrigin;
        Eigen::Matrix3d& r = rotation_[l];
        if (restIdentity_[l])
            r = parentRotation;
        else
            r.noalias() = parentRotation * restRotation_[l];
        for (int k = 0; k < link.dofCount; ++k) {
            const int d = link.firstDof + k;
            const int v = variableOfDof_[at(d)];
            const double angle = v >= 0 ? angles_[v] : pose.angles[d];
            const int turn = dofTurn_[at(d)];
            if (v >= 0) {
                axis_[at(v)] = turn > 0 ? Eigen::Vector3d(r.col(turn - 1))
                               : turn < 0 ? Eigen::Vector3d(-r.col(-turn - 1))
                                          : Eigen::Vector3d(r * joint.dofs[at(k)].axis);
                pivot_[at(v)] = origin_[l];
            }
            if (angle == 0)
                continue;
            if (turn != 0)
                turnAbout(r, std::abs(turn) - 1, turn > 0 ? angle : -angle);
            else
                r = r * Eigen::AngleAxisd(angle, joint.dofs[at(k)].axis).toRotationMatrix();
        }
    }
}

bool IkSolver::levelRows(const Level& level, double height, MatrixRN& jacobian, VectorR& error, IkResult& result)
{
    const int dofVariables = static_cast<int>(dofs_.size());
    const double scale = options_.orientationScale;
    bool within = true;
    Eigen::Index row = 0;
    for (int k = level.firstTask; k < level.firstTask + level.taskCount; ++k) {
        const IkTask& task = tasks_[at(k)];
        const std::uint8_t* affects = &affects_[at(k) * at(variables_)];
        const int link = linkOfJoint_[at(task.joint)];
        const Eigen::Matrix3d& r = rotation_[at(link)];
        const Eigen::Vector3d point = origin_[at(link)] + r * task.local.translation();
        const Eigen::Vector3d rise(0, task.followsRoot ? height : 0, 0);
        const bool rootMoves = root_.enabled && !task.followsRoot;

        if (task.kind == TaskKind::Frame || task.kind == TaskKind::Position) {
            Eigen::Vector3d e = task.target.translation() + rise - point;
            const double distance = e.norm();
            if (task.required) {
                result.positionError = std::max(result.positionError, distance);
                within = within && distance <= options_.positionTolerance;
            }
            const double largest = task.required ? options_.maxPositionError : options_.maxPostureError;
            if (distance > largest)
                e *= largest / distance;
            error.segment<3>(row) = e;
            for (int v = 0; v < dofVariables; ++v)
                jacobian.block<3, 1>(row, v) =
                    affects[v] ? Eigen::Vector3d(axis_[at(v)].cross(point - pivot_[at(v)])) : Eigen::Vector3d::Zero();
            if (root_.enabled)
                jacobian.block<3, 1>(row, variables_ - 1) =
                    rootMoves ? Eigen::Vector3d(0, rootScale, 0) : Eigen::Vector3d(Eigen::Vector3d::Zero());
            row += 3;
        }
        if (task.kind == TaskKind::Frame) {
            const Eigen::Vector3d e = rotationError(task.target.linear(), r * task.local.linear());
            const double angle = e.norm();
            if (task.required) {
                result.angleError = std::max(result.angleError, angle);
                within = within && angle <= options_.angleTolerance;
            }
            error.segment<3>(row) = scale * e;
            if (!task.required && scale * angle > options_.maxPostureError)
                error.segment<3>(row) *= options_.maxPostureError / (scale * angle);
            for (int v = 0; v < dofVariables; ++v)
                jacobian.block<3, 1>(row, v) = affects[v] ? Eigen::Vector3d(scale * axis_[at(v)]) : Eigen::Vector3d::Zero();
            if (root_.enabled)
                jacobian.block<3, 1>(row, variables_ - 1).setZero();
            row += 3;
        }
        if (task.kind == TaskKind::Direction) {
            const Eigen::Vector3d a = (r * task.localAxis).normalized();
            const Eigen::Vector3d w = task.worldAxis.normalized();
            const Eigen::Vector3d e = a.cross(w);  // turning a about e (by asin |e|) brings it onto w
            const double angle = std::atan2(e.norm(), a.dot(w));
            if (task.required) {
                result.angleError = std::max(result.angleError, angle);
                within = within && angle <= options_.angleTolerance;
            }
            Eigen::Vector3d b1, b2;
            orthogonalPair(w, b1, b2);
            const Eigen::Vector3d turn = e.norm() > 1e-12 ? Eigen::Vector3d(e.normalized() * angle) : Eigen::Vector3d::Zero();
            const double shrink = !task.required && scale * angle > options_.maxPostureError
                                      ? options_.maxPostureError / (scale * angle) : 1.0;
            error[row] = shrink * scale * b1.dot(turn);
            error[row + 1] = shrink * scale * b2.dot(turn);
            for (int v = 0; v < dofVariables; ++v) {
                jacobian(row, v) = affects[v] ? scale * b1.dot(axis_[at(v)]) : 0.0;
                jacobian(row + 1, v) = affects[v] ? scale * b2.dot(axis_[at(v)]) : 0.0;
            }
            if (root_.enabled) {
                jacobian(row, variables_ - 1) = 0;
                jacobian(row + 1, variables_ - 1) = 0;
            }
            row += 2;
        }
    }
    return within;
}

namespace {

// Cholesky factor of the leading m x m block of g, in place (lower triangle). The matrices
// here are small (m <= 24) and positive definite (damped).
void cholesky(Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> g, Eigen::Index m)
{
    for (Eigen::Index j = 0; j < m; ++j) {
        double d = g(j, j);
        for (Eigen::Index k = 0; k < j; ++k)
            d -= g(j, k) * g(j, k);
        const double root = std::sqrt(std::max(d, 1e-300));
        g(j, j) = root;
        for (Eigen::Index i = j + 1; i < m; ++i) {
            double v = g(i, j);
            for (Eigen::Index k = 0; k < j; ++k)
                v -= g(i, k) * g(j, k);
            g(i, j) = v / root;
        }
    }
}

}  // namespace

void IkSolver::solveStep(VectorN& step, double postureGain)
{
    // Each level is solved in the null space of the levels above it. The row spaces of the
    // levels' projected Jacobians are mutually orthogonal, so the projection is kept as an
    // orthonormal basis of them (basis_, one block of rows per level: L^-1 X with
    // X X^T + epsilon = L L^T): a level's projected Jacobian is J - (J basis^T) basis. The
    // Jacobians are row-major and every product below runs along contiguous rows.
    const Eigen::Index n = variables_;
    const double epsilon = 1e-6;
    const int dofVariables = static_cast<int>(dofs_.size());
    fixed_.setZero(n);
    std::fill(active_.begin(), active_.end(), std::uint8_t{1});
    for (int pass = 0;; ++pass) {
        step.setZero(n);
        Eigen::Index rows = 0;
        for (std::size_t l = 0; l < levels_.size(); ++l) {
            const MatrixRN& j = jacobians_[l];
            const Eigen::Index m = j.rows();
            projected_.topRows(m) = j;
            for (Eigen::Index v = 0; v < n; ++v)
                if (!active_[at(static_cast<int>(v))])
                    projected_.col(v).setZero();
            for (Eigen::Index i = 0; i < m; ++i)
                for (Eigen::Index k = 0; k < rows; ++k)
                    projected_.row(i) -= j.row(i).dot(basis_.row(k)) * basis_.row(k);
            moved_ = step + fixed_;
            for (Eigen::Index i = 0; i < m; ++i)
                residual_[i] = errors_[l][i] - j.row(i).dot(moved_.transpose());
            if (!levels_[l].required)
                residual_.head(m) *= postureGain;
            double largest = 0;
            for (Eigen::Index i = 0; i < m; ++i)
                for (Eigen::Index k = 0; k <= i; ++k) {
                    gram_(i, k) = projected_.row(i).dot(projected_.row(k));
                    largest = std::max(largest, gram_(i, k));
                }
            if (!(largest > 1e-12))
                continue;  // nothing left to move this level
            // Damping in proportion to the error, up to `damping`: a step never exceeds
            // 1 / (2 * damping per mm) radians however singular the Jacobian, and close to the
            // target the step is nearly Gauss-Newton's, so the last millimetre takes one step.
            const double lambda = std::clamp(options_.dampingPerMm * errors_[l].norm(), 1e-3, options_.damping);
            factor_.topLeftCorner(m, m) = gram_.topLeftCorner(m, m);
            factor_.topLeftCorner(m, m).diagonal().array() += lambda * lambda;
            cholesky(factor_, m);
            // y = (X X^T + lambda^2)^-1 residual, then the contribution X^T y.
            for (Eigen::Index i = 0; i < m; ++i) {
                double v = residual_[i];
                for (Eigen::Index k = 0; k < i; ++k)
                    v -= factor_(i, k) * residual_[k];
                residual_[i] = v / factor_(i, i);
            }
            for (Eigen::Index i = m; i-- > 0;) {
                double v = residual_[i];
                for (Eigen::Index k = i + 1; k < m; ++k)
                    v -= factor_(k, i) * residual_[k];
                residual_[i] = v / factor_(i, i);
            }
            contribution_.setZero(n);
            for (Eigen::Index i = 0; i < m; ++i)
                contribution_ += residual_[i] * projected_.row(i).transpose();
            // Each iteration's step stays small (the linearisation holds): a lower level
            // gets what the levels above it left of the step, so it never slows them down.
            double ratio = 1;
            for (Eigen::Index v = 0; v < n; ++v) {
                const double limit = v < dofVariables ? options_.maxAngleStep : options_.maxHeightStep / rootScale;
                const double room = limit - std::abs(step[v]);
                if (std::abs(contribution_[v]) > room)
                    ratio = std::max(ratio, std::abs(contribution_[v]) / std::max(room, 1e-3 * limit));
            }
            step.noalias() += contribution_ / ratio;
            if (l + 1 < levels_.size()) {
                factor_.topLeftCorner(m, m) = gram_.topLeftCorner(m, m);
                factor_.topLeftCorner(m, m).diagonal().array() += epsilon;
                cholesky(factor_, m);
                for (Eigen::Index i = 0; i < m; ++i) {
                    auto row = basis_.row(rows + i);
                    row = projected_.row(i);
                    for (Eigen::Index k = 0; k < i; ++k)
                        row -= factor_(i, k) * basis_.row(rows + k);
                    row /= factor_(i, i);
                }
                rows += m;
            }
        }
        bool clamped = false;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (!active_[at(static_cast<int>(v))])
                continue;
            const double next = angles_[v] + step[v];
            if (next > upper_[v] || next < lower_[v]) {
                fixed_[v] = std::clamp(next, lower_[v], upper_[v]) - angles_[v];
                step[v] = 0;
                active_[at(static_cast<int>(v))] = 0;
                clamped = true;
            }
        }
        if (!clamped || pass + 1 >= options_.limitPasses)
            break;
    }
    step += fixed_;
}

IkResult IkSolver::solve(Pose& pose)
{
    const int dofVariables = static_cast<int>(dofs_.size());
    for (int v = 0; v < dofVariables; ++v)
        angles_[v] = std::clamp(pose.angles[dofs_[at(v)]], lower_[v], upper_[v]);
    double height = 0;
    if (root_.enabled) {
        height = std::clamp(pose.root.translation().y() - root_.standing.translation().y(), root_.lower, root_.upper);
        angles_[variables_ - 1] = height / rootScale;
    }
    IkResult result;
    VectorN& step = step_;
    for (;;) {
        forward(pose, height);
        result.positionError = 0;
        result.angleError = 0;
        bool within = true;
        for (std::size_t l = 0; l < levels_.size(); ++l)
            within = levelRows(levels_[l], height, jacobians_[l], errors_[l], result) && within;
        result.converged = within;
        if ((within && result.iterations >= options_.minIterations) || result.iterations >= options_.maxIterations)
            break;
        // Posture levels (no required task) count less with each iteration of a solve, so that
        // the required tasks settle to their tolerance within the frame; the posture improves
        // from frame to frame.
        solveStep(step, std::ldexp(1.0, -result.iterations));
        angles_ += step;
        // Rounding must not leave a DOF past its limit.
        angles_ = angles_.cwiseMax(lower_).cwiseMin(upper_);
        if (root_.enabled)
            height = angles_[variables_ - 1] * rootScale;
        ++result.iterations;
    }
    for (int v = 0; v < dofVariables; ++v)
        pose.angles[dofs_[at(v)]] = angles_[v];
    if (root_.enabled) {
        pose.root = root_.standing;
        pose.root.translation().y() += height;
    }
    return result;
}

Eigen::Isometry3d IkSolver::effector(int i) const
{
    const IkTask& task = tasks_[at(order_[at(i)])];
    const int link = linkOfJoint_[at(task.joint)];
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = rotation_[at(link)];
    frame.translation() = origin_[at(link)];
    return frame * task.local;
}

}  // namespace somod::runtime::actor
