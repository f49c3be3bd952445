#include "somod/runtime/actor/pushaction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace somod::runtime::actor {

namespace {

constexpr double pi = 3.14159265358979323846;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
    return Eigen::AngleAxisd(Eigen::Quaterniond(a * b.transpose()).normalized()).angle();
}

// A target's rotation; a matrix read from a file with a few decimals is not quite orthonormal.
Eigen::Quaterniond rotationOf(const Eigen::Isometry3d& frame)
{
    return Eigen::Quaterniond(frame.linear()).normalized();
}

}  // namespace

PushAction::PushAction(const Skeleton& skeleton, const HumanoidRoles& roles, PushOptions options)
    : skeleton_(&skeleton), roles_(roles), options_(options), solver_(skeleton),
      legSolvers_{IkSolver(skeleton), IkSolver(skeleton)}, look_(skeleton, roles, options.lookDegreesPerFrame)
{
    solver_.options() = options_.ik;
}

Eigen::Isometry3d PushAction::handNow(const Pose& pose)
{
    skeleton_->forward(pose.root, pose.angles, world_);
    return world_[at(roles_.wrist[at(handSide_)])] * roles_.hand[at(handSide_)];
}

double PushAction::restingHandHeight(const Pose& pose, int hand) const
{
    std::vector<Eigen::Isometry3d> world;
    skeleton_->forward(pose.root, Eigen::VectorXd::Zero(skeleton_->dofCount()), world);
    return (world[at(roles_.wrist[at(hand)])] * roles_.hand[at(hand)]).translation().y();
}

void PushAction::start(const Pose& pose, int hand, const Eigen::Isometry3d& target)
{
    if (hand < 0 || hand > 1 || roles_.wrist[at(hand)] < 0 || roles_.spineBase < 0)
        throw std::invalid_argument("the push action needs a skeleton with a spine and that hand");
    handSide_ = hand;
    const auto side = at(hand);
    const Skeleton& s = *skeleton_;

    // Where the column stands straight: the rest angles at the pose's placement.
    std::vector<Eigen::Isometry3d> rest;
    s.forward(pose.root, Eigen::VectorXd::Zero(s.dofCount()), rest);
    kneeFlexion_ = target.translation().y() < restingHandHeight(pose, hand) && roles_.hip[0] >= 0 &&
                   roles_.hip[1] >= 0 && roles_.ankle[0] >= 0 && roles_.ankle[1] >= 0;

    std::vector<int> dofs = s.chainDofs(roles_.spineBase, roles_.wrist[side]);
    std::vector<IkTask> tasks;
    const int posture = 1;
    IkTask handTask;
    handTask.kind = TaskKind::Frame;
    handTask.joint = roles_.wrist[side];
    handTask.local = roles_.hand[side];
    handTask.priority = 0;
    tasks.push_back(handTask);
    handTask_ = 0;
    if (roles_.vt5 >= 0) {
        IkTask spine;
        spine.kind = TaskKind::Position;
        spine.joint = roles_.vt5;
        spine.priority = posture;
        spine.required = false;
        spine.followsRoot = true;
        spine.target = rest[at(roles_.vt5)];
        tasks.push_back(spine);
    }
    if (roles_.vc8 >= 0) {
        IkTask upright;
        upright.kind = TaskKind::Direction;
        upright.joint = roles_.vc8;
        upright.priority = posture;
        upright.required = false;
        upright.localAxis = rest[at(roles_.vc8)].linear().transpose() * Eigen::Vector3d::UnitY();
        upright.worldAxis = Eigen::Vector3d::UnitY();
        tasks.push_back(upright);
    }
    RootHeight root;
    if (kneeFlexion_) {
        // Knee flexion: each leg is its own small solve, after the upper body's, holding its
        // foot where it stands; the upper body's solve moves the pelvis down, within how far
        // the legs can follow (so the feet keep the highest priority).
        std::vector<Eigen::Isometry3d> now;
        s.forward(pose.root, pose.angles, now);
        for (std::size_t leg = 0; leg < 2; ++leg) {
            IkTask foot;
            foot.kind = TaskKind::Frame;
            foot.joint = roles_.ankle[leg];
            foot.target = now[at(roles_.ankle[leg])];
            legSolvers_[leg].configure(s.chainDofs(roles_.hip[leg], roles_.ankle[leg]), {foot});
            legSolvers_[leg].options() = options_.ik;
        }
        root.enabled = true;
        root.standing = pose.root;
        root.lower = -legReach(pose);
        root.upper = 0;
        // The pelvis is lowered gradually (thesis 5.4.3) by a share of how far the target is
        // below the resting hand: a posture task the hand may overrule.
        drop_ = std::min(-root.lower, options_.kneeShare * (restingHandHeight(pose, hand) - target.translation().y()));
        IkTask pelvis;
        pelvis.kind = TaskKind::Position;
        pelvis.joint = 0;
        pelvis.priority = posture;
        pelvis.required = false;
        pelvis.target = rest[0];
        rootTask_ = static_cast<int>(tasks.size());
        tasks.push_back(pelvis);
        pelvisStanding_ = rest[0].translation();
    }
    solver_.configure(std::move(dofs), std::move(tasks), root);
    solver_.options() = options_.ik;

    hand_ = handNow(pose);
    p0_ = hand_.translation();
    q0_ = Eigen::Quaterniond(hand_.linear());
    p1_ = target.translation();
    q1_ = rotationOf(target);
    const double travel = (p1_ - p0_).norm();
    frames_ = std::max(options_.minimumFrames, static_cast<int>(std::ceil(travel * options_.framesPerMetre / 1000.0)));
    frame_ = 0;
    phase_ = PushPhase::Reaching;
    reachError_ = {};
    lastTarget_ = target;
    desired_ = target;
}

