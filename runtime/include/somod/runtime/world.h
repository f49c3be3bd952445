#pragma once

#include <cstdint>

#include "somod/common/smartobject.h"
#include "somod/runtime/transform.h"

namespace somod::runtime {

class SmartObjUser;

// A place to go: a world position and, when `turn`, the yaw to face there.
struct Target {
    Vector position = Vector::Zero();
    double yaw = 0;
    bool turn = false;
};

// A gesture as a plan asks for it (UserDoGest gest hand).
struct GestureTask {
    std::uint32_t instance = 0;
    std::uint32_t gesture = 0;  // in the instance's definition
    Hand hand = Hand::Right;    // the hand asked for, else the one the shape was modeled for
};

// A part a user rides with (UserAttachTo).
struct Attachment {
    std::uint32_t instance = 0;
    std::uint32_t part = 0;
};

// A part a user's hand holds (taken by a take gesture, until a put gesture).
struct Held {
    std::uint32_t instance = 0;
    std::uint32_t part = 0;
    Hand hand = Hand::Right;
};

// What users may ask of the scene they act in.
class World {
public:
    virtual ~World() = default;
    // Where an instance stands.
    virtual Affine instanceFrame(std::uint32_t instance) const = 0;
    // The frame a part moves with: the instance's placement times the part's displacement
    // from rest (its own actions and its parents'). A point fixed to the part at q (object
    // coordinates, at rest) is at partFrame * q in the world.
    virtual Affine partFrame(std::uint32_t instance, std::uint32_t part) const = 0;
    virtual const Gesture& gesture(std::uint32_t instance, std::uint32_t gesture) const = 0;
    // Whether a command is moving the part now.
    virtual bool partMoving(std::uint32_t instance, std::uint32_t part) const = 0;
    // The hand's world transform a gesture asks for, now (it follows its part).
    virtual Affine gestureTarget(const GestureTask& task) const = 0;
    // A user reports the end of a gesture's reaching phase: where its hand is then (world)
    // and how far from the target (millimetres, degrees). Take and put (thesis 4.4.3)
    // happen here: a take gesture's part then rides the hand (the user holds it), a put
    // gesture's part stays where the hand leaves it, back in its object's hierarchy.
    virtual void reachEnded(SmartObjUser& user, const GestureTask& task, const Affine& hand, double errorMm,
                            double errorDeg) = 0;
    // A user that holds a part reports where the holding hand is, once a frame after it moved.
    virtual void handMoved(const SmartObjUser& user, const Affine& hand) = 0;
};

}  // namespace somod::runtime
