// GeometryLibrary: each geometry file read once and shared; placeholders and their warnings.
#include <algorithm>
#include <array>
#include <cctype>

#include "rawmesh.h"
#include "somod/common/smartobject.h"
#include "somod/formats/fileio.h"
#include "somod/formats/geometry.h"
#include "somod/formats/geometryreader.h"

namespace somod {
namespace {

std::string lowerExtension(const std::filesystem::path& file)
{
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

// A box of placeholderBoxSize around the origin: six quads with their own normals.
Geometry makePlaceholder()
{
    geometry::RawMesh box;
    const float h = placeholderBoxSize / 2;
    for (int axis = 0; axis < 3; ++axis)
        for (const float sign : {-1.0f, 1.0f}) {
            Eigen::Vector3f normal = Eigen::Vector3f::Zero();
            normal[axis] = sign;
            const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * h;
            const Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3) * h * sign;
            const auto first = static_cast<std::uint32_t>(box.positions.size() / 3);
            const Eigen::Vector3f centre = normal * h;
            const std::array<Eigen::Vector3f, 4> corners{centre - u - v, centre + u - v, centre + u + v, centre - u + v};
            for (const auto& corner : corners) {
                box.positions.insert(box.positions.end(), {corner.x(), corner.y(), corner.z()});
                box.normals.insert(box.normals.end(), {normal.x(), normal.y(), normal.z()});
            }
            box.triangles.insert(box.triangles.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
        }
    box.material.diffuse = {1.0f, 0.35f, 0.75f};
    box.material.opacity = 0.5f;
    box.material.name = "placeholder";
    box.name = "placeholder";
    geometry::RawGeometry raw;
    raw.meshes.push_back(std::move(box));
    raw.reader = "placeholder";
    Geometry geometry = geometry::toGeometry(std::move(raw));
    geometry.placeholder = true;
    return geometry;
}

GeometryReadResult finish(geometry::RawGeometry raw, const std::filesystem::path& file)
{
    GeometryReadResult result;
    result.problem = raw.problem;
    result.line = raw.line;
    if (!result.ok()) {
        result.geometry = placeholderGeometry();
        return result;
    }
    auto geometry = std::make_shared<Geometry>(geometry::toGeometry(std::move(raw)));
    geometry->file = file;
    result.geometry = std::move(geometry);
    return result;
}

std::string unsupported(const std::string& extension)
{
    if (extension.empty())
        return "the file name has no extension, so no reader can be chosen";
    return "no reader for '" + extension + "' files (Assimp 5.2 reads " +
           std::to_string(geometry::assimpExtensions().size()) + " formats, Coin reads .iv and VRML)";
}

}  // namespace

std::size_t Geometry::vertexCount() const
{
    std::size_t count = 0;
    for (const auto& mesh : meshes)
        count += mesh.vertexCount();
    return count;
}

std::size_t Geometry::triangleCount() const
{
    std::size_t count = 0;
    for (const auto& mesh : meshes)
        count += mesh.triangleCount();
    return count;
}

std::shared_ptr<const Geometry> placeholderGeometry()
{
    static const auto box = std::make_shared<const Geometry>(makePlaceholder());
    return box;
}

std::vector<std::string> supportedGeometryExtensions()
{
    auto extensions = geometry::assimpExtensions();
    for (const char* extension : {".iv", ".wrl", ".vrml"})
        if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
            extensions.push_back(extension);
    std::sort(extensions.begin(), extensions.end());
    return extensions;
}

bool isGeometryFileSupported(const std::filesystem::path& file)
{
    const auto extension = lowerExtension(file);
    return geometry::coinReads(extension) || (!extension.empty() && geometry::assimpReads(extension));
}

GeometryReadResult readGeometryBytes(std::string_view bytes, std::string_view extension)
{
    const std::string dotted = extension.starts_with('.') ? std::string(extension) : "." + std::string(extension);
    const auto lower = lowerExtension(std::filesystem::path("x" + dotted));
    if (geometry::coinReads(lower))
        return finish(geometry::readWithCoin(bytes, {}), {});
    if (lower.empty() || !geometry::assimpReads(lower)) {
        GeometryReadResult result;
        result.problem = unsupported(lower);
        result.geometry = placeholderGeometry();
        return result;
    }
    if (bytes.empty()) {
        GeometryReadResult result;
        result.problem = "the file is empty";
        result.geometry = placeholderGeometry();
        return result;
    }
    return finish(geometry::readWithAssimp(bytes, lower), {});
}

GeometryReadResult readGeometryFile(const std::filesystem::path& file)
{
    GeometryReadResult result;
    std::error_code code;
    if (!std::filesystem::exists(file, code)) {
        result.missing = true;
        result.problem = "does not exist";
        result.geometry = placeholderGeometry();
        return result;
    }
    if (!std::filesystem::is_regular_file(file, code)) {
        result.problem = std::filesystem::is_directory(file, code) ? "is a folder, not a file" : "is not a regular file";
        result.geometry = placeholderGeometry();
        return result;
    }
    const auto extension = lowerExtension(file);
    if (!geometry::coinReads(extension) && (extension.empty() || !geometry::assimpReads(extension))) {
        result.problem = unsupported(extension);
        result.geometry = placeholderGeometry();
        return result;
    }
    if (std::filesystem::file_size(file, code) == 0) {
        result.problem = "the file is empty";
        result.geometry = placeholderGeometry();
        return result;
    }
    if (geometry::coinReads(extension)) {
        std::string bytes, error;
        if (!readFile(file, bytes, error)) {
            result.problem = "cannot be opened (" + error + ")";
            result.geometry = placeholderGeometry();
            return result;
        }
        result = finish(geometry::readWithCoin(bytes, file.parent_path().string()), file);
    } else {
        result = finish(geometry::readWithAssimp(file.string()), file);
    }
    return result;
}

// One file as the library holds it: what reading gave and the file's stamp when it was read.
struct GeometryLibrary::Entry {
    GeometryReadResult result;
    bool existed = false;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type modified;
};

GeometryLibrary::GeometryLibrary() = default;
GeometryLibrary::~GeometryLibrary() = default;

namespace {

struct Stamp {
    bool exists = false;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type modified;
};

Stamp stampOf(const std::filesystem::path& file)
{
    Stamp stamp;
    std::error_code code;
    stamp.exists = std::filesystem::is_regular_file(file, code);
    if (stamp.exists) {
        stamp.size = std::filesystem::file_size(file, code);
        stamp.modified = std::filesystem::last_write_time(file, code);
    }
    return stamp;
}

std::string quoted(const std::string& text) { return "'" + text + "'"; }

Diagnostic warningFor(const GeometryReadResult& result, const std::filesystem::path& file, const GeometryOrigin& origin)
{
    Diagnostic diagnostic;
    diagnostic.severity = Severity::Warning;
    const std::string name = origin.partFile.empty() ? file.generic_string() : origin.partFile;
    if (!origin.objectFile.empty()) {
        diagnostic.file = origin.objectFile;
        diagnostic.location = origin.location;
        std::string message = "the geometry file " + quoted(name);
        if (!origin.part.empty())
            message += " of part " + quoted(origin.part);
        if (result.missing)
            message += " does not exist";
        else if (result.problem.starts_with("is ") || result.problem.starts_with("cannot be opened"))
            message += " " + result.problem;
        else
            message += " cannot be read (" + name + (result.line > 0 ? ":" + std::to_string(result.line) : "") + ": " +
                       result.problem + ")";
        diagnostic.message = message + "; a placeholder box stands in for it";
        return diagnostic;
    }
    diagnostic.file = name;
    if (result.line > 0)
        diagnostic.location = {result.line, 1};
    const bool verb = result.missing || result.problem.starts_with("is ") || result.problem.starts_with("cannot be opened");
    diagnostic.message = (verb ? "the geometry file " + result.problem : "cannot read the geometry: " + result.problem) +
                         "; a placeholder box stands in for it";
    return diagnostic;
}

}  // namespace

std::shared_ptr<const Geometry> GeometryLibrary::load(const std::filesystem::path& file,
                                                      std::vector<Diagnostic>& diagnostics, const GeometryOrigin& origin)
{
    std::error_code code;
    auto key = std::filesystem::weakly_canonical(file, code);
    if (code)
        key = std::filesystem::absolute(file, code).lexically_normal();
    const Stamp stamp = stampOf(key);

    std::shared_ptr<Entry> entry;
    {
        const std::lock_guard lock(mutex_);
        auto& slot = entries_[key.string()];
        if (!slot || slot->existed != stamp.exists || slot->size != stamp.size || slot->modified != stamp.modified) {
            auto fresh = std::make_shared<Entry>();
            fresh->result = readGeometryFile(key);
            fresh->existed = stamp.exists;
            fresh->size = stamp.size;
            fresh->modified = stamp.modified;
            slot = std::move(fresh);
        }
        entry = slot;
    }
    if (!entry->result.ok())
        diagnostics.push_back(warningFor(entry->result, file, origin));
    return entry->result.geometry;
}

std::shared_ptr<const Geometry> GeometryLibrary::loadPart(const Part& part, const std::filesystem::path& objectFile,
                                                          std::vector<Diagnostic>& diagnostics)
{
    const GeometryOrigin origin{objectFile.string(), part.fileLocation.known() ? part.fileLocation : part.location,
                                part.name, part.file};
    if (part.file.empty()) {
        diagnostics.push_back({Severity::Warning, origin.objectFile, origin.location,
                               "part " + quoted(part.name) + " has no geometry file; a placeholder box stands in for it"});
        return placeholderGeometry();
    }
    return load(objectFile.parent_path() / std::filesystem::path(part.file), diagnostics, origin);
}

std::size_t GeometryLibrary::size() const
{
    const std::lock_guard lock(mutex_);
    return entries_.size();
}

void GeometryLibrary::clear()
{
    const std::lock_guard lock(mutex_);
    entries_.clear();
}

}  // namespace somod
