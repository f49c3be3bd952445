#pragma once

// Reading one geometry file without the library's cache: from a path, or from bytes in memory
// (tests, fuzzing, files that live elsewhere). GeometryLibrary (geometry.h) is the usual door.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "somod/formats/geometry.h"

namespace somod {

// What reading gave: the geometry, or (geometry is the placeholder) the reason, in the words of
// the reader, and the line of the geometry file where it is known.
struct GeometryReadResult {
    std::shared_ptr<const Geometry> geometry;
    std::string problem;     // empty when read
    std::uint32_t line = 0;  // in the geometry file; 0 when unknown
    bool missing = false;    // the file does not exist

    bool ok() const { return problem.empty(); }
};

GeometryReadResult readGeometryFile(const std::filesystem::path& file);
// `extension` (".obj", ".gltf", ".iv", ..., the dot optional) chooses the reader, as a file name's would.
GeometryReadResult readGeometryBytes(std::string_view bytes, std::string_view extension);

}  // namespace somod
