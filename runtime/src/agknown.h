#pragma once

// What the natural-language shell knows of a smart object (agdialog.h, docs/aglib.md): the words
// of its name, description, parts and interactions, and where to stand by it and look at it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "somod/runtime/agworld.h"

namespace somod::runtime::agdialog {

struct KnownInteraction {
    std::string name;
    // The words of its name and of the parts its plan works on (its commands' and gestures',
    // through the behaviors it calls): open_1 is open, 1, drawer (drawer1).
    std::vector<std::string> words;
    bool available = false;
};

struct KnownPart {
    std::uint32_t index = 0;
    std::vector<std::string> words;
};

struct KnownObject {
    int so = -1;
    std::string name;  // its aglib name
    std::vector<std::string> nameWords;
    // The words of its description (semantic name, intent, texts) and of its parts that no
    // interaction has: they name the object, they do not choose among its interactions.
    std::vector<std::string> described;
    std::vector<KnownPart> parts;
    std::vector<KnownInteraction> interactions;  // in file order
};

KnownObject know(const AgWorld& world, int so);

// Where a part is, in the world: where its first gesture puts the hand, else its frame's origin.
Vector partPoint(const AgWorld& world, int so, std::uint32_t part);
// Where an object is to look at: the middle of where its gestures put the hand; without
// gestures, its place at eye height (1600 mm above it).
Vector objectPoint(const AgWorld& world, int so);

// A place to stand by an object (its positions, in the world) and the facing there, on the floor.
struct Stand {
    Vector point;
    Vector facing;
};
// Its position nearest to `near`; none when it has no position.
std::optional<Stand> standNear(const AgWorld& world, int so, const Vector& near);

}  // namespace somod::runtime::agdialog
