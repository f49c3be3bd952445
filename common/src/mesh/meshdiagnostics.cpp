#include "meshdiagnostics.h"

#include <numeric>

namespace somod::mesh {
namespace {

std::string str(std::size_t value) { return std::to_string(value); }

std::string edgeName(std::uint32_t a, std::uint32_t b) { return str(a) + "-" + str(b); }

}  // namespace

std::string listNumbers(const std::vector<std::uint32_t>& numbers)
{
    std::string text;
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        if (i > 0)
            text += i + 1 == numbers.size() ? " and " : ", ";
        text += str(numbers[i]);
    }
    return text;
}

std::vector<std::uint32_t> facesAlongEdge(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b, bool directed)
{
    std::vector<std::uint32_t> faces;
    for (std::uint32_t f = 0; f < input.faceCount(); ++f) {
        const auto face = input.face(f);
        for (std::size_t i = 0; i < face.size(); ++i) {
            const auto p = face[i];
            const auto q = face[(i + 1) % face.size()];
            if ((p == a && q == b) || (!directed && p == b && q == a)) {
                faces.push_back(f);
                break;
            }
        }
    }
    return faces;
}

MeshError tooLarge(std::size_t vertices, std::size_t corners)
{
    return {.problem = MeshProblem::TooLarge,
            .message = "the mesh is too large: " + str(vertices) + " vertices and " + str(corners) +
                       " face corners; star-vertex indices hold fewer than 2^30 (1073741824) of each"};
}

MeshError indexOutOfRange(std::uint32_t face, std::uint32_t vertex, std::size_t vertexCount)
{
    return {.problem = MeshProblem::IndexOutOfRange,
            .face = face,
            .vertex = vertex,
            .message = "face " + str(face) + " refers to vertex " + str(vertex) + ", but there are only " +
                       str(vertexCount) + " vertices (0 to " + (vertexCount == 0 ? "none" : str(vertexCount - 1)) +
                       ")"};
}

MeshError tooFewVertices(std::uint32_t face, std::size_t size)
{
    return {.problem = MeshProblem::TooFewVertices,
            .face = face,
            .message = "face " + str(face) + " has only " + str(size) + (size == 1 ? " vertex" : " vertices") +
                       "; a face needs at least 3"};
}

MeshError repeatedVertex(std::uint32_t face, std::uint32_t vertex)
{
    return {.problem = MeshProblem::RepeatedVertex,
            .face = face,
            .vertex = vertex,
            .message = "face " + str(face) + " passes through vertex " + str(vertex) +
                       " more than once; a face must visit each of its vertices once"};
}

MeshError nonManifoldEdge(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b)
{
    auto faces = facesAlongEdge(input, a, b, false);
    const auto first = faces.empty() ? MeshError::none : faces.front();
    const auto message = "edge " + edgeName(a, b) + " is shared by " + str(faces.size()) + " faces (" +
                         listNumbers(faces) + "); a manifold edge borders at most two faces";
    return {.problem = MeshProblem::NonManifoldEdge,
            .face = first,
            .vertex = a,
            .otherVertex = b,
            .faces = std::move(faces),
            .message = message};
}

MeshError inconsistentOrientation(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b)
{
    auto faces = facesAlongEdge(input, a, b, true);
    const auto first = faces.empty() ? MeshError::none : faces.front();
    const auto message = "faces " + listNumbers(faces) + (faces.size() == 2 ? " both" : " all") + " run along edge " + str(a) + "->" + str(b) +
                         " in the same direction, so their orientations disagree: neighboring faces must list "
                         "their common edge in opposite directions (reverse the vertex order of one of them)";
    return {.problem = MeshProblem::InconsistentOrientation,
            .face = first,
            .vertex = a,
            .otherVertex = b,
            .faces = std::move(faces),
            .message = message};
}

