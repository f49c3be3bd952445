#include "somod/common/mesh/primitives.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace somod::mesh {
namespace {

// Emits the faces of a tiling over a lattice of columns x rows vertices; `wrap` closes it into a
// torus. Cells are (i, j) .. (i + 1, j + 1); each face is counterclockwise in (i, j).
template <typename Id>
void tile(IndexedFaceSet& mesh, Tiling tiling, std::uint32_t columns, std::uint32_t rows, bool wrap, Id id)
{
    const auto cellColumns = wrap ? columns : columns - 1;
    const auto cellRows = wrap ? rows : rows - 1;
    for (std::uint32_t j = 0; j < cellRows; ++j) {
        const bool triangles = tiling == Tiling::Triangles || (tiling == Tiling::ElongatedTriangles && j % 2 == 1);
        for (std::uint32_t i = 0; i < cellColumns; ++i) {
            if (tiling == Tiling::Hexagons) {
                // Bricks two cells wide, shifted by one cell from row to row: three edges per vertex.
                if ((i + j) % 2 == 1 && !(i == 0 && !wrap))
                    continue;
                if ((i + j) % 2 == 1 || (i + 1 == cellColumns && !wrap))  // half bricks at a patch's edges
                    mesh.addFace({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
                else
                    mesh.addFace({id(i, j), id(i + 1, j), id(i + 2, j), id(i + 2, j + 1), id(i + 1, j + 1),
                                  id(i, j + 1)});
            } else if (triangles) {
                mesh.addFace({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                mesh.addFace({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            } else {
                mesh.addFace({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
            }
        }
    }
}

std::size_t facesPerCell(Tiling tiling) { return tiling == Tiling::Triangles ? 2 : 1; }

}  // namespace

IndexedFaceSet torus(Tiling tiling, std::uint32_t columns, std::uint32_t rows, float majorRadius, float minorRadius)
{
    IndexedFaceSet mesh;
    const std::size_t n = std::size_t{columns} * rows;
    mesh.reserve(n, n * facesPerCell(tiling), n * 4);
    constexpr double tau = 6.283185307179586;
    for (std::uint32_t j = 0; j < rows; ++j)
        for (std::uint32_t i = 0; i < columns; ++i) {
            // Outward normals for counterclockwise faces in (i, j).
            const double u = tau * i / columns;
            const double v = tau * j / rows;
            const double ring = static_cast<double>(majorRadius) + static_cast<double>(minorRadius) * std::cos(v);
            mesh.addVertex({static_cast<float>(ring * std::cos(u)),
                            static_cast<float>(static_cast<double>(minorRadius) * std::sin(v)),
                            static_cast<float>(-ring * std::sin(u))});
        }
    tile(mesh, tiling, columns, rows, true,
         [&](std::uint32_t i, std::uint32_t j) { return (j % rows) * columns + i % columns; });
    return mesh;
}

IndexedFaceSet grid(Tiling tiling, std::uint32_t columns, std::uint32_t rows)
{
    IndexedFaceSet mesh;
    const std::size_t n = std::size_t{columns} * rows;
    mesh.reserve(n, n * facesPerCell(tiling), n * 4);
    for (std::uint32_t j = 0; j < rows; ++j)
        for (std::uint32_t i = 0; i < columns; ++i)
            mesh.addVertex({static_cast<float>(i) / static_cast<float>(columns - 1),
                            static_cast<float>(j) / static_cast<float>(rows - 1), 0.0f});
    tile(mesh, tiling, columns, rows, false, [&](std::uint32_t i, std::uint32_t j) { return j * columns + i; });
    return mesh;
}

IndexedFaceSet shuffledVertices(const IndexedFaceSet& input, std::uint64_t seed)
{
    std::vector<std::uint32_t> order(input.vertexCount());
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937_64 random(seed);
    std::shuffle(order.begin(), order.end(), random);
    std::vector<std::uint32_t> renamed(order.size());
    for (std::uint32_t i = 0; i < order.size(); ++i)
        renamed[order[i]] = i;
    IndexedFaceSet output;
    output.reserve(input.vertexCount(), input.faceCount(), input.indexCount());
    for (const auto old : order)
        output.addVertex(input.positions()[old]);
    std::vector<std::uint32_t> face;
    for (std::size_t f = 0; f < input.faceCount(); ++f) {
        face.clear();
        for (const auto v : input.face(f))
            face.push_back(renamed[v]);
        output.addFace(face);
    }
    return output;
}

}  // namespace somod::mesh
