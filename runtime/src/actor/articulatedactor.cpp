#include "somod/runtime/actor/articulatedactor.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime {
namespace {

Eigen::Isometry3d placementIso(const Vector& position, double yaw)
{
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.translate(position);
    frame.rotate(Eigen::AngleAxisd(yaw, Vector::UnitY()));
    return frame;
}

// A gesture's target as the push action takes it (its rotation is made orthonormal there).
Eigen::Isometry3d targetOf(const World& world, const GestureTask& task)
{
    Eigen::Isometry3d frame;
    frame.matrix() = world.gestureTarget(task).matrix();
    return frame;
}

// A clip as a keyframe the body plays, or nullopt with a warning saying why not.
std::optional<actor::KeyframeMotion> keyframeOf(const bvh::Clip& clip, const actor::ActorModel& model,
                                                const std::filesystem::path& file, std::vector<Diagnostic>& diagnostics)
{
    const auto difference = actor::skeletonDifference(clip, model.clip);
    auto motion = difference ? std::nullopt : actor::KeyframeMotion::make(clip, model.body);
    if (!motion)
        diagnostics.push_back({Severity::Warning, file.string(), {},
                               "this clip cannot be played as a keyframe: " +
                                   (difference ? *difference : std::string("it has no frames"))});
    return motion;
}

}  // namespace

std::shared_ptr<const ActorKit> ActorKit::load(const std::filesystem::path& folder, std::vector<Diagnostic>& diagnostics)
{
    auto model = actor::loadActorModel(folder / "actors" / "walkfwd.mapping.json", diagnostics);
    if (!model)
        return nullptr;
    auto cycle = actor::WalkCycle::extract(model->clip, model->body);
    if (!cycle) {
        diagnostics.push_back({Severity::Error, (folder / "actors" / model->mapping.bvh).string(), {},
                               "the clip holds no walk cycle (two steps, 0.6 to 2 seconds)"});
        return nullptr;
    }
    auto kit = std::make_shared<ActorKit>();
    kit->model = std::move(model);
    kit->cycle = std::move(*cycle);
    kit->resources = actor::discoverResources(folder, diagnostics);
    // Keyframe clips: every .bvh of actors/ recorded on the actor's skeleton, in name order.
    std::vector<std::filesystem::path> clips;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder / "actors", error))
        if (entry.path().extension() == ".bvh")
            clips.push_back(entry.path());
    std::sort(clips.begin(), clips.end());
    for (const auto& file : clips) {
        // The mapping's own clip is loaded already; the others are read here.
        auto motion = file.filename() == kit->model->mapping.bvh ? keyframeOf(kit->model->clip, *kit->model, file, diagnostics)
                                                                 : kit->readKeyframe(file, diagnostics);
        if (motion)
            kit->keyframes.emplace(file.stem().string(), std::move(*motion));
    }
    return kit;
}

std::optional<actor::KeyframeMotion> ActorKit::readKeyframe(const std::filesystem::path& file,
                                                            std::vector<Diagnostic>& diagnostics) const
{
    auto read = bvh::read(file);
    for (auto& diagnostic : read.diagnostics)
        diagnostics.push_back(std::move(diagnostic));
    if (!read.ok())
        return std::nullopt;
    return keyframeOf(*read.clip, *model, file, diagnostics);
}

ArticulatedActor::ArticulatedActor(std::string name, const Vector& position, double yaw,
                                   std::shared_ptr<const ActorKit> kit, ArticulatedActorOptions options)
    : SmartObjUser(std::move(name)), kit_(std::move(kit)), options_(options), position_(position), yaw_(yaw),
      push_(kit_->model->body.skeleton, kit_->model->body.roles),
      sit_(kit_->model->body.skeleton, kit_->model->body.roles),
      legs_{actor::IkSolver(kit_->model->body.skeleton), actor::IkSolver(kit_->model->body.skeleton)},
      look_(kit_->model->body.skeleton, kit_->model->body.roles)
{
    const auto& body = kit_->model->body;
    for (std::size_t side = 0; side < 2; ++side) {
        if (body.toes[side] < 0 || body.roles.hip[side] < 0 || body.roles.ankle[side] < 0)
            continue;
        actor::IkTask toe;
        toe.kind = actor::TaskKind::Position;
        toe.joint = body.toes[side];
        legs_[side].configure(body.skeleton.chainDofs(body.roles.hip[side], body.roles.ankle[side]), {toe});
        legs_[side].options().maxIterations = 10;
    }
    pose_ = kit_->model->body.standing(placementIso(position_, yaw_));
    blendAngles_ = pose_.angles;
}

