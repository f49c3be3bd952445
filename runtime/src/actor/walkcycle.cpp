#include "somod/runtime/actor/walkcycle.h"

#include "somod/runtime/actor/ik.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace somod::runtime::actor {
namespace {

constexpr double pi = 3.14159265358979323846;

double wrapped(double angle) { return std::remainder(angle, 2 * pi); }

}  // namespace

std::optional<WalkCycle> WalkCycle::extract(const bvh::Clip& clip, const ActorBody& body)
{
    const std::size_t n = clip.motion.frameCount;
    const double frameTime = clip.motion.frameTime;
    // A gait cycle lasts about a second; look for 0.6 to 2 seconds.
    const auto shortest = static_cast<std::size_t>(std::ceil(0.6 / frameTime));
    const auto longest = static_cast<std::size_t>(std::floor(2.0 / frameTime));
    if (n < shortest + 1)
        return std::nullopt;
    std::vector<Eigen::Isometry3d> roots(n);
    std::vector<Eigen::VectorXd> angles(n);
    for (std::size_t f = 0; f < n; ++f)
        body.clipPose(clip, f, roots[f], angles[f]);

    // The cycle: the two frames whose postures are closest, a cycle apart (the earliest best).
    std::size_t a = 0, b = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + shortest < n; ++i)
        for (std::size_t j = i + shortest; j < n && j <= i + longest; ++j) {
            double d = 0;
            for (Eigen::Index k = 0; k < angles[i].size(); ++k)
                d += std::pow(wrapped(angles[i][k] - angles[j][k]), 2);
            // Prefer the longer of two near-equal matches: one cycle of two steps, not one step.
            d -= 1e-6 * static_cast<double>(j - i);
            if (d < best) {
                best = d;
                a = i;
                b = j;
            }
        }
    if (b == 0)
        return std::nullopt;

    // The mocap's own planted foot slides a little: move the root instead, so that the lower
    // foot (the one that carries the weight) holds still while the root moves as the clip
    // moves it relative to that foot.
    const bool feet = body.toes[0] >= 0 && body.toes[1] >= 0 && body.roles.hip[0] >= 0 && body.roles.hip[1] >= 0;
    std::vector<int> planted(b - a + 1, 0);  // by cycle frame: the side whose foot is down
    if (feet) {
        std::vector<Eigen::Isometry3d> previous, world;
        body.skeleton.forward(roots[a], angles[a], previous);
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        for (std::size_t f = a + 1; f <= b; ++f) {
            body.skeleton.forward(roots[f], angles[f], world);
            const auto& left = world[static_cast<std::size_t>(body.toes[0])].translation();
            const auto& right = world[static_cast<std::size_t>(body.toes[1])].translation();
            planted[f - a] = left.y() <= right.y() ? 0 : 1;
            const auto toe = static_cast<std::size_t>(body.toes[static_cast<std::size_t>(planted[f - a])]);
            Eigen::Vector3d slide = world[toe].translation() - previous[toe].translation();
            slide.y() = 0;
            previous = world;
            shift -= slide;
            roots[f].pretranslate(shift);
        }
    }

    // The walk's direction and the ground (the lowest any joint gets during the cycle).
    Eigen::Vector3d direction = roots[b].translation() - roots[a].translation();
    direction.y() = 0;
    if (direction.norm() < 1e-9)
        return std::nullopt;
    direction.normalize();
    const double heading = std::atan2(direction.x(), direction.z());
    double ground = std::numeric_limits<double>::infinity();
    std::vector<Eigen::Isometry3d> world;
    for (std::size_t f = a; f <= b; ++f) {
        body.skeleton.forward(roots[f], angles[f], world);
        for (const auto& frame : world)
            ground = std::min(ground, frame.translation().y());
    }

    WalkCycle cycle;
    cycle.first_ = a;
    cycle.frameTime_ = frameTime;
    const Eigen::Vector3d origin = roots[a].translation();
    double progress = 0;
    for (std::size_t f = a; f <= b; ++f) {
        const Eigen::Vector3d moved = roots[f].translation() - origin;
        // Forward progress never goes back (a root that does would make the cycle ambiguous).
        progress = std::max(progress, moved.dot(direction));
        const Eigen::Isometry3d walker = Eigen::Translation3d(origin.x(), ground, origin.z()) *
                                         Eigen::Translation3d(direction * progress) *
                                         Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitY());
        const Eigen::Isometry3d local = walker.inverse() * roots[f];
        cycle.progress_.push_back(progress);
        cycle.translation_.push_back(local.translation());
        cycle.rotation_.push_back(Eigen::Quaterniond(local.rotation()));
        cycle.angles_.push_back(angles[f]);
    }
    cycle.stride_ = progress;
    if (!(cycle.stride_ > 0))
        return std::nullopt;
    // Close the loop: spread what the last frame differs from the first over the cycle, so
    // that the cycle repeats without a jump. A leg's share goes in while its foot is in the
    // air, so that the correction never moves a planted foot.
    const auto last = cycle.progress_.size() - 1;
    const Eigen::Vector3d translationGap = cycle.translation_[0] - cycle.translation_[last];
    const Eigen::Quaterniond rotationGap = cycle.rotation_[0] * cycle.rotation_[last].conjugate();
    Eigen::VectorXd angleGap = cycle.angles_[0] - cycle.angles_[last];
    for (Eigen::Index k = 0; k < angleGap.size(); ++k)
        angleGap[k] = wrapped(angleGap[k]);
    std::array<std::vector<int>, 2> legs;
    std::array<std::vector<double>, 2> swing;  // by frame: the share of the leg's gap put in so far
    for (int side = 0; side < 2; ++side) {
        if (!feet)
            continue;
        const auto s = static_cast<std::size_t>(side);
        legs[s] = body.skeleton.chainDofs(body.roles.hip[s], body.toes[s]);
        swing[s].assign(last + 1, 0);
        double airborne = 0;
        for (std::size_t f = 1; f <= last; ++f)
            airborne += planted[f] != side ? 1 : 0;
        double done = 0;
        for (std::size_t f = 1; f <= last; ++f) {
            done += planted[f] != side ? 1 : 0;
            swing[s][f] = airborne > 0 ? done / airborne : static_cast<double>(f) / static_cast<double>(last);
        }
    }
    for (std::size_t f = 1; f <= last; ++f) {
        const double t = cycle.progress_[f] / cycle.stride_;
        cycle.translation_[f] += translationGap * t;
        cycle.rotation_[f] = Eigen::Quaterniond::Identity().slerp(t, rotationGap) * cycle.rotation_[f];
        Eigen::VectorXd share = Eigen::VectorXd::Constant(angleGap.size(), t);
        for (std::size_t s = 0; s < 2; ++s)
            for (const int d : legs[s])
                share[d] = swing[s][f];
        cycle.angles_[f] += angleGap.cwiseProduct(share);
        body.skeleton.clampToLimits(cycle.angles_[f]);
    }
    body.skeleton.clampToLimits(cycle.angles_[0]);
    if (feet)
        cycle.pinFeet(body);
    return cycle;
}

