#include "somod/runtime/instance.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime {

Instance::Instance(std::string name, std::shared_ptr<const Definition> definition, const Vector& position, double yaw)
    : name_(std::move(name)), definition_(std::move(definition)), position_(position), yaw_(yaw),
      frame_(placement(position, yaw))
{
    const auto& model = definition_->model();
    // What a frame uses, allocated together (next to each other on the heap), the rest after.
    const auto pairs = definition_->pairs().size();
    pairs_.assign(pairs, {});
    moving_.reserve(pairs);  // a pair moves at most once at a time
    variables.reserve(model.variables.size());
    for (const auto& variable : model.variables)
        variables.push_back(variable.value);
    slotUsers.assign(model.positions.size(), 0);
    commands_.reserve(pairs);
    positions = model.positions;
    partFrames_.assign(model.parts.size(), frame_);
    displacements_.assign(model.parts.size(), Affine::Identity());
    stamps_.assign(model.parts.size(), 0);
}

void Instance::moveTo(const Vector& position, double yaw)
{
    position_ = position;
    yaw_ = yaw;
    frame_ = placement(position, yaw);
    ++generation_;
}

std::uint32_t Instance::startCommand(std::uint32_t group, std::uint32_t owner)
{
    return start(group, owner, none, nullptr);
}

std::uint32_t Instance::startCommand(std::uint32_t group, std::uint32_t owner, std::uint32_t tag,
                                     std::vector<std::uint32_t>& takenOver)
{
    return start(group, owner, tag, &takenOver);
}

std::uint32_t Instance::start(std::uint32_t group, std::uint32_t owner, std::uint32_t tag,
                              std::vector<std::uint32_t>* takenOver)
{
    std::uint32_t handle = 0;
    if (!freeCommands_.empty()) {
        handle = freeCommands_.back();
        freeCommands_.pop_back();
    } else {
        handle = static_cast<std::uint32_t>(commands_.size());
        commands_.emplace_back();
    }
    auto& command = commands_[handle];
    command = {group, owner, 0, tag, true};
    for (const auto& line : definition_->command(group)) {
        auto& state = pairs_[line.pair];
        if (state.command != none)
            finishLine(line.pair, takenOver);  // taken over: that command's line ends here
        state.parameter = line.ini;
        state.moved = 1;
        ++generation_;
        if (line.ini == line.end)
            continue;
        state.command = handle;
        state.end = line.end;
        state.step = std::copysign(line.inc, line.end - line.ini);
        moving_.push_back(line.pair);
        ++command.pending;
    }
    return handle;
}

void Instance::releaseCommand(std::uint32_t handle)
{
    commands_[handle].inUse = false;
    freeCommands_.push_back(handle);
}

void Instance::finishLine(std::uint32_t pair, std::vector<std::uint32_t>* ended)
{
    auto& state = pairs_[pair];
    auto& command = commands_[state.command];
    if (--command.pending == 0 && ended)
        ended->push_back(state.command);
    state.command = none;
    moving_.erase(std::find(moving_.begin(), moving_.end(), pair));
}

void Instance::advance(std::vector<std::uint32_t>& ended)
{
    if (moving_.empty())
        return;
    ++generation_;
    // A pair is in the list once; the lines that end leave it, the others keep their order.
    std::size_t kept = 0;
    for (const auto pair : moving_) {
        auto& state = pairs_[pair];
        state.parameter += state.step;
        if ((state.step > 0 && state.parameter >= state.end) || (state.step < 0 && state.parameter <= state.end)) {
            state.parameter = state.end;
            auto& command = commands_[state.command];
            if (--command.pending == 0)
                ended.push_back(state.command);
            state.command = none;
            continue;
        }
        moving_[kept++] = pair;
    }
    moving_.resize(kept);
}

bool Instance::partMoving(std::uint32_t part) const
{
    for (const auto pair : definition_->pairsOfPart(part))
        if (pairs_[pair].command != none)
            return true;
    return false;
}

