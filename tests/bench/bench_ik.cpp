// bench_ik (SPEC.md section 8, issue 4): per-frame tracking of a moving hand target on the
// reference humanoid, our prioritised DLS solver against KDL's ChainIkSolverPos_LMA and its
// joint-limited ChainIkSolverPos_NR_JL (limits, like ours), warm started from the previous
// frame, at the same tolerance, and against the arithmetic floor of the DLS iterations ours
// takes; then the push action per actor and 1,000 actors manipulating at once.
//
//   19 DOFs: VL1 .. right wrist (spine 10, clavicle 2, shoulder 3, elbow 2, wrist 2).
//   25 DOFs: those and both legs (hip, knee, ankle flexion), feet planted, pelvis free to move
//            down (knee flexion). KDL's LMA solves serial chains only, so its 25-DOF problem is
//            two chains: the left foot (planted, the chain's base) up the left leg, pelvis,
//            spine and arm to the hand (22 DOFs), then the pelvis down the right leg to the
//            right foot (3 DOFs).
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "benchreport.h"
#include "somod/runtime/actor/humanoid.h"
#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/pushaction.h"

using namespace somod::runtime::actor;
using somod::bench::Comparison;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double positionTolerance = 0.01;  // mm
constexpr double angleTolerance = 1e-4;     // radians
constexpr double orientationWeight = 100;   // KDL's weights: mm per radian, so its eps bounds both

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// A path of hand frames from `start`: a loop of about `radius` mm, the hand turning a little.
Eigen::Isometry3d handPath(const Eigen::Isometry3d& start, int frame, double radius)
{
    const double phase = 2 * pi * frame / 250.0;  // 10 s a loop at 25 frames per second
    Eigen::Isometry3d target = start;
    target.translation() += Eigen::Vector3d(radius * std::sin(phase), 0.6 * radius * (1 - std::cos(phase)),
                                            0.4 * radius * std::sin(2 * phase));
    target.linear() = (Eigen::AngleAxisd(0.25 * std::sin(phase), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(0.15 * std::sin(2 * phase), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix() *
                      start.linear();
    return target;
}

struct Errors {
    double maxMm = 0, maxDeg = 0, sumMm = 0;
    int frames = 0, misses = 0;
    void add(const Eigen::Isometry3d& hand, const Eigen::Isometry3d& target)
    {
        const double mm = (hand.translation() - target.translation()).norm();
        const double deg = Eigen::AngleAxisd(Eigen::Quaterniond(hand.linear() * target.linear().transpose())).angle() * 180 / pi;
        maxMm = std::max(maxMm, mm);
        maxDeg = std::max(maxDeg, deg);
        sumMm += mm;
        ++frames;
        if (mm > 10 * positionTolerance || deg > 10 * angleTolerance * 180 / pi)
            ++misses;
    }
    std::string text() const
    {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer, "max %.4f mm, %.5f deg, mean %.4f mm, %d of %d frames off", maxMm, maxDeg,
                      frames ? sumMm / frames : 0.0, misses, frames);
        return buffer;
    }
};

// A serial chain as KDL's users build it: a segment is a joint and the frame from it to the
// next joint, so each joint offset sits in the tip frame of the segment before it, and only the
// base's placement (up to the first joint) needs a fixed segment of its own: 20 segments for
// the 19 DOFs of the arm.
struct ChainBuilder {
    struct Piece {
        bool revolute = false;
        Eigen::Vector3d axis = Eigen::Vector3d::Zero();
        Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
    };
    std::vector<Piece> pieces;
    Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transform not yet placed
    std::vector<double> lower, upper;                           // each DOF's limits, as ours

    static KDL::Frame frame(const Eigen::Isometry3d& t, double scale = 1)
    {
        const Eigen::Matrix3d& r = t.linear();
        const Eigen::Vector3d p = t.translation() * scale;
        return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                          KDL::Vector(p.x(), p.y(), p.z()));
    }
    void fixed(const Eigen::Isometry3d& t) { pending = pending * t; }
    // The pending transform into the tip of the last segment, or a fixed first segment.
    void place()
    {
        if (!pieces.empty())
            pieces.back().tip = pieces.back().tip * pending;
        else if (!pending.isApprox(Eigen::Isometry3d::Identity(), 1e-15))
            pieces.push_back({false, Eigen::Vector3d::Zero(), pending});
        pending = Eigen::Isometry3d::Identity();
    }
    void revolute(const Eigen::Vector3d& axis, const Dof& dof)
    {
        place();
        pieces.push_back({true, axis, Eigen::Isometry3d::Identity()});
        lower.push_back(dof.lower);
        upper.push_back(dof.upper);
    }
    void finish(const Eigen::Isometry3d& tip)
    {
        pending = pending * tip;
        place();
    }
    // The chain with its lengths times `scale` (KDL's NR_JL takes one tolerance for millimetres
    // and radians alike: in decimetres, 1e-4 is 0.01 mm and 1e-4 rad, our tolerances).
    KDL::Chain chain(double scale = 1) const
    {
        KDL::Chain result;
        for (const auto& piece : pieces) {
            const KDL::Joint joint = piece.revolute ? KDL::Joint(KDL::Vector(0, 0, 0),
                                                                 KDL::Vector(piece.axis.x(), piece.axis.y(), piece.axis.z()),
                                                                 KDL::Joint::RotAxis)
                                                    : KDL::Joint(KDL::Joint::None);
            result.addSegment(KDL::Segment(joint, frame(piece.tip, scale)));
        }
        return result;
    }
    static Eigen::Isometry3d local(const Joint& joint)
    {
        return Eigen::Isometry3d(Eigen::Translation3d(joint.offset) * joint.restRotation);
    }
    // Down the tree from `from` (exclusive; its frame is where we are) to `to`: each joint's
    // offset, then its DOFs. The DOF order is appended to `dofs`.
    void down(const Skeleton& s, int from, int to, std::vector<int>& dofs)
    {
        std::vector<int> path;
        for (int j = to; j != from; j = s.joint(j).parent)
            path.push_back(j);
        std::reverse(path.begin(), path.end());
        for (const int j : path) {
            fixed(local(s.joint(j)));
            for (std::size_t k = 0; k < s.joint(j).dofs.size(); ++k) {
                revolute(s.joint(j).dofs[k].axis, s.joint(j).dofs[k]);
                dofs.push_back(s.firstDof(j) + static_cast<int>(k));
            }
        }
    }
    // Up the tree from `from` (its frame is where we are) to its ancestor `to`: each DOF undone
    // (in reverse order, about the opposite axis, so the chain's angle is ours), then the
    // joint's offset undone.
    void up(const Skeleton& s, int from, int to, std::vector<int>& dofs)
    {
        for (int j = from; j != to; j = s.joint(j).parent) {
            const auto& jointDofs = s.joint(j).dofs;
            for (std::size_t k = jointDofs.size(); k-- > 0;) {
                revolute(-jointDofs[k].axis, jointDofs[k]);
                dofs.push_back(s.firstDof(j) + static_cast<int>(k));
            }
            fixed(local(s.joint(j)).inverse());
        }
    }
};

KDL::JntArray toKdl(const std::vector<double>& values)
{
    KDL::JntArray q(static_cast<unsigned>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
        q(static_cast<unsigned>(i)) = values[i];
    return q;
}

KDL::JntArray toKdl(const Eigen::VectorXd& angles, const std::vector<int>& dofs)
{
    KDL::JntArray q(static_cast<unsigned>(dofs.size()));
    for (std::size_t i = 0; i < dofs.size(); ++i)
        q(static_cast<unsigned>(i)) = angles[dofs[i]];
    return q;
}

Eigen::Isometry3d toEigen(const KDL::Frame& f)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            t.linear()(r, c) = f.M(r, c);
    t.translation() = Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
    return t;
}

Eigen::Matrix<double, 6, 1> weights()
{
    Eigen::Matrix<double, 6, 1> l;
    l << 1, 1, 1, orientationWeight, orientationWeight, orientationWeight;
    return l;
}

struct Setup {
    ReferenceHumanoid human = referenceHumanoid();
    int side = 1;
    Eigen::Isometry3d hand(const Pose& pose) const
    {
        std::vector<Eigen::Isometry3d> world;
        human.skeleton.forward(pose.root, pose.angles, world);
        return world[static_cast<std::size_t>(human.roles.wrist[1])] * human.roles.hand[1];
    }
    Eigen::Isometry3d joint(const Pose& pose, int j) const
    {
        std::vector<Eigen::Isometry3d> world;
        human.skeleton.forward(pose.root, pose.angles, world);
        return world[static_cast<std::size_t>(j)];
    }
    // A pose reaching forward, the start of every path.
    Pose reachingPose(double height) const
    {
        const Skeleton& s = human.skeleton;
        Pose pose = s.restPose();
        PushAction push(s, human.roles);
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.translation() = Eigen::Vector3d(-200, height, 380);
        target.linear().col(0) = Eigen::Vector3d::UnitZ();
        target.linear().col(1) = Eigen::Vector3d::UnitY();
        target.linear().col(2) = Eigen::Vector3d::UnitX();
        push.start(pose, 1, target);
        for (int f = 0; f < 100; ++f)
            push.step(pose, target);
        return pose;
    }
};

struct Tracking {
    double oursUs = 0, peerUs = 0, nrjlUs = 0;
    Errors ours, peer, nrjl;     // nrjl: KDL's NR_JL, where it is run
    double iterations = 0;       // ours, per frame
    unsigned segments = 0;       // of the KDL chain to the hand
};

// 19 DOFs: the hand alone (the problem LMA solves), and the push action's full set of tasks.
Tracking track19(const Setup& setup, int frames, bool posture)
{
    const Skeleton& s = setup.human.skeleton;
    const HumanoidRoles& roles = setup.human.roles;
    const Pose start = setup.reachingPose(1050);
    const Eigen::Isometry3d startHand = setup.hand(start);
    const std::vector<int> dofs = s.chainDofs(roles.spineBase, roles.wrist[1]);

    IkSolver solver(s);
    std::vector<IkTask> tasks(1);
    tasks[0].joint = roles.wrist[1];
    tasks[0].local = roles.hand[1];
    if (posture) {
        std::vector<Eigen::Isometry3d> rest;
        s.forward(start.root, Eigen::VectorXd::Zero(s.dofCount()), rest);
        IkTask spine;
        spine.kind = TaskKind::Position;
        spine.joint = roles.vt5;
        spine.priority = 1;
        spine.required = false;
        spine.target = rest[static_cast<std::size_t>(roles.vt5)];
        IkTask upright;
        upright.kind = TaskKind::Direction;
        upright.joint = roles.vc8;
        upright.priority = 1;
        upright.required = false;
        tasks.push_back(spine);
        tasks.push_back(upright);
    }
    solver.configure(dofs, tasks);
    solver.options().positionTolerance = positionTolerance;
    solver.options().angleTolerance = angleTolerance;
    solver.options().minIterations = posture ? 1 : 0;

    Tracking result;
    ChainBuilder builder;
    std::vector<int> kdlDofs;
    builder.fixed(start.root);
    builder.down(s, -1, roles.wrist[1], kdlDofs);
    builder.finish(roles.hand[1]);
    const KDL::Chain chain = builder.chain();
    KDL::ChainIkSolverPos_LMA lma(chain, weights(), positionTolerance, 500);
    KDL::ChainFkSolverPos_recursive fk(chain);
    // NR_JL as its users set it up: a forward solver, the pseudo-inverse velocity solver, the
    // joint limits; on the chain in decimetres, so that its one eps bounds 0.01 mm and 1e-4 rad.
    const double decimetre = 0.01;
    const KDL::Chain scaled = builder.chain(decimetre);
    KDL::ChainFkSolverPos_recursive scaledFk(scaled);
    KDL::ChainIkSolverVel_pinv pinv(scaled);
    KDL::ChainIkSolverPos_NR_JL nrjl(scaled, toKdl(builder.lower), toKdl(builder.upper), scaledFk, pinv, 500,
                                     angleTolerance);
    result.segments = chain.getNrOfSegments();

    Pose ours = start;
    KDL::JntArray q = toKdl(start.angles, kdlDofs), out(q.rows());
    KDL::JntArray qn = q, outn(q.rows());
    Clock::duration oursTime{}, peerTime{}, nrTime{};
    long iterations = 0;
    for (int frame = 1; frame <= frames; ++frame) {
        const Eigen::Isometry3d target = handPath(startHand, frame, 150);
        solver.task(0).target = target;
        const auto a = Clock::now();
        iterations += solver.solve(ours).iterations;
        const auto b = Clock::now();
        lma.CartToJnt(q, ChainBuilder::frame(target), out);
        const auto c = Clock::now();
        nrjl.CartToJnt(qn, ChainBuilder::frame(target, decimetre), outn);
        const auto d = Clock::now();
        q = out;
        qn = outn;
        oursTime += b - a;
        peerTime += c - b;
        nrTime += d - c;
        result.ours.add(setup.hand(ours), target);
        KDL::Frame hand;
        fk.JntToCart(q, hand);
        result.peer.add(toEigen(hand), target);
        fk.JntToCart(qn, hand);
        result.nrjl.add(toEigen(hand), target);
    }
    result.oursUs = 1e6 * seconds(oursTime) / frames;
    result.peerUs = 1e6 * seconds(peerTime) / frames;
    result.nrjlUs = 1e6 * seconds(nrTime) / frames;
    result.iterations = static_cast<double>(iterations) / frames;
    return result;
}

// 25 DOFs: knee flexion, the hand low in front, feet planted.
Tracking track25(const Setup& setup, int frames)
{
    const Skeleton& s = setup.human.skeleton;
    const HumanoidRoles& roles = setup.human.roles;
    // Start from a reach below the resting hand: the push action sets up knee flexion.
    const Pose standing = s.restPose();
    PushAction push(s, roles);
    Eigen::Isometry3d low = Eigen::Isometry3d::Identity();
    low.translation() = Eigen::Vector3d(-200, 600, 400);
    low.linear().col(0) = Eigen::Vector3d::UnitZ();
    low.linear().col(1) = Eigen::Vector3d::UnitY();
    low.linear().col(2) = Eigen::Vector3d::UnitX();
    Pose start = standing;
    push.start(start, 1, low);
    for (int f = 0; f < 100; ++f)
        push.step(start, low);
    const Eigen::Isometry3d startHand = setup.hand(start);
    const std::array<Eigen::Isometry3d, 2> feet{setup.joint(standing, roles.ankle[0]), setup.joint(standing, roles.ankle[1])};

    // KDL: the left foot's frame is the base; up the left leg to the pelvis, down to the hand.
    ChainBuilder upper;
    std::vector<int> upperDofs;
    upper.up(s, roles.ankle[0], 0, upperDofs);  // to the root joint's frame (no DOFs on it)
    upper.down(s, 0, roles.wrist[1], upperDofs);
    upper.finish(roles.hand[1]);
    ChainBuilder toPelvis;  // the same first part, to find the pelvis
    std::vector<int> pelvisDofs;
    toPelvis.up(s, roles.ankle[0], 0, pelvisDofs);
    toPelvis.finish(Eigen::Isometry3d::Identity());
    ChainBuilder leg;
    std::vector<int> legDofs;
    leg.down(s, 0, roles.ankle[1], legDofs);
    leg.finish(Eigen::Isometry3d::Identity());
    const KDL::Chain upperChain = upper.chain(), pelvisChain = toPelvis.chain(), legChain = leg.chain();
    KDL::ChainIkSolverPos_LMA upperLma(upperChain, weights(), positionTolerance, 500);
    KDL::ChainIkSolverPos_LMA legLma(legChain, weights(), positionTolerance, 500);
    KDL::ChainFkSolverPos_recursive upperFk(upperChain), pelvisFk(pelvisChain), legFk(legChain);
    const Eigen::Isometry3d leftFoot = setup.joint(start, roles.ankle[0]);

    Tracking result;
    Eigen::VectorXd kdlAngles = start.angles;
    KDL::JntArray qu = toKdl(kdlAngles, upperDofs), qo(qu.rows());
    KDL::JntArray ql = toKdl(kdlAngles, legDofs), qlo(ql.rows());
    Pose ours = start;
    Clock::duration oursTime{}, peerTime{};
    double feetDrift = 0;
    for (int frame = 1; frame <= frames; ++frame) {
        const Eigen::Isometry3d target = handPath(startHand, frame, 120);
        const auto a = Clock::now();
        push.step(ours, target);
        const auto b = Clock::now();
        upperLma.CartToJnt(qu, ChainBuilder::frame(leftFoot.inverse() * target), qo);
        qu = qo;
        KDL::JntArray qp(static_cast<unsigned>(pelvisDofs.size()));
        for (unsigned i = 0; i < qp.rows(); ++i)
            qp(i) = qu(i);
        KDL::Frame pelvis;
        pelvisFk.JntToCart(qp, pelvis);
        const Eigen::Isometry3d pelvisWorld = leftFoot * toEigen(pelvis);
        legLma.CartToJnt(ql, ChainBuilder::frame(pelvisWorld.inverse() * feet[1]), qlo);
        ql = qlo;
        const auto c = Clock::now();
        oursTime += b - a;
        peerTime += c - b;
        result.ours.add(setup.hand(ours), target);
        for (std::size_t k = 0; k < 2; ++k)
            feetDrift = std::max(feetDrift, (setup.joint(ours, roles.ankle[k]).translation() - feet[k].translation()).norm());
        KDL::Frame hand;
        upperFk.JntToCart(qu, hand);
        result.peer.add(leftFoot * toEigen(hand), target);
        KDL::Frame foot;
        legFk.JntToCart(ql, foot);
        (void)foot;
    }
    std::printf("25 DOFs: our feet moved at most %.4f mm\n", feetDrift);
    result.oursUs = 1e6 * seconds(oursTime) / frames;
    result.peerUs = 1e6 * seconds(peerTime) / frames;
    return result;
}

// Floating-point operations of one damped-least-squares iteration for an m-row task on an
// n-DOF chain, counted for the work no solver of the step can skip: per DOF the joint's
// rotation (Rodrigues, 25) composed into the chain's frame (rotation 45, translation 21) and
// its Jacobian column (axis to world 15, lever 3, cross product 9); J J^T (m(m+1)/2 entries
// of n multiply-adds), the damping (m), the Cholesky factor (m^3/3) and its two solves (2m^2),
// and the step J^T y (2mn).
double dlsIterationFlops(double n, double m)
{
    return n * (25 + 45 + 21 + 15 + 3 + 9) + m * (m + 1) * n + m + m * m * m / 3 + 2 * m * m + 2 * m * n;
}

// Double-precision floating-point operations one core does per second as this build compiles
// them: multiply-adds in eight independent chains (so that their latency overlaps), the best
// of 20 runs in the thread's own CPU time (a floor is what the core can do, not what a loaded
// machine lets it do).
double measuredFlopsPerSecond()
{
    const auto cpuNow = [] {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
    };
    constexpr long rounds = 1'000'000;
    const double b = 0.999999, c = 1e-7;
    double best = 0, keep = 0;
    for (int run = 0; run < 20; ++run) {
        double x0 = 1.0, x1 = 1.1, x2 = 1.2, x3 = 1.3, x4 = 1.4, x5 = 1.5, x6 = 1.6, x7 = 1.7;
        const double start = cpuNow();
        for (long r = 0; r < rounds; ++r) {
            x0 = x0 * b + c;
            x1 = x1 * b + c;
            x2 = x2 * b + c;
            x3 = x3 * b + c;
            x4 = x4 * b + c;
            x5 = x5 * b + c;
            x6 = x6 * b + c;
            x7 = x7 * b + c;
        }
        const double elapsed = cpuNow() - start;
        keep += x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7;
        best = std::max(best, 2.0 * 8 * static_cast<double>(rounds) / elapsed);
    }
    if (keep == 42)  // never; keeps the loops
        std::printf("%f\n", keep);
    return best;
}

// The push action, one actor, following a moving part; and many actors at once.
double pushPerFrameUs(const Setup& setup, int actors, int frames)
{
    const Skeleton& s = setup.human.skeleton;
    std::vector<PushAction> pushes;
    std::vector<Pose> poses;
    std::vector<Eigen::Isometry3d> starts;
    pushes.reserve(static_cast<std::size_t>(actors));
    for (int i = 0; i < actors; ++i) {
        pushes.emplace_back(s, setup.human.roles);
        Pose pose = s.restPose();
        pose.root.translation() = Eigen::Vector3d(1000.0 * (i % 40), 0, 1000.0 * (i / 40));
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.translation() = pose.root.translation() + Eigen::Vector3d(-200, 950 + 2.0 * (i % 50), 380);
        target.linear().col(0) = Eigen::Vector3d::UnitZ();
        target.linear().col(1) = Eigen::Vector3d::UnitY();
        target.linear().col(2) = Eigen::Vector3d::UnitX();
        pushes.back().start(pose, 1, target);
        for (int f = 0; f < 40; ++f)
            pushes.back().step(pose, target);
        poses.push_back(pose);
        starts.push_back(target);
    }
    const auto a = Clock::now();
    for (int frame = 1; frame <= frames; ++frame)
        for (std::size_t i = 0; i < pushes.size(); ++i)
            pushes[i].step(poses[i], handPath(starts[i], frame + static_cast<int>(i), 150));
    const auto b = Clock::now();
    return 1e6 * seconds(b - a) / frames / actors;
}

}  // namespace

