#pragma once

// What the readers hand to the conversion: triangles with positions already in millimetres,
// y up, in the part's frame, before the star-vertex mesh is built.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/geometry.h"

namespace somod::geometry {

struct RawMesh {
    std::vector<float> positions;         // x, y, z per vertex
    std::vector<float> normals;           // x, y, z per vertex, or empty
    std::vector<std::uint32_t> triangles; // counterclockwise seen from outside
    GeometryMaterial material;
    std::string name;
};

struct RawGeometry {
    std::vector<RawMesh> meshes;
    std::vector<std::string> notes;
    std::string problem;     // empty when the file was read
    std::uint32_t line = 0;  // where in the file the problem is, when known
    std::string reader;
};

RawGeometry readWithAssimp(const std::string& path);
RawGeometry readWithAssimp(std::string_view bytes, std::string_view extension);
bool assimpReads(std::string_view extension);
// Looks for the first OBJ face with fewer than three corners or an index past the vertices
// defined so far (what Assimp reports without a line); true and `problem` when found.
bool checkObjFaces(std::string_view bytes, std::string& problem, std::uint32_t& line);
std::vector<std::string> assimpExtensions();

RawGeometry readWithCoin(std::string_view bytes, const std::string& directory);
bool coinReads(std::string_view extension);

// The meshes through the star-vertex builder (or, where it refuses one, as shared-vertex
// triangles) to render buffers; bounds and notes filled in.
Geometry toGeometry(RawGeometry raw);

}  // namespace somod::geometry
