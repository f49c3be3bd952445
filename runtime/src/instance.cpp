#include "somod/runtime/instance.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime {

Instance::Instance(std::string name, std::shared_ptr<const Definition> definition, const Vector& position, double yaw)
    : name_(std::move(name)), definition_(std::move(definition)), position_(position), yaw_(yaw),
      frame_(placement(position, yaw))
{
    const auto& model = definition_->model();
    for (const auto& variable : model.variables)
        variables.push_back(variable.value);
    positions = model.positions;
    slotUsers.assign(positions.size(), 0);
    const auto pairs = definition_->pairs().size();
    parameters_.assign(pairs, 0);
    moved_.assign(pairs, 0);
    drivers_.assign(pairs, {});
    for (const auto& action : model.actions)
        motions_.emplace_back(action);
    for (const auto& part : model.parts) {
        rest_.push_back(toAffine(part.matrix));
        restInverse_.push_back(rest_.back().inverse());
    }
    partFrames_.assign(model.parts.size(), frame_);
}

std::uint32_t Instance::startCommand(std::uint32_t group, std::uint32_t owner)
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
    command = {group, owner, 0, true};
    for (const auto& line : definition_->command(group)) {
        auto& driver = drivers_[line.pair];
        if (driver.command != none)
            finishLine(line.pair, nullptr);  // taken over: that command's line ends here
        parameters_[line.pair] = line.ini;
        moved_[line.pair] = 1;
        framesDirty_ = true;
        if (line.ini == line.end)
            continue;
        driver = {handle, line.end, std::copysign(line.inc, line.end - line.ini)};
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
    auto& driver = drivers_[pair];
    auto& command = commands_[driver.command];
    if (--command.pending == 0 && ended)
        ended->push_back(driver.command);
    driver.command = none;
    moving_.erase(std::find(moving_.begin(), moving_.end(), pair));
}

void Instance::advance(std::vector<std::uint32_t>& ended)
{
    if (moving_.empty())
        return;
    framesDirty_ = true;
    // Copy: finishing a line changes the list.
    const auto moving = moving_;
    for (const auto pair : moving) {
        auto& driver = drivers_[pair];
        auto& parameter = parameters_[pair];
        parameter += driver.step;
        if ((driver.step > 0 && parameter >= driver.end) || (driver.step < 0 && parameter <= driver.end)) {
            parameter = driver.end;
            finishLine(pair, &ended);
        }
    }
}

bool Instance::partMoving(std::uint32_t part) const
{
    for (const auto pair : definition_->pairsOfPart(part))
        if (drivers_[pair].command != none)
            return true;
    return false;
}

const Affine& Instance::partFrame(std::uint32_t part) const
{
    if (framesDirty_)
        updateFrames();
    return partFrames_[part];
}

// A part's displacement in object coordinates is its actions taken in its own frame
// (before its positioning matrix) and carried by its parent's displacement:
// D(part) = D(parent) * M * A_k(t_k) ... A_1(t_1) * M^-1.
void Instance::updateFrames() const
{
    const auto& parents = definition_->parents();
    const auto& pairs = definition_->pairs();
    std::vector<Affine> displacement(partFrames_.size(), Affine::Identity());
    for (const auto part : definition_->partOrder()) {
        Affine motion = Affine::Identity();
        for (const auto pair : definition_->pairsOfPart(part))
            motion = motions_[pairs[pair].action].at(parameters_[pair]) * motion;
        Affine own = rest_[part] * motion * restInverse_[part];
        const auto parent = parents[part];
        displacement[part] = parent >= 0 ? displacement[static_cast<std::size_t>(parent)] * own : own;
        partFrames_[part] = frame_ * displacement[part];
    }
    framesDirty_ = false;
}

}  // namespace somod::runtime
