// Geometry through Assimp: the scene's meshes with their node transforms, units and axes baked
// into the positions (millimetres, y up, the part's frame).
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>

#include "rawmesh.h"
#include "somod/formats/fileio.h"
#include "somod/formats/geometryunits.h"

namespace somod::geometry {
namespace {

constexpr unsigned importFlags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                                 aiProcess_JoinIdenticalVertices | aiProcess_FindDegenerates |
                                 aiProcess_RemoveComponent;

// Debian's Assimp aborts the program on an internal assertion when a post-processing step meets
// data its reader got wrong (a PLY face past the vertices, found by fuzz_geometry), so the
// scene is validated on its own first and post-processed only when it is sound.
// Some readers (PLY) leave faces without vertices and label a mesh's primitive types wrongly on
// malformed files, which trips Triangulate's assertion: such a scene is refused, and the labels
// are worked out again from the faces.
const aiScene* postProcessed(Assimp::Importer& importer, const aiScene* scene, std::string& refusal)
{
    if (scene == nullptr)
        return nullptr;
    auto& editable = const_cast<aiScene&>(*scene);  // the importer's own scene, not const underneath
    for (unsigned m = 0; m < editable.mNumMeshes; ++m) {
        aiMesh* mesh = editable.mMeshes[m];
        if (mesh == nullptr)
            continue;
        unsigned types = 0;
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices == 0 || face.mIndices == nullptr) {
                refusal = "face " + std::to_string(f) + " of mesh " + std::to_string(m) +
                          " has no vertices (the reader met something it could not make sense of)";
                return nullptr;
            }
            for (unsigned i = 0; i < face.mNumIndices; ++i)
                if (face.mIndices[i] >= mesh->mNumVertices) {
                    refusal = "face " + std::to_string(f) + " of mesh " + std::to_string(m) + " refers to vertex " +
                              std::to_string(face.mIndices[i]) + ", but there are " + std::to_string(mesh->mNumVertices);
                    return nullptr;
                }
            const unsigned n = face.mNumIndices;
            types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE : n == 3 ? aiPrimitiveType_TRIANGLE
                                                                                             : aiPrimitiveType_POLYGON;
        }
        mesh->mPrimitiveTypes = types;
    }
    return importer.ApplyPostProcessing(importFlags);
}

void configure(Assimp::Importer& importer)
{
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
    importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);
    // Texture coordinates, colours and tangents split vertices at seams the surface does not have.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                                aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS | aiComponent_TEXCOORDS |
                                    aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS | aiComponent_TEXTURES |
                                    aiComponent_LIGHTS | aiComponent_CAMERAS);
}

std::optional<double> metadataNumber(const aiMetadata* data, const char* key)
{
    if (data == nullptr)
        return std::nullopt;
    for (unsigned i = 0; i < data->mNumProperties; ++i) {
        if (std::string_view(data->mKeys[i].C_Str()) != key)
            continue;
        const aiMetadataEntry& entry = data->mValues[i];
        if (entry.mData == nullptr)
            return std::nullopt;
        switch (entry.mType) {
        case AI_INT32: return *static_cast<const std::int32_t*>(entry.mData);
        case AI_UINT64: return static_cast<double>(*static_cast<const std::uint64_t*>(entry.mData));
        case AI_FLOAT: return *static_cast<const float*>(entry.mData);
        case AI_DOUBLE: return *static_cast<const double*>(entry.mData);
        case AI_BOOL: return *static_cast<const bool*>(entry.mData) ? 1.0 : 0.0;
        default: return std::nullopt;
        }
    }
    return std::nullopt;
}

GeometryFrame frameOf(const aiScene& scene, const std::string& extension)
{
    if (extension != ".fbx")
        return geometryFrame(extension);
    const aiMetadata* data = scene.mMetaData;
    const auto number = [&](const char* key, int fallback) {
        const auto value = metadataNumber(data, key);
        return value ? static_cast<int>(*value) : fallback;
    };
    std::optional<FbxAxes> axes;
    if (metadataNumber(data, "UpAxis"))
        axes = FbxAxes{number("UpAxis", 1), number("UpAxisSign", 1), number("FrontAxis", 2),
                       number("FrontAxisSign", 1), number("CoordAxis", 0), number("CoordAxisSign", 1)};
    return geometryFrame(extension, metadataNumber(data, "UnitScaleFactor"), axes);
}

Eigen::Matrix4f toEigen(const aiMatrix4x4& m)
{
    Eigen::Matrix4f out;
    out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
    return out;
}

