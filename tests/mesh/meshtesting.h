#pragma once

// Meshes and comparisons shared by the mesh tests: random meshes of every kind the builder must
// take (closed, open, holes, polygons, genus 2), and faces compared as cyclic vertex sequences.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "somod/common/mesh/faces.h"
#include "somod/common/mesh/indexedfaceset.h"
#include "somod/common/mesh/primitives.h"
#include "somod/common/mesh/starvertex.h"

namespace somod::mesh::test {

using Cycle = std::vector<std::uint32_t>;

// A cycle rotated to start at its smallest vertex, so equal cycles compare equal.
inline Cycle canonical(Cycle cycle)
{
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    return cycle;
}

inline std::vector<Cycle> sortedCycles(std::vector<Cycle> cycles)
{
    for (auto& cycle : cycles)
        cycle = canonical(std::move(cycle));
    std::sort(cycles.begin(), cycles.end());
    return cycles;
}

inline std::vector<Cycle> inputFaces(const IndexedFaceSet& input)
{
    std::vector<Cycle> faces;
    for (std::size_t f = 0; f < input.faceCount(); ++f)
        faces.emplace_back(input.face(f).begin(), input.face(f).end());
    return sortedCycles(std::move(faces));
}

template <typename Mesh>
std::vector<Cycle> walkedFaces(Mesh& mesh)
{
    std::vector<Cycle> found;
    for (auto face : faces(mesh))
        found.push_back(faceVertices(face));
    return sortedCycles(std::move(found));
}

// Each cell of a torus or patch at random: a quad, two triangles (either diagonal), or half of a
// hexagon with the next cell; in a patch, some interior cells are left out as holes that share no
// vertex with each other, so that every vertex stays manifold.
inline IndexedFaceSet randomCells(std::uint32_t columns, std::uint32_t rows, bool wrap, std::uint64_t seed,
                                  double holeChance = 0.0)
{
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> chance(0, 1);
    IndexedFaceSet mesh;
    for (std::uint32_t j = 0; j < rows; ++j)
        for (std::uint32_t i = 0; i < columns; ++i)
            mesh.addVertex({static_cast<float>(i), static_cast<float>(j), static_cast<float>(chance(random))});
    const auto id = [&](std::uint32_t i, std::uint32_t j) { return (j % rows) * columns + i % columns; };
    const auto cellColumns = wrap ? columns : columns - 1;
    const auto cellRows = wrap ? rows : rows - 1;
    std::vector<char> hole(std::size_t{cellColumns} * cellRows, 0);
    const auto holeAt = [&](std::uint32_t i, std::uint32_t j) { return hole[std::size_t{j} * cellColumns + i] != 0; };
    if (!wrap)
        for (std::uint32_t j = 1; j + 1 < cellRows; ++j)
            for (std::uint32_t i = 1; i + 1 < cellColumns; ++i) {
                bool free = true;
                for (std::uint32_t b = j - 1; b <= j + 1; ++b)
                    for (std::uint32_t a = i - 1; a <= i + 1; ++a)
                        free = free && !holeAt(a, b);
                if (free && chance(random) < holeChance)
                    hole[std::size_t{j} * cellColumns + i] = 1;
            }
    for (std::uint32_t j = 0; j < cellRows; ++j)
        for (std::uint32_t i = 0; i < cellColumns; ++i) {
            if (holeAt(i, j))
                continue;
            const double pick = chance(random);
            const bool roomForHexagon = i + 1 < cellColumns && !holeAt(i + 1, j) && (wrap ? i + 1 < columns - 1 : true);
            if (pick < 0.3) {
                mesh.addFace({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
            } else if (pick < 0.5) {
                mesh.addFace({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                mesh.addFace({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            } else if (pick < 0.7 || !roomForHexagon) {
                mesh.addFace({id(i, j), id(i + 1, j), id(i, j + 1)});
                mesh.addFace({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
            } else {
                mesh.addFace({id(i, j), id(i + 1, j), id(i + 2, j), id(i + 2, j + 1), id(i + 1, j + 1), id(i, j + 1)});
                ++i;
            }
        }
    return mesh;
}

// Two quad tori joined by a tube of four quads where one face of each was removed: genus 2.
inline IndexedFaceSet doubleTorus()
{
    const auto a = torus(Tiling::Quads, 6, 4);
    const auto b = torus(Tiling::Quads, 8, 6);
    IndexedFaceSet mesh;
    for (const auto& p : a.positions())
        mesh.addVertex(p);
    for (const auto& p : b.positions())
        mesh.addVertex(p + Eigen::Vector3f(10, 0, 0));
    const auto offset = static_cast<std::uint32_t>(a.vertexCount());
    for (std::size_t f = 1; f < a.faceCount(); ++f)
        mesh.addFace(a.face(f));
    for (std::size_t f = 1; f < b.faceCount(); ++f) {
        std::vector<std::uint32_t> face(b.face(f).begin(), b.face(f).end());
        for (auto& v : face)
            v += offset;
        mesh.addFace(face);
    }
    // The removed faces' loops, run the way the removed faces ran them, joined side by side.
    const auto holeA = a.face(0);
    const auto holeB = b.face(0);
    for (std::size_t i = 0; i < 4; ++i) {
        const auto a0 = holeA[i];
        const auto a1 = holeA[(i + 1) % 4];
        const auto b0 = holeB[(4 - i) % 4] + offset;
        const auto b1 = holeB[(3 - i) % 4] + offset;
        mesh.addFace({a0, a1, b1, b0});
    }
    return mesh;
}

// Euler's characteristic V - E + F, counting boundary loops as faces (so a disk gives 2).
template <typename Mesh>
long eulerCharacteristic(Mesh& mesh)
{
    long faceCount = 0;
    for (auto face : faces(mesh)) {
        (void)face;
        ++faceCount;
    }
    return static_cast<long>(mesh.vertexCount()) - static_cast<long>(mesh.travelCount() / 2) + faceCount +
           static_cast<long>(mesh.holes().size());
}

template <typename Mesh>
Mesh built(const IndexedFaceSet& input)
{
    auto result = Mesh::build(input);
    EXPECT_TRUE(result.ok()) << result.errorText();
    if (!result.ok())
        throw std::runtime_error("the test mesh does not build");
    return std::move(*result.mesh);
}

}  // namespace somod::mesh::test
