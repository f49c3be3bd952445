// sotool mesh-stats: reads any geometry file the geometry library reads (Assimp's formats and
// Open Inventor through Coin3D), builds the star-vertex mesh of thesis chapter 3 from its
// triangles and prints what every representation of table 3.2 costs for that mesh.
#include <bit>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/common/mesh/meshstats.h"
#include "somod/formats/geometryreader.h"

namespace somod::cli {
namespace {

struct Loaded {
    mesh::IndexedFaceSet mesh;
    std::size_t meshes = 0;
    std::size_t readVertices = 0;  // as the library gives them, before positions shared by several are joined
    std::string reader;            // "assimp" or "coin"
    std::vector<std::string> notes;
};

// Vertices at the same position are one vertex of the surface, whatever their normals (the
// library keeps a vertex per position and normal, as a renderer needs), so they are joined by
// exact position.
class Welder {
public:
    explicit Welder(mesh::IndexedFaceSet& mesh) : mesh_(mesh) {}
    std::uint32_t add(const float* p)
    {
        const auto bits = [](float value) { return std::bit_cast<std::uint32_t>(value == 0.0f ? 0.0f : value); };
        const Key key{bits(p[0]), bits(p[1]), bits(p[2])};
        const auto [it, added] = index_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertexCount()));
        if (added)
            mesh_.addVertex({p[0], p[1], p[2]});
        return it->second;
    }

private:
    struct Key {
        std::uint32_t x, y, z;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        std::size_t operator()(const Key& k) const
        {
            return (std::size_t{k.x} * 0x9E3779B97F4A7C15ull) ^ (std::size_t{k.y} * 0xC2B2AE3D27D4EB4Full) ^ k.z;
        }
    };
    mesh::IndexedFaceSet& mesh_;
    std::unordered_map<Key, std::uint32_t, Hash> index_;
};

// Every mesh of the geometry (one per material) as one indexed face set, its triangles in the
// library's order; the meshes stay separate parts (placement does not change the topology).
Loaded toFaceSet(const Geometry& geometry)
{
    Loaded loaded;
    loaded.meshes = geometry.meshes.size();
    loaded.reader = geometry.reader;
    loaded.notes = geometry.notes;
    for (const auto& source : geometry.meshes) {
        loaded.readVertices += source.vertexCount();
        Welder welder(loaded.mesh);  // per mesh: meshes that only touch stay apart
        std::vector<std::uint32_t> vertexOf(source.vertexCount());
        for (std::size_t v = 0; v < vertexOf.size(); ++v)
            vertexOf[v] = welder.add(source.buffers.positions.data() + 3 * v);
        const auto& triangles = source.buffers.triangles;
        for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
            loaded.mesh.addFace({vertexOf[triangles[t]], vertexOf[triangles[t + 1]], vertexOf[triangles[t + 2]]});
    }
    return loaded;
}

std::string fixed(double value, int decimals)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

void printText(std::ostream& out, const std::string& file, const Loaded& loaded, const mesh::MeshStats& stats)
{
    out << file << ": " << loaded.meshes << (loaded.meshes == 1 ? " mesh, " : " meshes, ") << stats.vertices
        << " vertices";
    if (loaded.readVertices != stats.vertices)
        out << " (" << loaded.readVertices << " as read, joined where they share a position)";
    out << ", " << stats.faces << " faces (" << stats.triangles << " triangles), " << stats.edges << " edges, "
        << stats.boundaryLoops << " boundary loops\n";
    out << "read with " << (loaded.reader == "coin" ? "Coin3D" : "Assimp") << "; one mesh per material\n";
    for (const auto& note : loaded.notes)
        out << "note: " << note << '\n';
    out << "mean degree k = " << fixed(stats.meanDegree, 2) << ", maximum degree " << stats.maxDegree << "\n\n";
    char line[160];
    std::snprintf(line, sizeof line, "%-24s %12s %15s %10s\n", "representation", "bytes", "bytes/triangle",
                  "table 3.2");
    out << line;
    for (const auto& layout : stats.layouts) {
        const auto perTriangle = stats.bytesPerTriangle(layout);
        std::snprintf(line, sizeof line, "%-24s %12s %15s %10s", layout.name.c_str(),
                      layout.bytes ? std::to_string(*layout.bytes).c_str() : "-",
                      perTriangle ? fixed(*perTriangle, 2).c_str() : "-", fixed(layout.formula, 2).c_str());
        out << line;
        if (!layout.bytes)
            out << "  (" << layout.whyNot << ")";
        out << '\n';
    }
    out << "\ntable 3.2 assumes twice as many triangles as vertices (a large closed mesh)\n";
}