int main(int argc, char** argv)
{
    const bool quick = somod::bench::takeQuickFlag(argc, argv);
    const int frames = quick ? 1500 : 10000;
    const Setup setup;

    const Tracking hand19 = track19(setup, frames, false);
    const Tracking push19 = track19(setup, frames, true);
    const Tracking push25 = track25(setup, frames);
    std::printf("19 DOFs, hand only:  ours  %.2f us (%s), %.2f iterations a frame\n"
                "                     LMA   %.2f us (%s)\n                     NR_JL %.2f us (%s)\n"
                "                     KDL chain: %u segments\n",
                hand19.oursUs, hand19.ours.text().c_str(), hand19.iterations, hand19.peerUs, hand19.peer.text().c_str(),
                hand19.nrjlUs, hand19.nrjl.text().c_str(), hand19.segments);
    std::printf("19 DOFs, push tasks: ours %.2f us (%s)\n", push19.oursUs, push19.ours.text().c_str());
    std::printf("25 DOFs, knee flexion: ours %.2f us (%s)\n                       KDL  %.2f us (%s)\n", push25.oursUs,
                push25.ours.text().c_str(), push25.peerUs, push25.peer.text().c_str());

    const double onePush = pushPerFrameUs(setup, 1, frames);
    // 1,000 actors: microseconds per actor are milliseconds per frame.
    const double crowdMs = pushPerFrameUs(setup, 1000, quick ? 20 : 100);
    std::printf("push action: %.2f us per frame for one actor, %.2f ms per frame for 1,000\n", onePush, crowdMs);

    const double flops = dlsIterationFlops(19, 6), rate = measuredFlopsPerSecond();
    const double floorUs = 1e6 * flops * hand19.iterations / rate;
    char floorName[128];
    std::snprintf(floorName, sizeof floorName, "floor: %.1f DLS iterations x %.0f flops at %.2f GFLOP/s", hand19.iterations,
                  flops, rate / 1e9);

    const std::vector<Comparison> results{
        {"19-DOF chain, hand frame tracking, per frame (warm start, 0.01 mm)", hand19.oursUs, hand19.peerUs,
         "KDL 1.5 ChainIkSolverPos_LMA", "us/frame", 0.125},
        {"19-DOF chain, hand frame tracking vs NR_JL (joint limits, like ours)", hand19.oursUs, hand19.nrjlUs,
         "KDL 1.5 ChainIkSolverPos_NR_JL + ChainIkSolverVel_pinv", "us/frame", std::nullopt},
        {"19-DOF chain, hand frame tracking vs the arithmetic of its DLS iterations", hand19.oursUs, floorUs, floorName,
         "us/frame", std::nullopt},
        {"19-DOF chain, push tasks (hand + VT5 + VC8) vs KDL hand only", push19.oursUs, hand19.peerUs,
         "KDL 1.5 ChainIkSolverPos_LMA", "us/frame", 0.125},
        {"25-DOF with legs, knee flexion, feet planted, per frame", push25.oursUs, push25.peerUs,
         "KDL 1.5 ChainIkSolverPos_LMA (22 + 3 DOF chains)", "us/frame", 0.125},
        {"push action, one actor following its part, per frame", onePush, 10.0, "floor: 10 us per actor", "us/frame", 1.0},
        {"push action, 1,000 actors at once, one core, per frame", crowdMs, 16.0, "floor: 16 ms per frame", "ms/frame", 1.0},
    };
    return somod::bench::printReport("bench_ik", results);
}
