#include "somod/runtime/actor/ik.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace somod::runtime::actor {

namespace {

// The root's height is solved for in units of this many mm, so that its Jacobian column is
// of the size of a joint's (mm per radian) and damping treats both alike.
constexpr double rootScale = 500;

// Below this error of the first level (its rows, mm) an iteration may reuse the last step's
// Jacobian (IkSolver::solveChord).
constexpr double chordError = 1.0;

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
    const Eigen::Matrix3d r = to * from.transpose();
    // Below a small angle (the last iterations of a solve) from the skew part of r, which is
    // 2 sin(angle) axis: angle / sin(angle) = asin(s) / s = 1 + s^2 / 6 + 3 s^4 / 40 + ...,
    // s = sin(angle), within 1e-13 for s < 0.01.
    const Eigen::Vector3d skew(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    const double s2 = 0.25 * skew.squaredNorm();
    if (s2 < 1e-4 && r.trace() > 1)
        return (0.5 * (1 + s2 * (1.0 / 6 + s2 * (3.0 / 40)))) * skew;
    const Eigen::AngleAxisd difference(Eigen::Quaterniond(r).normalized());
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
    forwardKnown_ = false;
    chordReady_ = false;
    held_.assign(at(variables_), 0);
    forwardAngles_.resize(variables_);
    forwardPose_.resize(s.dofCount());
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
    carriedDofs_.assign(at(variables_), 0);
    woodbury_.resize(levelRows, variables_);
    small_.resize(variables_, variables_);
    carriedStep_.resize(variables_);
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

// The sine and cosine of x, within an ulp of std::sin and std::cos for |x| < 4 (a joint's
// angles), in a quarter of glibc's sincos: x reduced by the nearest multiple of pi / 2
// (Cody and Waite, pi / 2 in two parts) and fdlibm's minimax polynomials on [-pi/4, pi/4].
void sinCos(double x, double& sine, double& cosine)
{
    if (!(std::abs(x) < 4.0)) {
        sine = std::sin(x);
        cosine = std::cos(x);
        return;
    }
    constexpr double round = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
    const double k = (x * 0.63661977236758134308 + round) - round;
    const double r = (x - k * 1.57079632673412561417e+00) - k * 6.07710050650619224932e-11;
    const double z = r * r;
    const double s =
        r + r * z *
                (-1.66666666666666324348e-01 +
                 z * (8.33333333332248946124e-03 +
                      z * (-1.98412698298579493134e-04 +
                           z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
    const double hz = 0.5 * z, w = 1.0 - hz;
    const double c =
        w + (((1.0 - w) - hz) +
             z * z *
                 (4.16666666666666019037e-02 +
                  z * (-1.38888888888741095749e-03 +
                       z * (2.48015872894767294178e-05 +
                            z * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))))));
    switch (static_cast<int>(k) & 3) {
    case 0: sine = s; cosine = c; break;
    case 1: sine = c; cosine = -s; break;
    case 2: sine = -s; cosine = -c; break;
    default: sine = -c; cosine = s; break;
    }
}

// r = r * R(axis k, angle), k = 0, 1, 2 for x, y, z: two columns change.
void turnAbout(Eigen::Matrix3d& r, int k, double angle)
{
    double c, s;
    sinCos(angle, s, c);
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

bool IkSolver::levelRows(const Level& level, double height, VectorR& error, IkResult& result)
{
    const double scale = options_.orientationScale;
    bool within = true;
    Eigen::Index row = 0;
    for (int k = level.firstTask; k < level.firstTask + level.taskCount; ++k) {
        const IkTask& task = tasks_[at(k)];
        const int link = linkOfJoint_[at(task.joint)];
        const Eigen::Matrix3d& r = rotation_[at(link)];
        const Eigen::Vector3d point = origin_[at(link)] + r * task.local.translation();
        const Eigen::Vector3d rise(0, task.followsRoot ? height : 0, 0);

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
            row += 2;
        }
    }
    return within;
}

void IkSolver::levelJacobian(const Level& level, MatrixRN& jacobian) const
{
    const int dofVariables = static_cast<int>(dofs_.size());
    const double scale = options_.orientationScale;
    Eigen::Index row = 0;
    for (int k = level.firstTask; k < level.firstTask + level.taskCount; ++k) {
        const IkTask& task = tasks_[at(k)];
        const std::uint8_t* affects = &affects_[at(k) * at(variables_)];
        const int link = linkOfJoint_[at(task.joint)];
        const Eigen::Matrix3d& r = rotation_[at(link)];
        if (task.kind == TaskKind::Frame || task.kind == TaskKind::Position) {
            const Eigen::Vector3d point = origin_[at(link)] + r * task.local.translation();
            for (int v = 0; v < dofVariables; ++v)
                jacobian.block<3, 1>(row, v) =
                    affects[v] ? Eigen::Vector3d(axis_[at(v)].cross(point - pivot_[at(v)])) : Eigen::Vector3d::Zero();
            if (root_.enabled)
                jacobian.block<3, 1>(row, variables_ - 1) = root_.enabled && !task.followsRoot
                                                                ? Eigen::Vector3d(0, rootScale, 0)
                                                                : Eigen::Vector3d(Eigen::Vector3d::Zero());
            row += 3;
        }
        if (task.kind == TaskKind::Frame) {
            for (int v = 0; v < dofVariables; ++v)
                jacobian.block<3, 1>(row, v) = affects[v] ? Eigen::Vector3d(scale * axis_[at(v)]) : Eigen::Vector3d::Zero();
            if (root_.enabled)
                jacobian.block<3, 1>(row, variables_ - 1).setZero();
            row += 3;
        }
        if (task.kind == TaskKind::Direction) {
            const Eigen::Vector3d w = task.worldAxis.normalized();
            Eigen::Vector3d b1, b2;
            orthogonalPair(w, b1, b2);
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

// x = L^-1 x and x = L^-T x for the lower triangle L of the leading m x m block of l.
void solveLower(const Eigen::MatrixXd& l, Eigen::VectorXd& x, Eigen::Index m)
{
    for (Eigen::Index i = 0; i < m; ++i) {
        double v = x[i];
        for (Eigen::Index k = 0; k < i; ++k)
            v -= l(i, k) * x[k];
        x[i] = v / l(i, i);
    }
}

void solveLowerTransposed(const Eigen::MatrixXd& l, Eigen::VectorXd& x, Eigen::Index m)
{
    for (Eigen::Index i = m; i-- > 0;) {
        double v = x[i];
        for (Eigen::Index k = i + 1; k < m; ++k)
            v -= l(k, i) * x[k];
        x[i] = v / l(i, i);
    }
}

}  // namespace

bool IkSolver::carriedIn(const MatrixRN& j, Eigen::Index m, int carried)
{
    // residual_ holds z = L^-1 r for the first level's factor L of X X^T + lambda^2 I, X its
    // Jacobian without the carried columns U. With them in, the step's carried components are
    // U^T (X X^T + U U^T + lambda^2 I)^-1 r = (I + W^T W)^-1 W^T z, W = L^-1 U.
    const Eigen::Index k = carried;
    for (Eigen::Index c = 0; c < k; ++c) {
        const Eigen::Index v = carriedDofs_[at(static_cast<int>(c))];
        for (Eigen::Index i = 0; i < m; ++i) {
            double w = j(i, v);
            for (Eigen::Index q = 0; q < i; ++q)
                w -= factor_(i, q) * woodbury_(q, c);
            woodbury_(i, c) = w / factor_(i, i);
        }
    }
    for (Eigen::Index a = 0; a < k; ++a) {
        double b = 0;
        for (Eigen::Index i = 0; i < m; ++i)
            b += woodbury_(i, a) * residual_[i];
        carriedStep_[a] = b;
        for (Eigen::Index c = 0; c <= a; ++c) {
            double g = a == c ? 1.0 : 0.0;
            for (Eigen::Index i = 0; i < m; ++i)
                g += woodbury_(i, a) * woodbury_(i, c);
            small_(a, c) = g;
        }
    }
    cholesky(small_, k);
    solveLower(small_, carriedStep_, k);
    solveLowerTransposed(small_, carriedStep_, k);
    for (Eigen::Index a = 0; a < k; ++a) {
        const int side = held_[at(carriedDofs_[at(static_cast<int>(a))])];
        if (!(side > 0 ? carriedStep_[a] > 0 : carriedStep_[a] < 0))
            return false;
    }
    return true;
}

bool IkSolver::solveChord(VectorN& step)
{
    // Close to the target (the last fraction of a millimetre) a step with the last step's
    // Jacobian (the chord method) does as well as one with a new Jacobian: its Gram matrix and
    // DOFs on limits are kept, only the damping follows the error. Not for several levels, nor
    // when the step would cross a limit or grow large: then a full step.
    const Level& level = levels_[0];
    const Eigen::Index m = level.rows, n = variables_;
    const double error = errors_[0].norm();
    if (!level.required || !(error < chordError))
        return false;
    const double lambda = std::clamp(options_.dampingPerMm * error, 1e-3, options_.damping);
    factor_.topLeftCorner(m, m) = gram_.topLeftCorner(m, m);
    factor_.topLeftCorner(m, m).diagonal().array() += lambda * lambda;
    cholesky(factor_, m);
    residual_.head(m) = errors_[0];
    solveLower(factor_, residual_, m);
    solveLowerTransposed(factor_, residual_, m);
    step.setZero(n);
    for (Eigen::Index i = 0; i < m; ++i)
        step += residual_[i] * projected_.row(i).transpose();
    const int dofVariables = static_cast<int>(dofs_.size());
    for (Eigen::Index v = 0; v < n; ++v) {
        const double limit = v < dofVariables ? options_.maxAngleStep : options_.maxHeightStep / rootScale;
        const double next = angles_[v] + step[v];
        if (std::abs(step[v]) > limit || next > upper_[v] || next < lower_[v])
            return false;
    }
    return true;
}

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
    // A DOF the last step left on a limit starts out of the solution (carried), so that the
    // first pass need not find it again. It stays out if the first level's step with it in
    // would push it further onto its limit, as the clamping below would have found; that step
    // follows from the first pass's factor by a low-rank update (Woodbury). If any would move
    // off its limit, the step is solved again with every DOF in, as without carrying.
    int carried = 0;
    for (Eigen::Index v = 0; v < n; ++v) {
        const bool held = held_[at(static_cast<int>(v))] != 0;
        active_[at(static_cast<int>(v))] = held ? 0 : 1;
        if (held)
            carriedDofs_[at(carried++)] = static_cast<int>(v);
    }
    bool restart = false, anyFixed = false;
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
            if (l == 0 && !anyFixed) {
                residual_.head(m) = errors_[l];  // nothing has moved yet
            } else {
                moved_ = step + fixed_;
                for (Eigen::Index i = 0; i < m; ++i)
                    residual_[i] = errors_[l][i] - j.row(i).dot(moved_.transpose());
            }
            if (!levels_[l].required)
                residual_.head(m) *= postureGain;
            // The largest entry of a Gram matrix is on its diagonal.
            double largest = 0;
            for (Eigen::Index i = 0; i < m; ++i) {
                for (Eigen::Index k = 0; k <= i; ++k)
                    gram_(i, k) = projected_.row(i).dot(projected_.row(k));
                largest = std::max(largest, gram_(i, i));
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
            solveLower(factor_, residual_, m);
            if (pass == 0 && l == 0 && carried > 0 && !carriedIn(j, m, carried)) {
                restart = true;
                break;
            }
            solveLowerTransposed(factor_, residual_, m);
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
        if (restart) {
            restart = false;
            carried = 0;
            std::fill(active_.begin(), active_.end(), std::uint8_t{1});
            pass = -1;
            continue;
        }
        bool clamped = false;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (!active_[at(static_cast<int>(v))])
                continue;
            const double next = angles_[v] + step[v];
            if (next > upper_[v] || next < lower_[v]) {
                fixed_[v] = std::clamp(next, lower_[v], upper_[v]) - angles_[v];
                anyFixed = true;
                step[v] = 0;
                active_[at(static_cast<int>(v))] = 0;
                clamped = true;
            }
        }
        if (!clamped || pass + 1 >= options_.limitPasses) {
            // The last pass's Gram matrix and projected Jacobian hold for its DOFs.
            chordReady_ = !clamped && levels_.size() == 1;
            break;
        }
    }
    for (Eigen::Index v = 0; v < n; ++v)
        held_[at(static_cast<int>(v))] = static_cast<std::int8_t>(
            active_[at(static_cast<int>(v))] ? 0 : 2 * (angles_[v] + fixed_[v]) > lower_[v] + upper_[v] ? 1 : -1);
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
    // The last solve's final forward kinematics hold for this one's start when it starts where
    // that one ended (warm start from the pose it left): the same angles, root and height.
    const auto same = [](const double* a, const double* b, Eigen::Index count) {
        return std::memcmp(a, b, static_cast<std::size_t>(count) * sizeof(double)) == 0;
    };
    bool known = forwardKnown_ && same(&height, &forwardHeight_, 1) && same(angles_.data(), forwardAngles_.data(), variables_) &&
                 pose.angles.size() == forwardPose_.size() && same(pose.angles.data(), forwardPose_.data(), pose.angles.size()) &&
                 (root_.enabled || same(pose.root.data(), forwardRoot_.data(), 16));
    if (!known)
        std::fill(held_.begin(), held_.end(), std::int8_t{0});
    chordReady_ = false;
    for (;;) {
        if (!known)
            forward(pose, height);
        known = false;
        result.positionError = 0;
        result.angleError = 0;
        bool within = true;
        for (std::size_t l = 0; l < levels_.size(); ++l)
            within = levelRows(levels_[l], height, errors_[l], result) && within;
        result.converged = within;
        if ((within && result.iterations >= options_.minIterations) || result.iterations >= options_.maxIterations)
            break;
        if (!(chordReady_ && solveChord(step))) {
            // The Jacobians only for a step (not for the pose the solve ends in).
            for (std::size_t l = 0; l < levels_.size(); ++l)
                levelJacobian(levels_[l], jacobians_[l]);
            // Posture levels (no required task) count less with each iteration of a solve, so
            // that the required tasks settle to their tolerance within the frame; the posture
            // improves from frame to frame.
            solveStep(step, std::ldexp(1.0, -result.iterations));
        }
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
    forwardKnown_ = true;
    forwardHeight_ = height;
    forwardAngles_ = angles_;
    forwardPose_ = pose.angles;
    forwardRoot_ = pose.root;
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
