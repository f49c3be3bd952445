#include "somod/formats/fileio.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <unistd.h>

namespace somod {
namespace {

std::string systemError()
{
    return std::strerror(errno);
}

bool writeAll(int fd, std::string_view bytes)
{
    while (!bytes.empty()) {
        const auto written = ::write(fd, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR)
                continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

}  // namespace

bool readFile(const std::filesystem::path& path, std::string& bytes, std::string& error)
{
    std::error_code code;
    if (std::filesystem::is_directory(path, code)) {
        error = "cannot read: it is a folder";
        return false;
    }
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) {
        error = "cannot open: " + systemError();
        return false;
    }
    bytes.clear();
    char buffer[1 << 16];
    bool ok = true;
    for (;;) {
        const auto count = std::fread(buffer, 1, sizeof buffer, file);
        if (bytes.size() + count > maxFileSize) {
            error = "cannot read: the file is larger than " + std::to_string(maxFileSize >> 20) + " MiB";
            ok = false;
            break;
        }
        bytes.append(buffer, count);
        if (count < sizeof buffer) {
            if (std::ferror(file)) {
                error = "cannot read: " + systemError();
                ok = false;
            }
            break;
        }
    }
    std::fclose(file);
    return ok;
}

bool writeFileAtomically(const std::filesystem::path& path, std::string_view bytes, std::string& error)
{
    const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::random_device random;
    const auto temporary =
        folder / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(random()));
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        error = "cannot write " + path.string() + ": " + systemError();
        return false;
    }
    const bool written = writeAll(fd, bytes) && ::fsync(fd) == 0;
    const std::string writeError = written ? std::string() : systemError();
    ::close(fd);
    if (!written) {
        ::unlink(temporary.c_str());
        error = "cannot write " + path.string() + ": " + writeError;
        return false;
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        error = "cannot replace " + path.string() + ": " + systemError();
        ::unlink(temporary.c_str());
        return false;
    }
    return true;
}

ReadResult readSmartObject(const std::filesystem::path& path, const FormatRegistry& registry)
{
    ReadResult result;
    const Format* format = registry.forPath(path);
    if (!format) {
        result.diagnostics.push_back({Severity::Error, path.string(), {},
                                      "unknown file type; somod reads " + registry.extensionList()});
        return result;
    }
    std::string bytes;
    std::string error;
    if (!readFile(path, bytes, error)) {
        result.diagnostics.push_back({Severity::Error, path.string(), {}, error});
        return result;
    }
    return format->read(bytes, path.string());
}

std::vector<Diagnostic> writeSmartObject(const SmartObject& object, const std::filesystem::path& path,
                                         const FormatRegistry& registry)
{
    const Format* format = registry.forPath(path);
    if (!format)
        return {{Severity::Error, path.string(), {}, "unknown file type; somod writes " + registry.extensionList()}};
    auto result = format->write(object, path.string());
    if (!result.ok())
        return result.diagnostics;
    std::string error;
    if (!writeFileAtomically(path, result.bytes, error))
        result.diagnostics.push_back({Severity::Error, path.string(), {}, error});
    return result.diagnostics;
}

}  // namespace somod
