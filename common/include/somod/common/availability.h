#pragma once

#include <span>
#include <vector>

#include "somod/common/nametable.h"
#include "somod/common/smartobject.h"

namespace somod {

// Whether a behavior can be selected by a user now (thesis 4.4.4, SPEC.md section 4): it must
// be user selectable, and every CheckVar that opens its own plan (one or more in a row, before
// any other instruction) must hold for the current variable values. A UseIndex among them
// applies to the CheckVar right after it.
struct Availability {
    bool available = false;
    // The opening CheckVars that do not hold, in plan order; empty when the behavior is
    // available, and for one that is not user selectable.
    std::vector<const Instruction*> failing;
};

// A CheckVar that opens a plan, and the UseIndex that applies to it, if one does.
struct OpeningCheck {
    const Instruction* check = nullptr;
    const Instruction* useIndex = nullptr;
};

// The CheckVars that open `behavior`'s plan, in plan order: the plan's first instructions up to
// the first that is neither CheckVar nor UseIndex.
std::vector<OpeningCheck> openingChecks(const Behavior& behavior);

// `values` holds one value per object variable, in the object's order.
Availability availability(const NameTable& names, const Behavior& behavior, std::span<const double> values);

// The initial values of the object's variables.
std::vector<double> initialValues(const SmartObject& object);

// The user-selectable behaviors available with these values, in file order.
std::vector<const Behavior*> availableInteractions(const SmartObject& object, const NameTable& names,
                                                   std::span<const double> values);

}  // namespace somod
