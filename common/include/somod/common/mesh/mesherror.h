#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace somod::mesh {

// Why an input cannot become a mesh with adjacency; each names the faces and vertices at fault.
enum class MeshProblem {
    TooLarge,                 // more vertices or corners than 30-bit indices hold
    IndexOutOfRange,          // a face refers to a vertex that does not exist
    TooFewVertices,           // a face with fewer than three vertices
    RepeatedVertex,           // a face that passes through one vertex twice
    NonManifoldEdge,          // an edge bordered by more than two faces
    InconsistentOrientation,  // two faces run along their common edge in the same direction
    NonManifoldVertex,        // the faces around a vertex form more than one fan
    NotUniform,               // the uniform layouts need one degree for every vertex
    InconsistentNeighbors,    // explicit neighbor lists whose nxt indices do not agree
    NotClosedTriangles,       // the directed-edge baseline takes closed triangle meshes only
};

// One problem, in plain words in `message`; the fields say where, for programs.
struct MeshError {
    static constexpr std::uint32_t none = UINT32_MAX;
    MeshProblem problem = MeshProblem::TooLarge;
    std::uint32_t face = none;         // the first face at fault
    std::uint32_t vertex = none;       // the vertex at fault, or the first end of the edge
    std::uint32_t otherVertex = none;  // the second end of the edge
    std::vector<std::uint32_t> faces;  // every face involved, when more than one is
    std::string message;
};

// A built mesh, or why there is none: the first problems found (at most maxErrors, with the
// number of all of them), so that one run shows a file's author what to repair.
template <typename Mesh>
struct BuildResult {
    static constexpr std::size_t maxErrors = 20;
    std::optional<Mesh> mesh;
    std::vector<MeshError> errors;
    std::size_t errorCount = 0;

    bool ok() const { return mesh.has_value(); }
    // The problems one a line, with "... and N more" when some were left out.
    std::string errorText() const;
};

template <typename Mesh>
std::string BuildResult<Mesh>::errorText() const
{
    std::string text;
    for (const auto& error : errors)
        text += error.message + '\n';
    if (errorCount > errors.size())
        text += "... and " + std::to_string(errorCount - errors.size()) + " more problems\n";
    return text;
}

}  // namespace somod::mesh
