#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod {

struct ValidationOptions {
    // The folder part files are relative to; empty skips the checks on the file system
    // (missing geometry), keeping the lexical check that files stay inside the folder.
    std::filesystem::path objectFolder;
};

// Checks that a smart object is complete and consistent (docs/validation.md lists every
// check). Errors make the object unusable by the runtime; warnings do not.
void validate(const SmartObject& object, DiagnosticSink& sink, const ValidationOptions& options = {});
std::vector<Diagnostic> validate(const SmartObject& object, const std::string& fileName,
                                 const ValidationOptions& options = {});

}  // namespace somod