Eigen::Isometry3d ArticulatedActor::handFrame(int side) const
{
    std::vector<Eigen::Isometry3d> world;
    const auto& body = kit_->model->body;
    body.skeleton.forward(pose_.root, pose_.angles, world);
    return world[static_cast<std::size_t>(body.roles.wrist[static_cast<std::size_t>(side)])] *
           body.roles.hand[static_cast<std::size_t>(side)];
}

void ArticulatedActor::setPose(const Vector& position, double yaw)
{
    // Riding a part: the whole posture moves with the placement.
    const Eigen::Isometry3d motion = placementIso(position, yaw) * placementIso(position_, yaw_).inverse();
    pose_.root = motion * pose_.root;
    position_ = position;
    yaw_ = yaw;
}

void ArticulatedActor::startBlend()
{
    blendRoot_ = placementIso(position_, yaw_).inverse() * pose_.root;
    blendAngles_ = pose_.angles;
    blend_ = 1;
    blendSeconds_ = options_.blendSeconds;
}

// From the seat (or on the way down) back to standing, by a blend as long as standing up.
void ArticulatedActor::standUp()
{
    if (!sitting_ && !seated_)
        return;
    sitting_ = seated_ = false;
    startBlend();
    blendSeconds_ = std::max(options_.blendSeconds, options_.standUpSeconds);
}

void ArticulatedActor::stopGesture()
{
    if (!gesturing_)
        return;
    push_.stop();
    push_.look(std::nullopt);
    gesturing_ = following_ = false;
    startBlend();
}

// A gesture's action has done its part: the instruction completes and the world learns where
// the reported frame (the hand's, or the pelvis' for Sit) is and how far off it was.
void ArticulatedActor::endReach(World& world, const Eigen::Isometry3d& frame, const actor::ReachError& error)
{
    activity_ = Activity::Idle;
    busy_ = false;
    world.reachEnded(*this, gesture_, Affine(frame.matrix()), error.millimetres, error.degrees);
}

void ArticulatedActor::stopKeyframe()
{
    if (!keyframe_)
        return;
    keyframe_ = nullptr;
    freePlay_ = false;
    startBlend();
}

void ArticulatedActor::play(const actor::KeyframeMotion& clip)
{
    stopGesture();
    standUp();
    startBlend();
    keyframe_ = &clip;
    keyTime_ = 0;
    keySpeed_ = 1;
    keyDone_ = false;
    freePlay_ = true;
}

void ArticulatedActor::stopPlaying()
{
    if (freePlay_)
        stopKeyframe();
}

void ArticulatedActor::lookAt(std::optional<Eigen::Vector3d> point)
{
    if (!point && look_.point())
        startBlend();  // the head goes back to the body's own way smoothly
    look_.look(point);
    gaze_.reset();
}

// The look a script asked for, going on from where the head was turned to the frame before.
void ArticulatedActor::applyLook()
{
    gaze_ = look_.step(pose_, gaze_);
}

void ArticulatedActor::goTo(const Target& target, World&)
{
    approaching_ = false;
    stopGesture();
    stopKeyframe();
    standUp();
    target_ = target;
    busy_ = true;
    const Vector travel = target.position - position_;
    if (travel.norm() < 1e-6) {
        if (activity_ == Activity::Walking)
            startBlend();  // stopped on its way: from the stride to standing
        arrive();
        return;
    }
    activity_ = turnBeforeWalking(travel, yaw_, pathYaw_) ? Activity::TurnToPath : Activity::Walking;
    if (activity_ == Activity::Walking)
        startWalking();
}

void ArticulatedActor::startWalking()
{
    path_.plan(position_, yaw_, target_.position);
    walked_ = 0;
    upper_ = 0;
    startBlend();
}

