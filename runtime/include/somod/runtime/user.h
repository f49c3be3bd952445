#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/runtime/transform.h"
#include "somod/runtime/world.h"

namespace somod::runtime {

// The user of a smart object (thesis 4.3.3): what the interpreter calls for user
// instructions. A long instruction (UserGoTo, UserDoGest) starts with goTo() or doGesture()
// and keeps the user busy() until the user is done; update() advances the user one frame.
// Local ones (properties, attachment) complete at once. An interaction requested without a
// user has none: the interpreter then completes every user instruction at once.
//
// (Layout: a scene visits every user every frame, so what update() reads first, the flags
// and the attachment, sits with the virtual table pointer in the object's first cache line,
// where a subclass's first members follow; the rest is out of line.)
class alignas(64) SmartObjUser {
public:
    explicit SmartObjUser(std::string name);
    virtual ~SmartObjUser() = default;
    SmartObjUser(const SmartObjUser&) = delete;
    SmartObjUser& operator=(const SmartObjUser&) = delete;

    const std::string& name() const { return details_->name; }
    virtual Vector position() const = 0;
    virtual double yaw() const = 0;  // radians about +y, 0 facing +z

    virtual void goTo(const Target& target, World& world) = 0;
    virtual void doGesture(const GestureTask& task, World& world) = 0;
    virtual void update(World& world, double seconds) = 0;
    // Asks for what the next update() reads beyond the object's first cache line to be brought
    // into the cache (a hint, nothing else); it reads only that first line, which the caller
    // should have asked for a little before.
    virtual void prefetchUpdate() const {}
    // Whether the last long instruction is still running.
    bool busy() const { return busy_; }

    // The part the user's hand holds, set by the world when a take gesture's reach ends.
    std::optional<Held> holding() const { return holds_ ? std::optional<Held>(details_->held) : std::nullopt; }

    void attachTo(const Attachment& attachment, const World& world);
    void detach() { attachment_.reset(); }
    const std::optional<Attachment>& attachment() const { return attachment_; }

    // Properties are lower-cased text; a property may be held several times.
    void addProperty(std::string_view text);
    void removeProperty(std::string_view text);
    std::size_t countProperty(std::string_view text) const;
    const std::vector<std::string>& properties() const { return details_->properties; }
    static std::string lowerCase(std::string_view text);

protected:
    virtual void setPose(const Vector& position, double yaw) = 0;
    // Moves the user with its part by the part's motion since the last frame; call once
    // a frame, after the user's own movement.
    void ride(const World& world);
    // Room for a user to keep where its holding hand is (its own business; out of line).
    Affine& heldHand() { return details_->heldHand; }

    // Whether the last long instruction is still running; assigned like a bool. The scene the
    // user acts in keeps a copy of it beside the other users' (its waiting plan threads look
    // there, not in each user), which every assignment updates.
    class BusyFlag {
    public:
        BusyFlag& operator=(bool value)
        {
            value_ = value;
            if (copy_)
                (*copy_)[index_] = value;
            return *this;
        }
        operator bool() const { return value_; }

    private:
        friend class Scene;
        bool value_ = false;
        std::uint32_t index_ = 0;
        std::vector<std::uint8_t>* copy_ = nullptr;
    };
    BusyFlag busy_;

private:
    friend class Scene;
    struct Details {
        std::string name;
        Affine lastPartFrame = Affine::Identity();
        Affine heldHand = Affine::Identity();
        Held held;
        std::vector<std::string> properties;
    };
    void setHolding(const std::optional<Held>& held)
    {
        holds_ = held.has_value();
        if (held)
            details_->held = *held;
    }
    bool holds_ = false;  // (in the padding after busy_: the first cache line keeps its layout)
    std::optional<Attachment> attachment_;
    std::unique_ptr<Details> details_;
};

}  // namespace somod::runtime
