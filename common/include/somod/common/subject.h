#pragma once

#include "somod/common/featurekind.h"

namespace somod {

// Which element of a smart object something is about: a feature (kind and index), one
// instruction of a behavior's plan, one argument of that instruction. An index of -1 is the
// object as a whole, or nothing in particular.
struct Subject {
    FeatureKind kind = FeatureKind::Part;
    int index = -1;
    int instruction = -1;  // in a behavior's plan
    int argument = -1;     // of that instruction

    bool known() const { return index >= 0; }
    friend bool operator==(const Subject&, const Subject&) = default;
};

}  // namespace somod