MeshError nonManifoldVertex(const IndexedFaceSet& input, std::uint32_t vertex, std::uint32_t fans)
{
    // The faces at the vertex, grouped into fans: two faces are in one fan when they share an edge there.
    struct Corner {
        std::uint32_t face, from, to;
    };
    std::vector<Corner> corners;
    for (std::uint32_t f = 0; f < input.faceCount(); ++f) {
        const auto face = input.face(f);
        for (std::size_t i = 0; i < face.size(); ++i)
            if (face[i] == vertex)
                corners.push_back({f, face[(i + 1) % face.size()], face[(i + face.size() - 1) % face.size()]});
    }
    std::vector<std::size_t> group(corners.size());
    std::iota(group.begin(), group.end(), std::size_t{0});
    const auto root = [&](std::size_t i) {
        while (group[i] != i)
            i = group[i];
        return i;
    };
    for (std::size_t i = 0; i < corners.size(); ++i)
        for (std::size_t j = 0; j < corners.size(); ++j)
            if (corners[i].to == corners[j].from)
                group[root(i)] = root(j);
    std::string listing;
    std::vector<std::uint32_t> all;
    std::vector<char> listed(corners.size(), 0);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        if (listed[i])
            continue;
        std::vector<std::uint32_t> fan;
        for (std::size_t j = i; j < corners.size(); ++j)
            if (!listed[j] && root(j) == root(i)) {
                fan.push_back(corners[j].face);
                listed[j] = 1;
            }
        listing += (listing.empty() ? "" : "; ") + std::string(fan.size() == 1 ? "face " : "faces ") + listNumbers(fan);
        all.insert(all.end(), fan.begin(), fan.end());
    }
    return {.problem = MeshProblem::NonManifoldVertex,
            .face = all.empty() ? MeshError::none : all.front(),
            .vertex = vertex,
            .faces = all,
            .message = "the faces around vertex " + str(vertex) + " form " + str(fans) +
                       " separate fans (" + listing +
                       "); the faces at a manifold vertex form one fan, closed around it or open at a boundary"};
}

MeshError notUniform(std::uint32_t vertex, std::uint32_t degree, std::uint32_t firstVertex, std::uint32_t firstDegree)
{
    return {.problem = MeshProblem::NotUniform,
            .vertex = vertex,
            .message = "vertex " + str(vertex) + " has degree " + str(degree) + " but vertex " + str(firstVertex) +
                       " has degree " + str(firstDegree) +
                       "; the uniform and minimal layouts need every vertex to have the same degree"};
}

MeshError badPair(std::uint32_t v, std::uint32_t r, std::uint32_t w, std::uint32_t s, std::uint32_t vertexCount,
                  std::uint32_t degreeOfW)
{
    std::string why;
    if (w >= vertexCount)
        why = "there is no vertex " + str(w);
    else if (w == v)
        why = "a vertex cannot be its own neighbor";
    else
        why = "vertex " + str(w) + " has " + str(degreeOfW) + " neighbors, so it has no index " + str(s);
    return {.problem = MeshProblem::InconsistentNeighbors,
            .vertex = v,
            .otherVertex = w,
            .message = "vertex " + str(v) + ", pair " + str(r) + " (" + str(w) + "," + str(s) + "): " + why};
}

MeshError duplicateNeighbor(std::uint32_t v, std::uint32_t first, std::uint32_t second, std::uint32_t w)
{
    return {.problem = MeshProblem::InconsistentNeighbors,
            .vertex = v,
            .otherVertex = w,
            .message = "vertex " + str(v) + " lists neighbor " + str(w) + " twice (pairs " + str(first) + " and " +
                       str(second) + ")"};
}

MeshError inconsistentPair(std::uint32_t v, std::uint32_t r, std::uint32_t w, std::uint32_t s, std::uint32_t back,
                           std::uint32_t found)
{
    return {.problem = MeshProblem::InconsistentNeighbors,
            .vertex = v,
            .otherVertex = w,
            .message = "vertex " + str(v) + ", pair " + str(r) + " (" + str(w) + "," + str(s) +
                       ") does not lead back along its edge: at vertex " + str(w) + " the pair after index " +
                       str(s) + " (index " + str(back) + ") points to vertex " + str(found) + ", not to vertex " +
                       str(v) + " with the nxt index that returns to pair " + str(r)};
}

MeshError badHoleTravel(std::uint32_t v, std::uint32_t r)
{
    return {.problem = MeshProblem::InconsistentNeighbors,
            .vertex = v,
            .message = "the boundary travel (" + str(v) + "," + str(r) + ") does not exist"};
}

MeshError openEdge(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b)
{
    auto faces = facesAlongEdge(input, a, b, false);
    const auto first = faces.empty() ? MeshError::none : faces.front();
    return {.problem = MeshProblem::NotClosedTriangles,
            .face = first,
            .vertex = a,
            .otherVertex = b,
            .faces = std::move(faces),
            .message = "edge " + edgeName(a, b) + " borders only face " + str(first) +
                       "; the directed-edge baseline takes closed triangle meshes only"};
}

MeshError notATriangle(std::uint32_t face, std::size_t size)
{
    return {.problem = MeshProblem::NotClosedTriangles,
            .face = face,
            .message = "face " + str(face) + " has " + str(size) +
                       " vertices; the directed-edge baseline takes closed triangle meshes only"};
}

MeshError isolatedVertex(std::uint32_t vertex)
{
    return {.problem = MeshProblem::NotClosedTriangles,
            .vertex = vertex,
            .message = "vertex " + str(vertex) +
                       " belongs to no face; the directed-edge baseline takes closed triangle meshes only"};
}

}  // namespace somod::mesh
