#pragma once

#include <cstdint>

#include "somod/common/mesh/indexedfaceset.h"

namespace somod::mesh {

// Regular tilings named by the degree of their vertices (thesis 3.3: k = 3, 4, 5, 6): hexagons,
// squares, rows of squares alternating with rows of triangles (the elongated triangular tiling),
// and triangles.
enum class Tiling { Hexagons = 3, Quads = 4, ElongatedTriangles = 5, Triangles = 6 };

// A torus of columns x rows vertices tiled so that every vertex has the tiling's degree: closed,
// genus 1, and 2 * columns * rows triangles once its polygons are split. Both counts must be even
// (and at least 4, so that no two vertices are joined twice).
IndexedFaceSet torus(Tiling tiling, std::uint32_t columns, std::uint32_t rows, float majorRadius = 3.0f,
                     float minorRadius = 1.0f);

// A flat patch of columns x rows vertices on the unit square: a disk with one boundary loop.
IndexedFaceSet grid(Tiling tiling, std::uint32_t columns, std::uint32_t rows);

// The same mesh with its vertices numbered in a random order (faces keep their order), as a mesh
// read from a file without locality would be.
IndexedFaceSet shuffledVertices(const IndexedFaceSet& input, std::uint64_t seed);

}  // namespace somod::mesh