// What is left of a planted foot's slide (the mocap turns a little over its cycle, which the
// loop's closing spreads over the steps) goes into the leg: for each frame, inverse kinematics
// on the hip, knee and ankle holds the lower toe where the walker's progress leaves it, from
// the plant's middle frame (frame 0 for the plant across the cycle's end, which is frame 0).
void WalkCycle::pinFeet(const ActorBody& body)
{
    const std::size_t last = progress_.size() - 1;  // the same posture as frame 0
    std::vector<Eigen::Isometry3d> world;
    const auto toeAt = [&](std::size_t f, std::size_t side) {
        body.skeleton.forward(Eigen::Translation3d(translation_[f]) * rotation_[f], angles_[f], world);
        return world[static_cast<std::size_t>(body.toes[side])].translation();
    };
    std::array<IkSolver, 2> solvers{IkSolver(body.skeleton), IkSolver(body.skeleton)};
    for (std::size_t side = 0; side < 2; ++side) {
        IkTask toe;
        toe.kind = TaskKind::Position;
        toe.joint = body.toes[side];
        solvers[side].configure(body.skeleton.chainDofs(body.roles.hip[side], body.roles.ankle[side]), {toe});
        solvers[side].options().maxIterations = 50;

        // A foot is down while its toe is within plantHeight of the lowest it gets.
        std::vector<bool> down(last);
        double lowest = std::numeric_limits<double>::infinity();
        for (std::size_t f = 0; f < last; ++f)
            lowest = std::min(lowest, toeAt(f, side).y());
        for (std::size_t f = 0; f < last; ++f)
            down[f] = toeAt(f, side).y() <= lowest + plantHeight;
        down_[side] = down;
        down_[side].push_back(down[0]);
        // The plants: runs of frames down, each with the progress from its anchor (its middle
        // frame; frame 0 for the run across the cycle's end, whose frames before the end come
        // before frame 0 of the next cycle).
        std::vector<std::vector<std::pair<std::size_t, double>>> plants;
        const bool across = down[0] && down[last - 1];
        for (std::size_t f = 0; f < last;) {
            if (!down[f]) {
                ++f;
                continue;
            }
            std::size_t e = f;
            while (e + 1 < last && down[e + 1])
                ++e;
            const bool first = f == 0 && across;
            const bool tail = e == last - 1 && across && f != 0;
            const std::size_t anchor = first ? 0 : (f + e) / 2;
            std::vector<std::pair<std::size_t, double>> frames;
            for (std::size_t g = f; g <= e; ++g)
                frames.push_back({g, tail ? progress_[g] - stride_ : progress_[g] - progress_[anchor]});
            if (tail && !plants.empty())
                plants.front().insert(plants.front().end(), frames.begin(), frames.end());
            else
                plants.push_back(std::move(frames));
            f = e + 1;
        }
        for (const auto& plant : plants) {
            // The anchor's toe: where the frame with no progress from the anchor has it.
            const auto anchor = std::find_if(plant.begin(), plant.end(), [](const auto& p) { return p.second == 0; });
            const Eigen::Vector3d anchored = toeAt(anchor == plant.end() ? plant.front().first : anchor->first, side);
            for (const auto& [f, progress] : plant) {
                Eigen::Vector3d target = anchored - Eigen::Vector3d::UnitZ() * progress;
                target.y() = toeAt(f, side).y();  // the foot still rolls
                Pose pose;
                pose.root = Eigen::Translation3d(translation_[f]) * rotation_[f];
                pose.angles = angles_[f];
                solvers[side].task(0).target = Eigen::Isometry3d(Eigen::Translation3d(target));
                solvers[side].solve(pose);
                angles_[f] = pose.angles;
            }
        }
    }
    angles_[last] = angles_[0];
}