void printJson(std::ostream& out, const std::string& file, const Loaded& loaded, const mesh::MeshStats& stats)
{
    nlohmann::ordered_json json = {{"file", file},
                                   {"reader", loaded.reader},
                                   {"meshes", loaded.meshes},
                                   {"vertices", stats.vertices},
                                   {"vertices_as_read", loaded.readVertices},
                                   {"faces", stats.faces},
                                   {"triangles", stats.triangles},
                                   {"edges", stats.edges},
                                   {"boundary_loops", stats.boundaryLoops},
                                   {"mean_degree", stats.meanDegree},
                                   {"max_degree", stats.maxDegree},
                                   {"notes", loaded.notes}};
    auto& list = json["representations"] = nlohmann::ordered_json::array();
    for (const auto& layout : stats.layouts) {
        const auto perTriangle = stats.bytesPerTriangle(layout);
        nlohmann::ordered_json item = {{"name", layout.name}};
        item["bytes"] = layout.bytes ? nlohmann::ordered_json(*layout.bytes) : nlohmann::ordered_json(nullptr);
        item["bytes_per_triangle"] = perTriangle ? nlohmann::ordered_json(*perTriangle) : nlohmann::ordered_json(nullptr);
        item["formula"] = layout.formula;
        if (!layout.bytes)
            item["why_not"] = layout.whyNot;
        list.push_back(item);
    }
    out << json.dump(2) << '\n';
}

int fileError(const std::string& file, const std::string& message, std::uint32_t line = 0)
{
    std::cout << Diagnostic{Severity::Error, file, {line, 1}, message}.toString() << '\n';
    return failure;
}

struct MeshStatsOptions {
    std::string file;
    bool json = false;
};

int meshStats(const MeshStatsOptions& options)
{
    const auto& file = options.file;
    const auto read = readGeometryFile(file);
    if (read.missing)
        return fileError(file, "no such file");
    if (!read.ok())
        return fileError(file, read.problem, read.line);
    const auto loaded = toFaceSet(*read.geometry);
    const auto result = mesh::measureMesh(loaded.mesh);
    if (!result.ok()) {
        for (const auto& error : result.errors)
            fileError(file, "the mesh is not an oriented manifold: " + error.message);
        if (result.errorCount > result.errors.size())
            fileError(file, std::to_string(result.errorCount - result.errors.size()) + " more problems");
        std::cerr << "sotool: faces are the file's triangles and are numbered from 0, mesh after mesh (one per "
                     "material), as the geometry library reads them; vertices from 0 after those at the same "
                     "position are joined\n";
        return failure;
    }
    if (options.json)
        printJson(std::cout, file, loaded, *result.mesh);
    else
        printText(std::cout, file, loaded, *result.mesh);
    return success;
}

}  // namespace

Command meshStatsCommand(CLI::App& sotool)
{
    auto options = std::make_shared<MeshStatsOptions>();
    auto* command = sotool.add_subcommand(
        "mesh-stats", "a geometry file's mesh: counts, mean degree, bytes per triangle of each structure");
    command->add_option("FILE", options->file,
                        "a geometry file as parts name them (Open Inventor .iv, OBJ, glTF, PLY, STL, OFF, ...)")
        ->required();
    command->add_flag("--json", options->json, "print the same as one JSON object");
    command->footer(
        "The file is read as the geometry library reads a part's file (Assimp's formats, Open Inventor through "
        "Coin3D), vertices that share a position are joined, the star-vertex mesh of thesis chapter 3 is built "
        "from the triangles, and the counts (vertices, faces, triangles, edges, boundary loops), the mean and "
        "largest degree, and the bytes and bytes per triangle of every structure of table 3.2 are printed next "
        "to the shared-vertex baselines (docs/mesh.md).\n\n"
        "Exit codes: 0 measured, 1 the file cannot be read (at the line where the reader knows it) or its mesh "
        "is not an oriented manifold (the faces at fault are named), 2 an unusable call.");
    return {command, [options] { return meshStats(*options); }, "a file", "one file"};
}

}  // namespace somod::cli
