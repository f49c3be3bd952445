#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/definition.h"
#include "somod/runtime/transform.h"

namespace somod::runtime {

// A smart object placed in a scene: its definition (shared with the other instances of the
// same file), its place, and its state: variables, positions (SetPos changes them), the
// parameter of each (part, action) pair, and the commands running.
class Instance {
public:
    Instance(std::string name, std::shared_ptr<const Definition> definition, const Vector& position, double yaw);

    const std::string& name() const { return name_; }
    const Definition& definition() const { return *definition_; }
    const Affine& frame() const { return frame_; }
    const Vector& position() const { return position_; }
    double yaw() const { return yaw_; }

    std::vector<double> variables;
    std::vector<Position> positions;           // object coordinates
    std::vector<std::uint32_t> slotUsers;      // users associated with each position now

    double parameter(std::uint32_t pair) const { return parameters_[pair]; }
    bool moved(std::uint32_t pair) const { return moved_[pair] != 0; }

    // Commands (DoCmd): every line of the group moves its pair from ini to end by inc per
    // frame. A command that takes over a pair another one is moving ends that line.
    std::uint32_t startCommand(std::uint32_t group, std::uint32_t owner);
    bool commandDone(std::uint32_t handle) const { return commands_[handle].pending == 0; }
    std::uint32_t commandOwner(std::uint32_t handle) const { return commands_[handle].owner; }
    std::uint32_t commandGroup(std::uint32_t handle) const { return commands_[handle].group; }
    void releaseCommand(std::uint32_t handle);
    // Advances every moving pair one frame; appends the commands that ended to `ended`.
    void advance(std::vector<std::uint32_t>& ended);
    bool animating() const { return !moving_.empty(); }

    // The frame a part moves with (World::partFrame), and whether a command moves it now.
    const Affine& partFrame(std::uint32_t part) const;
    bool partMoving(std::uint32_t part) const;

private:
    struct ActiveCommand {
        std::uint32_t group = 0;
        std::uint32_t owner = 0;
        std::uint32_t pending = 0;  // lines still moving
        bool inUse = false;
    };
    struct Driver {
        std::uint32_t command = none;
        double end = 0;
        double step = 0;
    };
    void finishLine(std::uint32_t pair, std::vector<std::uint32_t>* ended);
    void updateFrames() const;

    std::string name_;
    std::shared_ptr<const Definition> definition_;
    Vector position_;
    double yaw_;
    Affine frame_;
    std::vector<double> parameters_;
    std::vector<std::uint8_t> moved_;
    std::vector<Driver> drivers_;       // by pair
    std::vector<std::uint32_t> moving_;  // pairs being moved, in the order they started
    std::vector<ActiveCommand> commands_;
    std::vector<std::uint32_t> freeCommands_;
    std::vector<ActionMotion> motions_;  // by action
    std::vector<Affine> rest_;           // positioning matrix of each part, and its inverse
    std::vector<Affine> restInverse_;
    mutable std::vector<Affine> partFrames_;
    mutable bool framesDirty_ = true;
};

}  // namespace somod::runtime
