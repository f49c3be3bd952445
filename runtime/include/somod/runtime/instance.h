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
class alignas(64) Instance {
    // (Layout: what advancing a frame reads comes first, in one cache line.)
    // A (part, action) pair: its parameter, whether a command has set it, and the command
    // moving it now (none when none does), to where and by how much a frame.
    struct PairState {
        double parameter = 0;
        double end = 0;
        double step = 0;
        std::uint32_t command = none;
        std::uint8_t moved = 0;
    };
    std::vector<std::uint32_t> moving_;  // pairs being moved, in the order they started
    std::vector<PairState> pairs_;       // by pair
    // The part frames are computed when asked for, each once after a change: a part's is
    // current when its stamp is the generation, which a change moves on.
    std::uint64_t generation_ = 1;

public:
    Instance(std::string name, std::shared_ptr<const Definition> definition, const Vector& position, double yaw);

    const std::string& name() const { return name_; }
    const Definition& definition() const { return *definition_; }
    const Affine& frame() const { return frame_; }
    const Vector& position() const { return position_; }
    double yaw() const { return yaw_; }
    // Puts the instance elsewhere (aglib's vosetpos): its parts, positions and gestures go with
    // it; a part in a user's hand stays there.
    void moveTo(const Vector& position, double yaw);

    std::vector<double> variables;
    std::vector<Position> positions;           // object coordinates
    std::vector<std::uint32_t> slotUsers;      // users associated with each position now

    double parameter(std::uint32_t pair) const { return pairs_[pair].parameter; }
    bool moved(std::uint32_t pair) const { return pairs_[pair].moved != 0; }

    // Commands (DoCmd): every line of the group moves its pair from ini to end by inc per
    // frame. A command that takes over a pair another one is moving ends that line.
    std::uint32_t startCommand(std::uint32_t group, std::uint32_t owner);
    // The same, with a tag kept for the command (commandTag); appends to `takenOver` the
    // commands that ended because this one took their last moving lines.
    std::uint32_t startCommand(std::uint32_t group, std::uint32_t owner, std::uint32_t tag,
                               std::vector<std::uint32_t>& takenOver);
    bool commandDone(std::uint32_t handle) const { return commands_[handle].pending == 0; }
    std::uint32_t commandOwner(std::uint32_t handle) const { return commands_[handle].owner; }
    std::uint32_t commandGroup(std::uint32_t handle) const { return commands_[handle].group; }
    std::uint32_t commandTag(std::uint32_t handle) const { return commands_[handle].tag; }
    void releaseCommand(std::uint32_t handle);
    // Advances every moving pair one frame; appends the commands that ended to `ended`.
    void advance(std::vector<std::uint32_t>& ended);
    bool animating() const { return !moving_.empty(); }
    // Asks for what advance() reads to be brought into the cache (a hint, nothing else).
    void prefetchMotion() const
    {
        __builtin_prefetch(moving_.data());
        __builtin_prefetch(pairs_.data());
    }
    // The same for what a plan thread reads first: variables and positions' users.
    void prefetchState() const
    {
        __builtin_prefetch(variables.data());
        __builtin_prefetch(slotUsers.data());
    }

    // The frame a part moves with (World::partFrame), and whether a command moves it now.
    const Affine& partFrame(std::uint32_t part) const;
    bool partMoving(std::uint32_t part) const;

    // Take and put (thesis 4.4.3). A taken part rides a hand: `carry` sets the frame it moves
    // with (World::partFrame), its children's follow it, its commands go on moving where it
    // would be. `setDown` ends the ride with the part at `frame`, back in the hierarchy
    // there: it keeps that place relative to its parent from then on.
    void carry(std::uint32_t part, const Affine& frame);
    void setDown(std::uint32_t part, const Affine& frame);
    bool carried(std::uint32_t part) const;
    // Where the hierarchy puts a part, riding or not.
    const Affine& homeFrame(std::uint32_t part) const;

private:
    struct ActiveCommand {
        std::uint32_t group = 0;
        std::uint32_t owner = 0;
        std::uint32_t pending = 0;  // lines still moving
        std::uint32_t tag = none;
        bool inUse = false;
    };
    std::uint32_t start(std::uint32_t group, std::uint32_t owner, std::uint32_t tag,
                        std::vector<std::uint32_t>* takenOver);
    void finishLine(std::uint32_t pair, std::vector<std::uint32_t>* ended);
    const Affine& displacement(std::uint32_t part) const;
    Affine ownMotion(std::uint32_t part) const;

    std::string name_;
    std::shared_ptr<const Definition> definition_;
    Vector position_;
    double yaw_;
    Affine frame_;
    std::vector<ActiveCommand> commands_;
    std::vector<std::uint32_t> freeCommands_;
    mutable std::vector<Affine> partFrames_;
    mutable std::vector<Affine> displacements_;  // by part, in object coordinates
    mutable std::vector<std::uint64_t> stamps_;  // by part
    // Rides and put-down places, out of line and made when a part is first taken.
    struct Ride {
        std::uint32_t part;
        Affine frame;
    };
    struct Taken {
        std::vector<Ride> rides;
        std::vector<Affine> setDown;             // by part, relative to the parent's displacement
        mutable std::vector<Affine> rideFrames;  // by part, the frames partFrame gives while riding
    };
    std::unique_ptr<Taken> taken_;
    Taken& taken();
    // The ride of `part`, or null (none without a take).
    const Ride* findRide(std::uint32_t part) const;
};

}  // namespace somod::runtime
