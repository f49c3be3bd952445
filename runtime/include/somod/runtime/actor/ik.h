#pragma once

// Prioritised damped-least-squares inverse kinematics (thesis 5.4.1 after Baerlocher 1998;
// docs/ik.md). Tasks are grouped by priority; each level is solved in the null space of the
// levels above it, so a lower-priority task (keep the spine straight) never disturbs a higher
// one (the hand, the planted feet). Joint limits are never exceeded: a step that would cross a
// limit clamps that DOF onto it, takes it out of the solution for the iteration and solves the
// others again. configure() allocates; solve() does not.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "somod/runtime/actor/skeleton.h"

namespace somod::runtime::actor {

enum class TaskKind : std::uint8_t {
    Frame,      // the effector's position and orientation (6 rows)
    Position,   // the effector's position (3 rows)
    Direction,  // a joint axis kept along a world direction, free to turn about it (2 rows)
};

// One task: a frame fixed on `joint` (`local`, in the joint's frame) that should reach
// `target` (world). For Direction, the joint's `localAxis` should point along `worldAxis`.
struct IkTask {
    TaskKind kind = TaskKind::Frame;
    int joint = -1;
    int priority = 0;  // 0 is the highest; tasks of one priority are solved together
    // Whether the solve converges only when this task is within tolerance (the hand, the feet);
    // a posture task (spine straight) is not required: it is served as far as the others allow.
    bool required = true;
    // A posture task whose target rides with the root's vertical movement (the spine's place
    // is kept relative to the pelvis while knee flexion lowers it).
    bool followsRoot = false;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    Eigen::Vector3d localAxis = Eigen::Vector3d::UnitY();
    Eigen::Vector3d worldAxis = Eigen::Vector3d::UnitY();
};

// The root's vertical freedom (knee flexion): the root may move along world y between
// `lower` and `upper` mm from `standing`, the placement it has standing straight.
struct RootHeight {
    bool enabled = false;
    Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
    double lower = -600;
    double upper = 0;
};

struct IkOptions {
    int maxIterations = 30;
    int minIterations = 1;              // posture tasks improve a little every frame
    double positionTolerance = 0.01;    // mm, for required tasks
    double angleTolerance = 1e-4;       // radians, for required tasks
    double damping = 20;                // the largest lambda, in the units of the scaled rows (mm)
    double dampingPerMm = 2;            // lambda per mm of a level's error, up to `damping`
    double orientationScale = 300;      // mm per radian: weighs orientation rows against position
    double maxAngleStep = 0.3;          // radians per DOF per iteration
    double maxHeightStep = 60;          // mm per iteration for the root
    double maxPositionError = 150;      // mm per iteration: a far target is approached, not jumped to
    double maxPostureError = 20;        // the same for tasks not required (scaled rows, mm)
    int limitPasses = 6;                // re-solves after clamping DOFs on their limits
};

struct IkResult {
    int iterations = 0;
    bool converged = false;
    double positionError = 0;  // mm, the largest over required tasks
    double angleError = 0;     // radians, the largest over required tasks
};

class IkSolver {
public:
    explicit IkSolver(const Skeleton& skeleton);

    // The problem: the DOFs that move (others keep the pose's angles), the tasks, the root.
    // Throws std::invalid_argument for a bad DOF or joint. Sizes every buffer solve() uses.
    void configure(std::vector<int> dofs, std::vector<IkTask> tasks, RootHeight root = {});
    // The tasks in the order given to configure(); change targets between solves, not kinds
    // or joints.
    IkTask& task(int i) { return tasks_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])]; }
    int taskCount() const { return static_cast<int>(tasks_.size()); }
    IkOptions& options() { return options_; }
    const std::vector<int>& dofs() const { return dofs_; }

    // Moves `pose` (warm start: from its current angles) towards the tasks. The pose's angles
    // of the configured DOFs stay within their limits; with a RootHeight, pose.root moves
    // vertically only.
    IkResult solve(Pose& pose);

    // The current world frame of task i's effector (after solve: for the solved pose).
    Eigen::Isometry3d effector(int i) const;

