#pragma once

// The geometry of a smart object's parts: any file Assimp reads (OBJ, glTF/GLB, FBX, Collada,
// STL, PLY, 3DS, X3D, OFF, ...) and Open Inventor `.iv` files (through Coin3D), converted to the
// star-vertex mesh of common/ and from there to render buffers. No Qt. Link the CMake target
// somod::geometry (Assimp and Coin come with it). See docs/geometry.md.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/mesh/renderbuffers.h"
#include "somod/common/sourcelocation.h"

namespace somod {

struct Part;

// How a surface looks: Phong colours in 0..1 as the file gives them (or the defaults below).
struct GeometryMaterial {
    Eigen::Vector3f diffuse{0.8f, 0.8f, 0.8f};
    Eigen::Vector3f ambient{0.2f, 0.2f, 0.2f};
    Eigen::Vector3f specular{0.0f, 0.0f, 0.0f};
    float shininess = 0.0f;  // Phong exponent, 0 to 128
    float opacity = 1.0f;    // 1 opaque, 0 invisible
    std::string name;
};

// One mesh of a geometry file with one material.
//
// `buffers.positions` are in millimetres with y up (the file's units and axes converted, see
// docs/geometry.md), in the mesh's own frame; `transform` places them in the part's frame
// (p_part = transform * p, Eigen's column-vector convention: the translation is the last
// column, unlike the row convention of the .so files). `normals` hold x, y, z per vertex of
// `buffers.positions` (unit length, in the same frame as the positions). `buffers.triangles`
// are counterclockwise seen from outside.
struct GeometryMesh {
    mesh::RenderBuffers buffers;
    std::vector<float> normals;
    GeometryMaterial material;
    Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
    std::string name;
    // True when the buffers come from the star-vertex mesh (the main path); false when the
    // builder refused the mesh (not an oriented manifold) and the file's shared-vertex triangles
    // are used as they are; Geometry::notes then says why.
    bool starVertex = true;

    std::size_t vertexCount() const { return buffers.positions.size() / 3; }
    std::size_t triangleCount() const { return buffers.triangles.size() / 3; }
};

// Everything one geometry file holds, ready to draw. Shared (read only) by every part and
// instance that names the file.
struct Geometry {
    std::vector<GeometryMesh> meshes;
    Eigen::AlignedBox3f bounds;  // in the part's frame, millimetres; empty when there are no meshes
    bool placeholder = false;    // the file is missing or unreadable: one box stands in for it
    std::filesystem::path file;  // the canonical path it was read from
    std::string reader;          // "assimp" or "coin" (or "placeholder")
    // Remarks that are not problems with the file: meshes drawn from shared-vertex triangles,
    // points and lines left out, units assumed.
    std::vector<std::string> notes;

    std::size_t vertexCount() const;
    std::size_t triangleCount() const;
};

// Who asks for a geometry file, so that a problem with it is reported where the designer can
// fix it: the object file (.so or .json) and the location of the part's file name in it.
struct GeometryOrigin {
    std::string objectFile;    // empty: report against the geometry file itself
    SourceLocation location;   // the part's file name in objectFile
    std::string part;          // the part's name, for the message
    std::string partFile;      // the file as the part names it, for the message (empty: as passed to load)
};

// The side of the placeholder box, in millimetres; it is centred on the part's origin.
inline constexpr float placeholderBoxSize = 100.0f;

// The placeholder box alone (one mesh of six quads, 24 vertices, 12 triangles), shared.
std::shared_ptr<const Geometry> placeholderGeometry();

// Lower-case extensions with the dot (".obj", ".iv", ...) that load() reads.
std::vector<std::string> supportedGeometryExtensions();
bool isGeometryFileSupported(const std::filesystem::path& file);

// Loads geometry files, each once: every later load of the same file (by canonical path, while
// its size and modification time stay the same) returns the same pointer. A file that is
// missing, unreadable or holds no surface gives the placeholder box and one warning, for every
// load that meets it. Safe to call from several threads; loads of different files are not
// parallel.
class GeometryLibrary {
public:
    GeometryLibrary();
    ~GeometryLibrary();
    GeometryLibrary(const GeometryLibrary&) = delete;
    GeometryLibrary& operator=(const GeometryLibrary&) = delete;

    // Never null. Problems go to `diagnostics` as warnings located at `origin` when it names an
    // object file, otherwise at the geometry file (with the line where the reader knows it).
    std::shared_ptr<const Geometry> load(const std::filesystem::path& file, std::vector<Diagnostic>& diagnostics,
                                         const GeometryOrigin& origin = {});

    // A part's file, relative to the folder of `objectFile` (the .so or .json that holds the
    // part); diagnostics point at the part's file name in `objectFile`.
    std::shared_ptr<const Geometry> loadPart(const Part& part, const std::filesystem::path& objectFile,
                                             std::vector<Diagnostic>& diagnostics);

    // How many files are held (placeholders included).
    std::size_t size() const;
    // Forgets every file, so that the next load reads them again.
    void clear();

private:
    struct Entry;
    mutable std::mutex mutex_;
    std::unordered_map<std::string, std::shared_ptr<Entry>> entries_;
};

}  // namespace somod