GeometryMaterial materialOf(const aiMaterial* source)
{
    GeometryMaterial material;
    if (source == nullptr)
        return material;
    aiColor4D color;
    if (source->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
        source->Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
        material.diffuse = {color.r, color.g, color.b};
        if (color.a < 1.0f)
            material.opacity = color.a;
    }
    if (source->Get(AI_MATKEY_COLOR_AMBIENT, color) == AI_SUCCESS)
        material.ambient = {color.r, color.g, color.b};
    if (source->Get(AI_MATKEY_COLOR_SPECULAR, color) == AI_SUCCESS)
        material.specular = {color.r, color.g, color.b};
    float value = 0;
    if (source->Get(AI_MATKEY_SHININESS, value) == AI_SUCCESS)
        material.shininess = std::clamp(value, 0.0f, 128.0f);
    if (source->Get(AI_MATKEY_OPACITY, value) == AI_SUCCESS && value >= 0.0f && value <= 1.0f)
        material.opacity = std::min(material.opacity, value);
    aiString name;
    if (source->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
        material.name = name.C_Str();
    const auto finite = [](const Eigen::Vector3f& c) { return c.allFinite(); };
    if (!finite(material.diffuse))
        material.diffuse = GeometryMaterial{}.diffuse;
    return material;
}

// One node's mesh in the part's frame: `toPart` is the frame conversion times the node's
// transforms from the root.
RawMesh convertMesh(const aiScene& scene, const aiMesh& source, const Eigen::Matrix4f& toPart)
{
    RawMesh out;
    out.name = source.mName.C_Str();
    out.material = materialOf(source.mMaterialIndex < scene.mNumMaterials ? scene.mMaterials[source.mMaterialIndex] : nullptr);
    const Eigen::Matrix3f linear = toPart.topLeftCorner<3, 3>();
    const Eigen::Vector3f offset = toPart.topRightCorner<3, 1>();
    const bool mirrored = linear.determinant() < 0.0f;
    const Eigen::Matrix3f normalMatrix = linear.inverse().transpose();
    out.positions.resize(std::size_t{source.mNumVertices} * 3);
    for (unsigned v = 0; v < source.mNumVertices; ++v) {
        const auto& p = source.mVertices[v];
        Eigen::Map<Eigen::Vector3f>(out.positions.data() + 3 * std::size_t{v}) = linear * Eigen::Vector3f(p.x, p.y, p.z) + offset;
    }
    if (source.mNormals != nullptr) {
        out.normals.resize(out.positions.size());
        for (unsigned v = 0; v < source.mNumVertices; ++v) {
            const auto& n = source.mNormals[v];
            Eigen::Vector3f normal = normalMatrix * Eigen::Vector3f(n.x, n.y, n.z);
            const float length = normal.norm();
            normal = length > 0.0f && std::isfinite(length) ? Eigen::Vector3f(normal / length) : Eigen::Vector3f::UnitY();
            Eigen::Map<Eigen::Vector3f>(out.normals.data() + 3 * std::size_t{v}) = normal;
        }
    }
    out.triangles.reserve(std::size_t{source.mNumFaces} * 3);
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
        const aiFace& face = source.mFaces[f];
        if (face.mNumIndices != 3)
            continue;
        if (mirrored)
            out.triangles.insert(out.triangles.end(), {face.mIndices[0], face.mIndices[2], face.mIndices[1]});
        else
            out.triangles.insert(out.triangles.end(), {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    return out;
}

void walk(const aiScene& scene, const aiNode& node, const Eigen::Matrix4f& parent, RawGeometry& out, unsigned depth)
{
    if (depth > 256)
        return;  // ValidateDataStructure refuses cycles; this bounds the recursion besides
    const Eigen::Matrix4f here = parent * toEigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
        const unsigned m = node.mMeshes[i];
        if (m < scene.mNumMeshes && scene.mMeshes[m] != nullptr)
            out.meshes.push_back(convertMesh(scene, *scene.mMeshes[m], here));
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        if (node.mChildren[c] != nullptr)
            walk(scene, *node.mChildren[c], here, out, depth + 1);
}

// Assimp's words for what went wrong, in a designer's where they are cryptic.
std::string explain(const std::string& error, const std::string& extension)
{
    if (error.empty())
        return "Assimp cannot read it";
    if (error.find("No meshes remaining") != std::string::npos)
        return "it holds no surface: only points and lines, which bound none";
    if (error.find("mNumMeshes is 0") != std::string::npos)
        return "Assimp found no mesh in it (is it really a '" + extension + "' file?)";
    if (error.find("No suitable reader found") != std::string::npos)
        return "its contents are not a '" + extension + "' file that Assimp recognises";
    return "Assimp: " + error;
}

RawGeometry convertScene(const aiScene* scene, const Assimp::Importer& importer, const std::string& extension,
                         std::string_view bytes, const std::string& refusal)
{
    RawGeometry out;
    out.reader = "assimp";
    if (scene == nullptr && !refusal.empty()) {
        out.problem = refusal;
        return out;
    }
    if (scene == nullptr) {
        // Assimp rarely says where; for OBJ, our own look at the faces finds the line.
        if (extension == ".obj" && checkObjFaces(bytes, out.problem, out.line))
            return out;
        out.problem = explain(importer.GetErrorString(), extension);
        return out;
    }
    const GeometryFrame frame = frameOf(*scene, extension);
    out.notes.push_back("units: " + frame.rule);
    if (scene->mRootNode != nullptr)
        walk(*scene, *scene->mRootNode, frame.matrix(), out, 0);
    std::size_t triangles = 0;
    for (const auto& mesh : out.meshes)
        triangles += mesh.triangles.size();
    if (triangles == 0)
        out.problem = "it holds no surface (" + std::to_string(scene->mNumMeshes) + " meshes, no triangles)";
    return out;
}

std::string lowerExtension(std::string_view extension)
{
    std::string lower(extension);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower;
}

// Assimp 5.2's PLY reader never returns on a header without its end_header line (found by
// fuzz_geometry), so such a file does not reach it. Headers are short: the first 64 KiB decide.
constexpr std::size_t headLength = 64 * 1024;

bool refusedBeforeAssimp(std::string_view head, RawGeometry& out)
{
    out.reader = "assimp";
    // Assimp takes the magic in any case ("PLY", "pLy").
    if (lowerExtension(head.substr(0, 3)) != "ply")
        return false;
    head = head.substr(0, headLength);
    for (std::size_t at = head.find("\nend_header"); at != std::string_view::npos; at = head.find("\nend_header", at + 1)) {
        const auto rest = head.substr(at + 11);
        if (rest.starts_with("\n") || rest.starts_with("\r\n"))
            return false;
    }
    out.problem = "the PLY header has no 'end_header' line (in its first 64 KiB)";
    return true;
}

std::string headOf(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::string head(headLength, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    return head;
}

}  // namespace

bool checkObjFaces(std::string_view bytes, std::string& problem, std::uint32_t& line)
{
    std::size_t vertices = 0;
    std::uint32_t number = 0;
    for (std::size_t start = 0; start < bytes.size();) {
        auto end = bytes.find('\n', start);
        if (end == std::string_view::npos)
            end = bytes.size();
        std::string_view text = bytes.substr(start, end - start);
        start = end + 1;
        ++number;
        while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
            text.remove_prefix(1);
        if (text.starts_with("v ") || text.starts_with("v\t")) {
            ++vertices;
            continue;
        }
        if (!(text.starts_with("f ") || text.starts_with("f\t")))
            continue;
        std::size_t corners = 0;
        for (std::size_t i = 1; i < text.size();) {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r'))
                ++i;
            if (i >= text.size() || text[i] == '#')
                break;
            const std::size_t tokenStart = i;
            while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r')
                ++i;
            ++corners;
            const std::string_view token = text.substr(tokenStart, i - tokenStart);
            long long index = 0;
            const auto slash = token.find('/');
            const std::string digits(token.substr(0, slash));
            try {
                index = std::stoll(digits);
            } catch (...) {
                problem = "'" + std::string(token) + "' is not a vertex index";
                line = number;
                return true;
            }
            const long long count = static_cast<long long>(vertices);
            if (index == 0 || index > count || -index > count) {
                problem = "the face refers to vertex " + digits + ", but " +
                          std::to_string(vertices) + " vertices are defined before it";
                line = number;
                return true;
            }
        }
        if (corners < 3) {
            problem = "a face needs at least three vertices, this one has " +
                      std::to_string(corners) + (start >= bytes.size() ? " (the file ends there: is it cut short?)" : "");
            line = number;
            return true;
        }
    }
    return false;
}

RawGeometry readWithAssimp(const std::string& path)
{
    RawGeometry refused;
    if (refusedBeforeAssimp(headOf(path), refused))
        return refused;
    Assimp::Importer importer;
    configure(importer);
    std::string refusal;
    const aiScene* scene = postProcessed(importer, importer.ReadFile(path, aiProcess_ValidateDataStructure), refusal);
    const auto extension = lowerExtension(std::filesystem::path(path).extension().string());
    std::string bytes, error;
    if (scene == nullptr && extension == ".obj")
        readFile(path, bytes, error);
    auto raw = convertScene(scene, importer, extension, bytes, refusal);
    // Assimp names the file with its whole path; the diagnostic names it already.
    const auto name = std::filesystem::path(path).filename().string();
    for (auto at = raw.problem.find(path); at != std::string::npos; at = raw.problem.find(path, at + name.size()))
        raw.problem.replace(at, path.size(), name);
    return raw;
}

RawGeometry readWithAssimp(std::string_view bytes, std::string_view extension)
{
    RawGeometry refused;
    if (refusedBeforeAssimp(bytes, refused))
        return refused;
    Assimp::Importer importer;
    configure(importer);
    const std::string hint = lowerExtension(extension.starts_with('.') ? extension.substr(1) : extension);
    std::string refusal;
    const aiScene* scene = postProcessed(
        importer, importer.ReadFileFromMemory(bytes.data(), bytes.size(), aiProcess_ValidateDataStructure, hint.c_str()),
        refusal);
    return convertScene(scene, importer, "." + hint, bytes, refusal);
}

bool assimpReads(std::string_view extension)
{
    Assimp::Importer importer;
    return importer.IsExtensionSupported(std::string(extension));
}

std::vector<std::string> assimpExtensions()
{
    Assimp::Importer importer;
    std::string list;
    importer.GetExtensionList(list);  // "*.3ds;*.obj;..."
    std::vector<std::string> extensions;
    std::stringstream stream(list);
    for (std::string item; std::getline(stream, item, ';');)
        if (item.size() > 2 && item.starts_with("*."))
            extensions.push_back(lowerExtension(item.substr(1)));
    return extensions;
}

}  // namespace somod::geometry
