#pragma once

// The model's transforms (somod/common/transform.h) under the runtime's names, so that
// runtime::Affine and the rest read as they always have.
#include "somod/common/transform.h"

namespace somod::runtime {

using somod::ActionMotion;
using somod::Affine;
using somod::hasYaw;
using somod::placement;
using somod::toAffine;
using somod::toVec3;
using somod::toVector;
using somod::Vector;
using somod::yawOf;

}  // namespace somod::runtime