void ArticulatedActor::walk(double distance)
{
    walked_ += distance;
    distance_ += distance;
    if (!(walked_ < path_.length())) {
        distance_ -= walked_ - path_.length();
        position_ = path_.end;
        yaw_ = yawOf(path_.end - path_.start, yaw_);
        yaw_ = yawOf(path_.tangent(1), yaw_);
        startBlend();
        arrive();
        return;
    }
    while (upper_ <= samples && !(walked_ < path_.arc[upper_]))
        ++upper_;
    const double u = path_.parameter(walked_, upper_);
    position_ = path_.at(u);
    const Vector tangent = path_.tangent(u);
    if (hasYaw(tangent))
        yaw_ = std::atan2(tangent.x(), tangent.z());
}

void ArticulatedActor::arrive()
{
    if (target_.turn && wrapAngle(target_.yaw - yaw_) != 0) {
        activity_ = Activity::TurnToTarget;
        return;
    }
    activity_ = Activity::Idle;
    busy_ = false;
}

// Out of reach, and free to walk, the actor first goes closer (reach.h).
void ArticulatedActor::doGesture(const GestureTask& task, World& world)
{
    gesture_ = task;
    approaching_ = walkCloser(*this, options_.arm, task, world);
    if (approaching_)
        return;
    startGesture(world);
}

void ArticulatedActor::startGesture(World& world)
{
    const auto& body = kit_->model->body;
    const GestureTask task = gesture_;
    const Gesture& g = world.gesture(task.instance, task.gesture);
    if (g.algorithm == "Keyframe") {
        // The clip named by the hand shape, at the parameter's speed (0: its own), in place.
        stopGesture();
        standUp();
        startBlend();
        keyframe_ = kit_->keyframe(g.handShape);
        freePlay_ = false;
        keyTime_ = 0;
        keySpeed_ = g.parameter > 0 ? g.parameter : 1;
        keyDone_ = false;
        busy_ = true;
        activity_ = Activity::Reaching;
        if (!keyframe_)  // the scenario player refuses such a gesture before it plays
            endReach(world, handFrame(0), {});
        return;
    }
    stopKeyframe();
    if (g.algorithm == "Sit") {
        // The gesture's matrix is where the pelvis goes; its parameter, seconds to get there.
        stopGesture();
        // (A file may say anything: the count stays within a day of frames.)
        const double wanted = g.parameter > 0 ? std::min(g.parameter / secondsPerFrame_, 86400.0 * 25) : 0;
        const int frames = static_cast<int>(std::lround(wanted));
        sit_.start(pose_, targetOf(world, task), frames);
        sitting_ = true;
        seated_ = false;
        busy_ = true;
        activity_ = Activity::Reaching;
        return;
    }
    handSide_ = task.hand == Hand::Left ? 0 : 1;
    if (!gesturing_ && !seated_) {
        // From standing where the actor is (a blend still running is cut short).
        pose_ = body.standing(placementIso(position_, yaw_));
        blend_ = 0;
    }
    push_.start(pose_, handSide_, targetOf(world, task));
    push_.look(useLook_ ? std::optional<Eigen::Vector3d>(world.gestureTarget(task).translation()) : std::nullopt);
    gesturing_ = true;
    following_ = false;
    reached_ = false;
    shape_ = kit_->resources.hand(g.handShape);
    fingersFrom_ = pose_.angles;
    busy_ = true;
    activity_ = Activity::Reaching;
}

void ArticulatedActor::update(World& world, double seconds)
{
    switch (activity_) {
    case Activity::Idle: break;
    case Activity::TurnToPath:
        if (turnTowards(yaw_, pathYaw_, options_.turnRate * seconds)) {
            activity_ = Activity::Walking;
            startWalking();
        }
        break;
    case Activity::Walking: walk(options_.speed * seconds); break;
    case Activity::TurnToTarget:
        if (!target_.turn || turnTowards(yaw_, target_.yaw, options_.turnRate * seconds)) {
            activity_ = Activity::Idle;
            busy_ = false;
        }
        break;
    case Activity::Reaching: break;
    }
    if (approaching_ && activity_ == Activity::Idle) {
        approaching_ = false;
        startGesture(world);
    }
    secondsPerFrame_ = seconds;
    ride(world);
    pose(world, seconds);
    if (holding())
        world.handMoved(*this, Affine(handFrame(holding()->hand == Hand::Left ? 0 : 1).matrix()));
}

