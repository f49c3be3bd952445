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

const Affine& Instance::partFrame(std::uint32_t part) const
{
    if (stamps_[part] != generation_)
        displacement(part);
    return partFrames_[part];
}

// A part's displacement in object coordinates is its actions taken in its own frame
// (before its positioning matrix) and carried by its parent's displacement:
// D(part) = D(parent) * M * A_k(t_k) ... A_1(t_1) * M^-1. Computed for the part asked for
// and its ancestors only, each once a generation (the parents are acyclic).
const Affine& Instance::displacement(std::uint32_t part) const
{
    if (stamps_[part] == generation_)
        return displacements_[part];
    const auto& pairs = definition_->pairs();
    Affine motion = Affine::Identity();
    for (const auto pair : definition_->pairsOfPart(part))
        motion = definition_->motion(pairs[pair].action).at(pairs_[pair].parameter) * motion;
    Affine own = definition_->rest(part) * motion * definition_->restInverse(part);
    const auto parent = definition_->parents()[part];
    displacements_[part] = parent >= 0 ? displacement(static_cast<std::uint32_t>(parent)) * own : own;
    partFrames_[part] = frame_ * displacements_[part];
    stamps_[part] = generation_;
    return displacements_[part];
}

}  // namespace somod::runtime