private:
    // Row-major: every product in solveStep runs along contiguous rows. Sized by configure().
    using MatrixRN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    using MatrixRR = Eigen::MatrixXd;
    using VectorN = Eigen::VectorXd;
    using VectorR = Eigen::VectorXd;

    struct Link {
        int joint;       // in the skeleton
        int parent;      // in links_, -1 for the root
        int firstDof;    // in the skeleton
        int dofCount;
    };
    struct Level {
        int firstTask, taskCount, rows;
        bool required;  // whether any of its tasks is
    };

    void forward(const Pose& pose, double height);
    // The level's error rows; returns whether its required tasks are within tolerance, and
    // raises the error figures.
    bool levelRows(const Level& level, double height, VectorR& error, IkResult& result);
    // The level's Jacobian rows at the pose forward() computed.
    void levelJacobian(const Level& level, MatrixRN& jacobian) const;
    void solveStep(VectorN& step, double postureGain);
    // A step with the last step's Gram matrix (one level, close to the target); false if it
    // cannot be taken.
    bool solveChord(VectorN& step);
    // Whether the first level's step with the carried DOFs in would push each further onto
    // its limit (after the triangular solve L^-1 r of the pass without them).
    bool carriedIn(const MatrixRN& jacobian, Eigen::Index rows, int carried);

    const Skeleton* skeleton_;
    IkOptions options_;
    std::vector<int> dofs_;
    std::vector<int> variableOfDof_;   // per skeleton DOF: its variable, or -1
    std::vector<IkTask> tasks_;        // sorted by priority (stable)
    std::vector<int> order_;           // tasks_ index of configure()'s i-th task
    std::vector<Level> levels_;
    std::vector<Link> links_;
    std::vector<int> linkOfJoint_;     // per skeleton joint: its link, or -1
    std::vector<std::uint8_t> affects_;  // task x variable: whether the variable moves the task's joint
    RootHeight root_;
    int variables_ = 0;                // dofs_.size() + (root height ? 1 : 0)

    // Per solve, preallocated.
    std::vector<Eigen::Matrix3d> rotation_;
    std::vector<Eigen::Vector3d> origin_;
    std::vector<Eigen::Vector3d> axis_;     // per variable DOF, world
    std::vector<Eigen::Vector3d> pivot_;
    std::vector<MatrixRN> jacobians_;       // per level
    std::vector<VectorR> errors_;
    VectorN angles_, lower_, upper_;
    std::vector<std::uint8_t> active_;
    std::vector<std::int8_t> held_;           // per variable: +1 / -1 on its upper / lower limit after the last step
    std::vector<std::int8_t> dofTurn_;        // per skeleton DOF: +-1..3 for a signed x, y, z axis, 0 another
    std::vector<Eigen::Matrix3d> restRotation_;  // per link
    std::vector<std::uint8_t> restIdentity_;     // per link: whether its rest rotation is the identity
    MatrixRN basis_;
    MatrixRN projected_;
    MatrixRR gram_, factor_;
    VectorR residual_;
    std::vector<int> carriedDofs_;            // the variables a step starts without (held_)
    MatrixRR woodbury_, small_;
    VectorN carriedStep_;
    VectorN step_, contribution_, fixed_, moved_;
    Eigen::Matrix3d rootRotation_;
    Eigen::Vector3d rootOrigin_;
    // What the frames above were computed for at the end of the last solve: a solve that starts
    // there (a warm start from the pose the last one left) does not compute them again.
    bool forwardKnown_ = false;
    bool chordReady_ = false;  // whether gram_ and projected_ hold the last step's, one level
    double forwardHeight_ = 0;
    VectorN forwardAngles_;
    Eigen::VectorXd forwardPose_;
    Eigen::Isometry3d forwardRoot_ = Eigen::Isometry3d::Identity();
};

}  // namespace somod::runtime::actor
