#pragma once

// The files whose PythonFunc code the user has let run (SPEC.md section 4; docs/aglib.md,
// "PythonFunc"): each remembered by its absolute path and the SHA-256 of its bytes, so that a file
// changed since it was trusted is untrusted again. One line a file, "HASH PATH", in
// $XDG_CONFIG_HOME/somod/trusted (~/.config/somod/trusted), written atomically. No Qt: the
// programs' prompts ask the user, this remembers the answer.

#include <filesystem>
#include <map>
#include <string>

#include "somod/runtime/definition.h"

namespace somod::runtime {

class TrustStore {
public:
    // $XDG_CONFIG_HOME/somod/trusted, else $HOME/.config/somod/trusted; empty when neither is set.
    static std::filesystem::path defaultFile();

    explicit TrustStore(std::filesystem::path file = defaultFile());
    const std::filesystem::path& file() const { return file_; }

    // Whether `object` is trusted as its bytes are now. One that cannot be read is not.
    bool trusts(const std::filesystem::path& object) const;
    // Remembers `object` as its bytes are now, in place of what was remembered of its path;
    // false with why when it cannot be read or the store cannot be written.
    bool trust(const std::filesystem::path& object, std::string& error);
    // Forgets `object`'s path; false with why when the store cannot be written.
    bool forget(const std::filesystem::path& object, std::string& error);

private:
    using Entries = std::map<std::string, std::string>;  // path -> hash
    Entries read() const;
    bool write(const Entries& entries, std::string& error) const;

    std::filesystem::path file_;
};

// Whether an object has PythonFunc code: the files a program asks the user about.
bool hasPythonFunc(const Definition& definition);

}  // namespace somod::runtime
