// Geometry import on any bytes: through Assimp's readers of a few text formats or Coin's
// Inventor reader (by the first byte: OBJ, OFF, PLY, STL, IV), our checks, the conversion to
// the star-vertex mesh and render buffers, and the library's placeholder path. Either the geometry holds together
// (indices in range, one normal per vertex, bounds around every position) or the placeholder
// comes with a reason; never a crash or a hang.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "somod/formats/geometryreader.h"

// Assimp 5.2 (Debian's) leaks what its STL reader allocated when it throws on a malformed file,
// and Coin keeps field instances of its type system for good; those are theirs, not ours, so
// leaks allocated inside libassimp and libCoin are not reported. Everything else (crashes,
// overflows, our own leaks) still is.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\nleak:libCoin.so\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static constexpr std::string_view extensions[] = {".obj", ".off", ".ply", ".stl", ".iv"};
    if (size == 0)
        return 0;
    const auto extension = extensions[data[0] % std::size(extensions)];
    const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    const auto result = somod::readGeometryBytes(bytes, extension);
    if (!result.geometry)
        std::abort();
    if (!result.ok()) {
        if (!result.geometry->placeholder || result.problem.empty())
            std::abort();
        return 0;
    }
    const auto& geometry = *result.geometry;
    for (const auto& mesh : geometry.meshes) {
        const auto vertices = mesh.vertexCount();
        if (mesh.normals.size() != mesh.buffers.positions.size() || mesh.buffers.triangles.size() % 3 != 0)
            std::abort();
        for (const auto index : mesh.buffers.triangles)
            if (index >= vertices)
                std::abort();
        if (mesh.buffers.polygonStarts.back() != mesh.buffers.polygonIndices.size())
            std::abort();
        for (std::size_t v = 0; v < vertices; ++v) {
            const Eigen::Vector3f p(mesh.buffers.positions[3 * v], mesh.buffers.positions[3 * v + 1],
                                    mesh.buffers.positions[3 * v + 2]);
            if (p.allFinite() && !geometry.bounds.contains(p))
                std::abort();
        }
    }
    return 0;
}