bool PushAction::step(Pose& pose, const Eigen::Isometry3d& target)
{
    if (phase_ == PushPhase::Idle)
        return false;
    bool ended = false;
    if (kneeFlexion_ && frame_ == 0)
        bendKnees(pose);
    IkTask& handTask = solver_.task(handTask_);
    if (phase_ == PushPhase::Reaching) {
        // The target may already move while the hand reaches for it.
        p1_ = target.translation();
        q1_ = rotationOf(target);
        ++frame_;
        const double t = std::min(1.0, static_cast<double>(frame_) / frames_);
        handTask.target = Eigen::Isometry3d::Identity();
        handTask.target.translation() = (1 - t) * p0_ + t * p1_;
        handTask.target.linear() = q0_.slerp(t, q1_).toRotationMatrix();
        desired_ = handTask.target;
        if (kneeFlexion_)
            solver_.task(rootTask_).target.translation() = pelvisStanding_ - Eigen::Vector3d(0, t * drop_, 0);
    } else {
        // Following: the hand moves as the target moved since the last frame.
        desired_.translation() += target.translation() - lastTarget_.translation();
        if (options_.followOrientation) {
            const Eigen::Quaterniond turn = rotationOf(target) * rotationOf(lastTarget_).conjugate();
            desired_.linear() = (turn * Eigen::Quaterniond(desired_.linear())).normalized().toRotationMatrix();
        }
        handTask.target = desired_;
    }
    lastTarget_ = target;
    // Following, warm start from where the last two frames point: a part moves smoothly, so
    // the extrapolated angles start closer than the last ones (a frame then takes about one
    // iteration instead of two). The limits still hold: solve() clamps its start. Not while
    // reaching (it changes which posture the reach ends in) nor in knee flexion, where the
    // column rests on its limits and the extrapolation overshoots them.
    if (phase_ == PushPhase::Following && !kneeFlexion_) {
        for (const int d : solver_.dofs()) {
            const double now = pose.angles[d];
            pose.angles[d] = 2 * now - previous_[d];
            previous_[d] = now;
        }
    } else {
        previous_ = pose.angles;
    }
    lastSolve_ = solver_.solve(pose);
    if (kneeFlexion_)
        for (IkSolver& leg : legSolvers_) {
            const IkResult feet = leg.solve(pose);
            lastSolve_.positionError = std::max(lastSolve_.positionError, feet.positionError);
            lastSolve_.angleError = std::max(lastSolve_.angleError, feet.angleError);
            lastSolve_.converged = lastSolve_.converged && feet.converged;
        }
    look_.step(pose);
    hand_ = solver_.effector(handTask_);  // the solve ended with the frames of its result
    if (phase_ == PushPhase::Reaching && frame_ >= frames_) {
        reachError_.millimetres = (hand_.translation() - p1_).norm();
        reachError_.degrees = angleBetween(hand_.linear(), q1_.toRotationMatrix()) * 180 / pi;
        phase_ = PushPhase::Following;
        ended = true;
    }
    return ended;
}

double PushAction::legReach(const Pose& pose)
{
    // How far down the pelvis may go with both feet held: lowered step by step, the legs
    // solved at each, until a foot can no longer be held.
    constexpr double stride = 20;
    Pose trial = pose;
    bendKnees(trial);
    const double standing = pose.root.translation().y();
    double reach = 0;
    for (double drop = stride; drop <= options_.maxRootDrop; drop += stride) {
        trial.root.translation().y() = standing - drop;
        bool held = true;
        for (IkSolver& leg : legSolvers_)
            held = leg.solve(trial).converged && held;
        if (!held)
            break;
        reach = drop;
    }
    return reach;
}

void PushAction::bendKnees(Pose& pose) const
{
    // A straight leg cannot shorten to first order, so the pelvis could not start down: a
    // knee's one-sided DOF (its flexion) starts slightly bent; the feet tasks put the feet
    // back in the first solve.
    constexpr double bend = 0.3;
    for (const int knee : roles_.knee) {
        if (knee < 0)
            continue;
        for (int d = skeleton_->firstDof(knee); d < skeleton_->firstDof(knee) + static_cast<int>(skeleton_->joint(knee).dofs.size()); ++d) {
            const Dof& dof = skeleton_->dof(d);
            double& angle = pose.angles[d];
            if (dof.lower >= 0 && dof.upper >= bend && angle < bend)
                angle = bend;
            else if (dof.upper <= 0 && dof.lower <= -bend && angle > -bend)
                angle = -bend;
        }
    }
}

}  // namespace somod::runtime::actor
