// sotool mesh-stats: reads any file Assimp reads, builds the star-vertex mesh of thesis chapter 3
// from it and prints what every representation of table 3.2 costs for that mesh.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>

#include <bit>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/common/mesh/meshstats.h"

namespace somod::cli {
namespace {

struct Loaded {
    mesh::IndexedFaceSet mesh;
    std::size_t meshes = 0;
    std::size_t fileVertices = 0;  // before positions shared by several vertices are joined
    std::size_t skippedFaces = 0;  // points and lines: no surface
};

// Vertices at the same position are one vertex of the surface, whatever their normals or texture
// coordinates (files split them at seams), so they are joined by exact position.
class Welder {
public:
    explicit Welder(mesh::IndexedFaceSet& mesh) : mesh_(mesh) {}
    std::uint32_t add(const aiVector3D& p)
    {
        const auto bits = [](float value) { return std::bit_cast<std::uint32_t>(value == 0.0f ? 0.0f : value); };
        const Key key{bits(p.x), bits(p.y), bits(p.z)};
        const auto [it, added] = index_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertexCount()));
        if (added)
            mesh_.addVertex({p.x, p.y, p.z});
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

// Every mesh of the scene as one indexed face set (its meshes stay separate parts; node transforms
// do not change the topology, so they are not applied).
Loaded toFaceSet(const aiScene& scene)
{
    Loaded loaded;
    loaded.meshes = scene.mNumMeshes;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& source = *scene.mMeshes[m];
        loaded.fileVertices += source.mNumVertices;
        Welder welder(loaded.mesh);  // per mesh: parts that only touch stay apart
        std::vector<std::uint32_t> vertexOf(source.mNumVertices);
        for (unsigned v = 0; v < source.mNumVertices; ++v)
            vertexOf[v] = welder.add(source.mVertices[v]);
        std::vector<std::uint32_t> face;
        for (unsigned f = 0; f < source.mNumFaces; ++f) {
            const aiFace& in = source.mFaces[f];
            if (in.mNumIndices < 3) {
                ++loaded.skippedFaces;
                continue;
            }
            face.clear();
            for (unsigned i = 0; i < in.mNumIndices; ++i)
                face.push_back(vertexOf[in.mIndices[i]]);
            loaded.mesh.addFace(face);
        }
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
    if (loaded.fileVertices != stats.vertices)
        out << " (" << loaded.fileVertices << " in the file, joined where they share a position)";
    out << ", " << stats.faces << " faces (" << stats.triangles << " triangles), " << stats.edges << " edges, "
        << stats.boundaryLoops << " boundary loops\n";
    if (loaded.skippedFaces > 0)
        out << loaded.skippedFaces << " points and lines left out (they bound no surface)\n";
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
                                   {"meshes", loaded.meshes},
                                   {"vertices", stats.vertices},
                                   {"vertices_in_file", loaded.fileVertices},
                                   {"faces", stats.faces},
                                   {"triangles", stats.triangles},
                                   {"edges", stats.edges},
                                   {"boundary_loops", stats.boundaryLoops},
                                   {"skipped_points_and_lines", loaded.skippedFaces},
                                   {"mean_degree", stats.meanDegree},
                                   {"max_degree", stats.maxDegree}};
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

int fileError(const std::string& file, const std::string& message)
{
    std::cout << Diagnostic{Severity::Error, file, {}, message}.toString() << '\n';
    return failure;
}

struct MeshStatsOptions {
    std::string file;
    bool json = false;
};

int meshStats(const MeshStatsOptions& options)
{
    const auto& file = options.file;
    std::error_code ignored;
    if (!std::filesystem::is_regular_file(file, ignored))
        return fileError(file, "no such file");

    Assimp::Importer importer;
    const auto extension = std::filesystem::path(file).extension().string();
    if (!importer.IsExtensionSupported(extension)) {
        std::string message = "Assimp " + std::to_string(aiGetVersionMajor()) + "." +
                              std::to_string(aiGetVersionMinor()) + " has no reader for '" + extension + "' files";
        if (extension == ".iv")
            message += " (Open Inventor; convert the file to OBJ, PLY, OFF, glTF or another format Assimp reads)";
        return fileError(file, message);
    }
    const aiScene* scene = importer.ReadFile(file, aiProcess_JoinIdenticalVertices);
    if (scene == nullptr)
        return fileError(file, std::string("Assimp cannot read it: ") + importer.GetErrorString());
    const auto loaded = toFaceSet(*scene);
    if (loaded.mesh.faceCount() == 0)
        return fileError(file, "it holds no faces (Assimp found " + std::to_string(loaded.meshes) + " meshes)");
    const auto result = mesh::measureMesh(loaded.mesh);
    if (!result.ok()) {
        for (const auto& error : result.errors)
            fileError(file, "the mesh is not an oriented manifold: " + error.message);
        if (result.errorCount > result.errors.size())
            fileError(file, std::to_string(result.errorCount - result.errors.size()) + " more problems");
        std::cerr << "sotool: faces and vertices are numbered from 0 in the order Assimp reads them, after "
                     "vertices at the same position are joined\n";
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
        "mesh-stats", "a mesh file read with Assimp: counts, mean degree, bytes per triangle of each structure");
    command->add_option("FILE", options->file, "a geometry file Assimp reads (OBJ, glTF, PLY, STL, OFF, ...)")
        ->required();
    command->add_flag("--json", options->json, "print the same as one JSON object");
    command->footer(
        "Vertices that share a position are joined, the star-vertex mesh of thesis chapter 3 is built, and the "
        "counts (vertices, faces, triangles, edges, boundary loops), the mean and largest degree, and the bytes "
        "and bytes per triangle of every structure of table 3.2 are printed next to the shared-vertex baselines "
        "(docs/mesh.md).\n\n"
        "Exit codes: 0 measured, 1 the file cannot be read or its mesh is not an oriented manifold (the faces at "
        "fault are named), 2 an unusable call.");
    return {command, [options] { return meshStats(*options); }, "a file", "one file"};
}

}  // namespace somod::cli
