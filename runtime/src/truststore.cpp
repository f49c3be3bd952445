// The trust store of PythonFunc code (truststore.h).
#include "somod/runtime/truststore.h"

#include <cstdlib>
#include <optional>
#include <sstream>

#include "somod/common/sha256.h"
#include "somod/formats/fileio.h"

namespace somod::runtime {
namespace {

// The path a file is remembered by: absolute, with links and dots resolved.
std::string key(const std::filesystem::path& object)
{
    std::error_code error;
    auto path = std::filesystem::weakly_canonical(std::filesystem::absolute(object, error), error);
    return (error ? std::filesystem::absolute(object).lexically_normal() : path).string();
}

std::optional<std::string> hashOf(const std::filesystem::path& object, std::string& error)
{
    std::string bytes;
    if (!readFile(object, bytes, error))
        return std::nullopt;
    return sha256Hex(bytes);
}

}  // namespace

std::filesystem::path TrustStore::defaultFile()
{
    if (const char* config = std::getenv("XDG_CONFIG_HOME"); config && *config == '/')
        return std::filesystem::path(config) / "somod" / "trusted";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".config" / "somod" / "trusted";
    return {};
}

TrustStore::TrustStore(std::filesystem::path file) : file_(std::move(file)) {}

bool TrustStore::trusts(const std::filesystem::path& object) const
{
    const auto entries = read();
    const auto found = entries.find(key(object));
    std::string error;
    return found != entries.end() && hashOf(object, error) == found->second;
}

bool TrustStore::trust(const std::filesystem::path& object, std::string& error)
{
    const auto hash = hashOf(object, error);
    if (!hash)
        return false;
    const auto path = key(object);
    if (path.find('\n') != std::string::npos) {
        error = "a file whose name holds a line break cannot be remembered";
        return false;
    }
    auto entries = read();
    entries[path] = *hash;
    return write(entries, error);
}

bool TrustStore::forget(const std::filesystem::path& object, std::string& error)
{
    auto entries = read();
    if (entries.erase(key(object)) == 0)
        return true;
    return write(entries, error);
}

// A store that is missing or cannot be read trusts nothing; a line that is not "HASH PATH" is passed over.
TrustStore::Entries TrustStore::read() const
{
    Entries entries;
    std::string bytes, error;
    if (file_.empty() || !readFile(file_, bytes, error))
        return entries;
    std::istringstream lines(bytes);
    for (std::string line; std::getline(lines, line);) {
        const auto space = line.find(' ');
        if (space == 64 && space + 1 < line.size())
            entries[line.substr(space + 1)] = line.substr(0, space);
    }
    return entries;
}

bool TrustStore::write(const Entries& entries, std::string& error) const
{
    if (file_.empty()) {
        error = "there is no configuration folder to remember trusted files in (neither XDG_CONFIG_HOME nor HOME is set)";
        return false;
    }
    std::error_code made;
    std::filesystem::create_directories(file_.parent_path(), made);
    if (made) {
        error = "cannot make " + file_.parent_path().string() + ": " + made.message();
        return false;
    }
    std::string text = "# Files whose PythonFunc code somod may run: SHA-256 of the bytes, then the path.\n";
    for (const auto& [path, hash] : entries)
        text += hash + " " + path + "\n";
    return writeFileAtomically(file_, text, error);
}

bool hasPythonFunc(const Definition& definition)
{
    for (const auto& behavior : definition.model().behaviors)
        for (const auto& instruction : behavior.plan)
            if (instruction.name == "PythonFunc")
                return true;
    return false;
}

}  // namespace somod::runtime
