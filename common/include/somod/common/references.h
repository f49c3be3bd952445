#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/smartobject.h"

namespace somod {

// A place that names a feature: a field of another feature or an argument of an instruction.
struct Usage {
    FeatureKind in = FeatureKind::Behavior;  // the kind of feature that names it
    std::size_t index = 0;                   // which one
    std::size_t instruction = npos;          // for a plan: the instruction
    std::size_t argument = npos;             // and its argument
    std::string description;                 // "behavior 'open_1', line 3: DoCmd open_1"
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// Every place that names the feature of `kind` called `name`.
std::vector<Usage> usages(const SmartObject& object, FeatureKind kind, std::string_view name);

// Renames feature `index` of `kind` to `to`. When no other feature of that kind keeps the old
// name (position slots and command lines share names), every reference follows. Returns the
// number of references changed.
std::size_t renameFeature(SmartObject& object, FeatureKind kind, std::size_t index, const std::string& to);

// The name of feature `index` of `kind`.
const std::string& featureName(const SmartObject& object, FeatureKind kind, std::size_t index);
std::string& featureName(SmartObject& object, FeatureKind kind, std::size_t index);
std::size_t featureCount(const SmartObject& object, FeatureKind kind);

}  // namespace somod