const Affine& Instance::homeFrame(std::uint32_t part) const
{
    if (stamps_[part] != generation_)
        displacement(part);
    return partFrames_[part];
}

const Affine& Instance::partFrame(std::uint32_t part) const
{
    if (!taken_ || taken_->rides.empty())
        return homeFrame(part);
    // The nearest riding part on the way to the root carries this one.
    const auto& parents = definition_->parents();
    for (auto p = static_cast<std::int64_t>(part); p >= 0; p = parents[static_cast<std::size_t>(p)]) {
        const Ride* ride = findRide(static_cast<std::uint32_t>(p));
        if (!ride)
            continue;
        auto& frame = taken_->rideFrames[part];
        frame = ride->part == part ? ride->frame
                                   : ride->frame * homeFrame(ride->part).inverse() * homeFrame(part);
        return frame;
    }
    return homeFrame(part);
}

const Instance::Ride* Instance::findRide(std::uint32_t part) const
{
    if (!taken_)
        return nullptr;
    const auto& rides = taken_->rides;
    const auto ride = std::find_if(rides.begin(), rides.end(), [part](const Ride& r) { return r.part == part; });
    return ride == rides.end() ? nullptr : &*ride;
}

bool Instance::carried(std::uint32_t part) const
{
    return findRide(part) != nullptr;
}

Instance::Taken& Instance::taken()
{
    if (!taken_) {
        taken_ = std::make_unique<Taken>();
        taken_->setDown.assign(partFrames_.size(), Affine::Identity());
        taken_->rideFrames.assign(partFrames_.size(), Affine::Identity());
    }
    return *taken_;
}

void Instance::carry(std::uint32_t part, const Affine& frame)
{
    auto& rides = taken().rides;
    const auto ride = std::find_if(rides.begin(), rides.end(), [part](const Ride& r) { return r.part == part; });
    if (ride != rides.end())
        ride->frame = frame;
    else
        rides.push_back({part, frame});
}

void Instance::setDown(std::uint32_t part, const Affine& frame)
{
    auto& taken = this->taken();
    std::erase_if(taken.rides, [part](const Ride& r) { return r.part == part; });
    // frame = frame_ * D(parent) * S * own, so S = (frame_ * D(parent))^-1 * frame * own^-1.
    const auto parent = definition_->parents()[part];
    const Affine above = parent >= 0 ? frame_ * displacement(static_cast<std::uint32_t>(parent)) : frame_;
    taken.setDown[part] = above.inverse() * frame * ownMotion(part).inverse();
    ++generation_;
}

// A part's own motion in object coordinates: its actions taken in its own frame (before its
// positioning matrix), M * A_k(t_k) ... A_1(t_1) * M^-1.
Affine Instance::ownMotion(std::uint32_t part) const
{
    const auto& pairs = definition_->pairs();
    Affine motion = Affine::Identity();
    for (const auto pair : definition_->pairsOfPart(part))
        motion = definition_->motion(pairs[pair].action).at(pairs_[pair].parameter) * motion;
    return definition_->rest(part) * motion * definition_->restInverse(part);
}

// A part's displacement in object coordinates is its own motion carried by its parent's
// displacement, D(part) = D(parent) * S * own, where S is the place a put left it in (the
// identity until then). Computed for the part asked for and its ancestors only, each once a
// generation (the parents are acyclic).
const Affine& Instance::displacement(std::uint32_t part) const
{
    if (stamps_[part] == generation_)
        return displacements_[part];
    Affine own = ownMotion(part);
    if (taken_)
        own = taken_->setDown[part] * own;
    const auto parent = definition_->parents()[part];
    displacements_[part] = parent >= 0 ? displacement(static_cast<std::uint32_t>(parent)) * own : own;
    partFrames_[part] = frame_ * displacements_[part];
    stamps_[part] = generation_;
    return displacements_[part];
}

}  // namespace somod::runtime
