#pragma once

// The BVH text checker that runs before Assimp (bvh.cpp): it reads the whole grammar with
// positions, reports the first mistake at its line and column, and on success gives the
// hierarchy and the motion header as the file writes them.

#include <string>
#include <string_view>

#include "somod/formats/bvh.h"

namespace somod::bvh::detail {

struct Checked {
    std::vector<Joint> joints;
    double frameTime = 0;
    std::size_t frameCount = 0;
};

// False, with one error in `sink`, when the text is not a BVH file Assimp reads as it means.
bool check(std::string_view bytes, DiagnosticSink& sink, Checked& out);

}  // namespace somod::bvh::detail