void ArticulatedActor::pose(World& world, double seconds)
{
    const auto& body = kit_->model->body;
    const Eigen::Isometry3d placement = placementIso(position_, yaw_);
    if (sitting_) {
        if (sit_.step(pose_)) {
            sitting_ = false;
            seated_ = true;
            endReach(world, sit_.pelvis(pose_), sit_.error());
        }
        return;
    }
    if (gesturing_) {
        const bool ended = push_.step(pose_, targetOf(world, gesture_));
        if (shape_) {
            const double t = push_.reachFrames() > 0 ? static_cast<double>(push_.frame()) / push_.reachFrames() : 1;
            for (const int d : body.fingerDofs[static_cast<std::size_t>(handSide_)])
                pose_.angles[d] = fingersFrom_[d];
            actor::shapeHand(body, *shape_, handSide_, std::clamp(t, 0.0, 1.0), pose_.angles);
            if (push_.phase() != actor::PushPhase::Reaching)
                actor::shapeHand(body, *shape_, handSide_, 1, pose_.angles);
        }
        if (!useLook_)
            applyLook();
        else
            gaze_.reset();
        if (ended && !reached_) {
            reached_ = true;
            const Gesture& g = world.gesture(gesture_.instance, gesture_.gesture);
            following_ = g.follow && !g.part.empty();
            endReach(world, push_.hand(), push_.reachError());
        }
        return;
    }
    if (seated_)
        return;  // the seat's posture, until the actor stands up
    // Walking: the cycle at the distance walked; otherwise standing.
    Eigen::Isometry3d rootLocal;
    Eigen::VectorXd angles;
    if (activity_ == Activity::Walking) {
        kit_->cycle.sample(distance_, rootLocal, angles);
    } else if (keyframe_) {
        keyTime_ = std::min(keyTime_ + seconds * keySpeed_, keyframe_->duration());
        keyframe_->sample(keyTime_, rootLocal, angles);
    } else {
        const actor::Pose standing = body.standing(Eigen::Isometry3d::Identity());
        rootLocal = standing.root;
        angles = standing.angles;
    }
    if (blend_ > 0) {
        const double w = blend_;
        rootLocal = Eigen::Translation3d(blendRoot_.translation() * w + rootLocal.translation() * (1 - w)) *
                    Eigen::Quaterniond(rootLocal.rotation()).slerp(w, Eigen::Quaterniond(blendRoot_.rotation()));
        angles = blendAngles_ * w + angles * (1 - w);
        blend_ = blendSeconds_ > 0 ? std::max(0.0, blend_ - seconds / blendSeconds_) : 0;
    }
    pose_.root = placement * rootLocal;
    pose_.angles = angles;
    if (keyframe_ && !keyDone_ && !(keyTime_ < keyframe_->duration())) {
        keyDone_ = true;
        if (freePlay_)
            stopKeyframe();
        else
            endReach(world, handFrame(gesture_.hand == Hand::Left ? 0 : 1), {});
    }
    if (activity_ == Activity::Walking && blend_ == 0)
        plantFeet();
    else
        planted_ = {};
    applyLook();
}

void ArticulatedActor::plantFeet()
{
    const auto& body = kit_->model->body;
    std::vector<Eigen::Isometry3d> world;
    body.skeleton.forward(pose_.root, pose_.angles, world);
    for (int side = 0; side < 2; ++side) {
        const auto s = static_cast<std::size_t>(side);
        if (body.toes[s] < 0 || legs_[s].dofs().empty() || !kit_->cycle.footDown(distance_, side)) {
            planted_[s].reset();
            continue;
        }
        const Eigen::Vector3d toe = world[static_cast<std::size_t>(body.toes[s])].translation();
        if (!planted_[s]) {
            planted_[s] = toe;
            continue;
        }
        // Held where it went down; its height is the cycle's (the foot rolls).
        const Eigen::Vector3d target(planted_[s]->x(), toe.y(), planted_[s]->z());
        legs_[s].task(0).target = Eigen::Isometry3d(Eigen::Translation3d(target));
        legs_[s].solve(pose_);
    }
}

}  // namespace somod::runtime
