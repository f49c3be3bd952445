#pragma once

#include <cstddef>

#include "somod/common/smartobject.h"

namespace somod::bench {

// A valid smart object of a given size, shaped like the appendix objects: for each behavior
// `instructionsPerBehavior` instructions that reference the other features (variables,
// positions, gestures, commands, earlier behaviors), with If blocks and user instructions.
// The other features grow with the behaviors (one part, action and gesture per 10 behaviors,
// one command line, position and variable per 5). Deterministic.
SmartObject generateObject(std::size_t behaviors, std::size_t instructionsPerBehavior);

}  // namespace somod::bench