bool WalkCycle::footDown(double distance, int side) const
{
    const auto& down = down_[static_cast<std::size_t>(side)];
    if (down.empty())
        return false;
    double s = std::fmod(distance, stride_);
    if (s < 0)
        s += stride_;
    const auto upper = std::upper_bound(progress_.begin(), progress_.end(), s) - progress_.begin();
    const auto next = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(upper, 1, static_cast<std::ptrdiff_t>(progress_.size() - 1)));
    const bool nearer = s - progress_[next - 1] < progress_[next] - s;
    return down[nearer ? next - 1 : next];
}

void WalkCycle::sample(double distance, Eigen::Isometry3d& rootLocal, Eigen::VectorXd& angles) const
{
    double s = std::fmod(distance, stride_);
    if (s < 0)
        s += stride_;
    // The frame whose progress is just below s, and how far towards the next.
    const auto upper = std::upper_bound(progress_.begin(), progress_.end(), s);
    const auto next = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(upper - progress_.begin(), 1,
                                                                         static_cast<std::ptrdiff_t>(progress_.size() - 1)));
    const auto previous = next - 1;
    const double span = progress_[next] - progress_[previous];
    const double t = span > 0 ? std::clamp((s - progress_[previous]) / span, 0.0, 1.0) : 0.0;
    rootLocal = Eigen::Translation3d(translation_[previous] * (1 - t) + translation_[next] * t) *
                rotation_[previous].slerp(t, rotation_[next]);
    angles = angles_[previous] * (1 - t) + angles_[next] * t;
}

}  // namespace somod::runtime::actor
