#include "somod/common/diagnostic.h"

#include <algorithm>
#include <tuple>

namespace somod {

std::string Diagnostic::toString() const
{
    const auto line = location.known() ? location.line : 1u;
    const auto column = location.known() && location.column != 0 ? location.column : 1u;
    std::string text = file;
    text += ':';
    text += std::to_string(line);
    text += ':';
    text += std::to_string(column);
    text += severity == Severity::Error ? ": error: " : ": warning: ";
    text += message;
    return text;
}

DiagnosticSink::DiagnosticSink(std::string file, std::size_t maxErrors)
    : file_(std::move(file)), maxErrors_(maxErrors), maxWarnings_(maxErrors * 5)
{
}

void DiagnosticSink::error(SourceLocation where, std::string message)
{
    add({Severity::Error, file_, where, std::move(message)});
}

void DiagnosticSink::warning(SourceLocation where, std::string message)
{
    add({Severity::Warning, file_, where, std::move(message)});
}

void DiagnosticSink::add(Diagnostic diagnostic)
{
    if (diagnostic.severity == Severity::Error) {
        if (full())
            return;
        ++errorCount_;
        diagnostics_.push_back(std::move(diagnostic));
        if (full())
            diagnostics_.push_back({Severity::Error, file_, diagnostics_.back().location,
                                    "too many errors (" + std::to_string(maxErrors_) + "); stopping here"});
        return;
    }
    ++warningCount_;
    if (warningCount_ <= maxWarnings_)
        diagnostics_.push_back(std::move(diagnostic));
    else if (warningCount_ == maxWarnings_ + 1)
        diagnostics_.push_back({Severity::Warning, file_, diagnostic.location,
                                "too many warnings (" + std::to_string(maxWarnings_) + "); showing no more"});
}

void DiagnosticSink::append(const std::vector<Diagnostic>& diagnostics)
{
    for (const auto& diagnostic : diagnostics)
        add(diagnostic);
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics)
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

void sortByLocation(std::vector<Diagnostic>& diagnostics)
{
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::tuple(a.location.line, a.location.column, a.severity == Severity::Warning) <
               std::tuple(b.location.line, b.location.column, b.severity == Severity::Warning);
    });
}

}  // namespace somod
