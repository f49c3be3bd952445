#pragma once

#include <span>
#include <vector>

#include "somod/common/nametable.h"
#include "somod/common/smartobject.h"

namespace somod {

// Whether a behavior can be selected by a user now (thesis 4.4.4): it must be user
// selectable, and the first CheckVar of its own plan must hold for the current variable
// values. A UseIndex before that CheckVar applies to it when no other indexed instruction
// comes in between.
struct Availability {
    bool available = false;
    const Instruction* deciding = nullptr;  // the CheckVar that decided, if any
};

// `values` holds one value per object variable, in the object's order.
Availability availability(const NameTable& names, const Behavior& behavior, std::span<const double> values);

// The initial values of the object's variables.
std::vector<double> initialValues(const SmartObject& object);

// The user-selectable behaviors available with these values, in file order.
std::vector<const Behavior*> availableInteractions(const SmartObject& object, const NameTable& names,
                                                   std::span<const double> values);

}  // namespace somod
