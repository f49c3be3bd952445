#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/sourcelocation.h"
#include "somod/common/subject.h"

namespace somod {

enum class Severity { Warning, Error };

// Where a message cites its related element ("the first is on line 12"): the characters
// [offset, offset + length) of the message. A program that names elements instead of lines
// puts the name there; length 0 cites nothing.
struct Citation {
    std::size_t offset = 0;
    std::size_t length = 0;
};

// One problem found in a file, printed as FILE:LINE:COLUMN: error|warning: MESSAGE.
// The validator also says which element it is about and, when the message cites another
// place, which element that is; readers of files leave both unknown.
struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;
    SourceLocation location;
    std::string message;
    Subject subject;
    Subject related;
    Citation citation;

    // The one-line form. A diagnostic about the whole file (no location) points at 1:1.
    std::string toString() const;
};

// Collects the diagnostics of one file. It stops taking errors after a limit, so that
// garbage input cannot produce unbounded output; full() tells readers to stop early.
class DiagnosticSink {
public:
    explicit DiagnosticSink(std::string file, std::size_t maxErrors = 200);

    void error(SourceLocation where, std::string message);
    void warning(SourceLocation where, std::string message);
    void add(Diagnostic diagnostic);
    void append(const std::vector<Diagnostic>& diagnostics);

    const std::string& file() const { return file_; }
    bool hasErrors() const { return errorCount_ > 0; }
    std::size_t errorCount() const { return errorCount_; }
    std::size_t warningCount() const { return warningCount_; }
    // True once the error limit is reached; a final note has then been added.
    bool full() const { return errorCount_ >= maxErrors_; }

    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    std::vector<Diagnostic> take() { return std::move(diagnostics_); }

private:
    std::string file_;
    std::size_t maxErrors_;
    std::size_t errorCount_ = 0;
    std::size_t warningCount_ = 0;
    std::size_t maxWarnings_;
    std::vector<Diagnostic> diagnostics_;
};

bool hasErrors(const std::vector<Diagnostic>& diagnostics);

// Diagnostics sorted by line and column, errors before warnings at the same place.
void sortByLocation(std::vector<Diagnostic>& diagnostics);

}  // namespace somod
