#pragma once

// What AgWorld keeps of each actor beside the Scene's user (agworld.h).

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/agworld.h"
#include "somod/runtime/kinematicactor.h"

namespace somod::runtime {

struct AgWorld::Actor {
    // The body, one of the two (owned by the Scene).
    KinematicActor* kinematic = nullptr;
    ArticulatedActor* articulated = nullptr;
    // vhperceive's settings, kept from one call to the next.
    double range = 10000;
    double fov = 120;
    double speed = 1200;  // mm/s, what vhwalkspeed asked (avoidance may hold the body at 0)
    int waiting = 0;      // frames avoidance holds it still
    std::optional<Vector> look;
    // The clips vhloadkf loaded, by name (the articulated body plays them by address).
    std::map<std::string, std::unique_ptr<actor::KeyframeMotion>, std::less<>> clips;

    const SmartObjUser& user() const
    {
        return kinematic ? static_cast<const SmartObjUser&>(*kinematic) : static_cast<const SmartObjUser&>(*articulated);
    }
    bool bodyWalking() const { return kinematic ? kinematic->walking() : articulated->walking(); }
    void setSpeed(double mmPerSecond) const
    {
        if (kinematic)
            kinematic->setSpeed(mmPerSecond);
        else
            articulated->setSpeed(mmPerSecond);
    }
};

}  // namespace somod::runtime
