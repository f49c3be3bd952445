#pragma once

// The legacy reader's internals, shared by its three source files: legacyreader.cpp (the
// file's structure, values, unknown sections), legacyfeatures.cpp (the feature sections) and
// legacyplans.cpp (behaviors, texts, state machines).

#include <string>
#include <string_view>
#include <vector>

#include "legacylexer.h"
#include "legacysections.h"
#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::legacy {

inline std::string inQuotes(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

inline bool looksNumeric(std::string_view text)
{
    if (text.empty())
        return false;
    const char c = text.front();
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

inline bool isUpperWord(std::string_view text)
{
    if (text.size() < 2 || text.front() < 'A' || text.front() > 'Z')
        return false;
    for (const char c : text)
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
            return false;
    return true;
}

inline bool knownKeyword(std::string_view word)
{
    for (const auto& name : sectionNames)
        if (name.keyword == word)
            return true;
    return word == "BEHAVIORS:";
}

inline std::string upper(std::string_view text)
{
    std::string result(text);
    for (auto& c : result)
        if (c >= 'a' && c <= 'z')
            c = static_cast<char>(c - 'a' + 'A');
    return result;
}

// A line that opens a section somod does not know: one word in capitals.
inline bool isUnknownSectionHeader(const Line& line)
{
    return line.tokens.size() == 1 && isUpperWord(line.tokens[0].text) && !line.is(0, "END") &&
           !line.is(0, "BEHAVIOR") && !knownKeyword(line.tokens[0].text);
}

class Reader {
public:
    Reader(std::string_view input, DiagnosticSink& sink) : cursor_(input, sink), sink_(sink), input_(input) {}

    std::optional<SmartObject> read();

private:
    // Sections.
    void readSection(Section section, const Line& header);
    void readParts(const Line& header);
    void readHierarchy(const Line& header);
    void readMatrices(const Line& header);
    void readActions(const Line& header);
    void readGestures(const Line& header);
    void readPositions(const Line& header);
    void readCommands(const Line& header);
    void readVariables(const Line& header);
    void readBehaviors(const Line& header);
    void readBehavior(const Line& header);
    void readInfo(const Line& header);
    void readText(const Line& header, std::string& text, SourceLocation& location);
    void readStateMachine(const Line& header);
    void readUnknownSection(const Line& header);
    void badHeader(const Line& header);
    void skipSection(const Line& header);
    void resolvePending();

    // Runs `record` on each line of a section up to its END. Returns false when the section
    // ended without one; `record` may look at and take the lines after its own.
    template <typename Record>
    bool forEachLine(const Line& header, Record&& record);
    bool checkEnd(const Line& line);
    void reportMissingEnd(const Line& header, const Line* next);
    void truncated(std::string message);

    // Values.
    bool number(const Line& line, std::size_t token, double& value, std::string_view what);
    bool boolean(const Line& line, std::size_t token, bool& value, std::string_view what);
    bool numbers(const Line& line, std::size_t first, double* values, std::size_t count, std::string_view what);
    bool readMatrix(const Line& line, std::size_t firstToken, Matrix4& matrix, const std::string& what);
    bool readNumberLine(const Line& start, double* values, std::size_t count, const std::string& what);
    bool arity(const Line& line, std::size_t minimum, std::size_t maximum, std::string_view form);
    void skipNumberLines();
    // After an error in a gesture, its other lines: flags, matrix rows, RightHandGeom.
    void skipGestureRest();
    Instruction instruction(const Line& line);

    LineCursor cursor_;
    DiagnosticSink& sink_;
    std::string_view input_;
    SmartObject object_;
    bool seenInfo_ = false;
    bool reportedTruncation_ = false;  // an error at the end of the file already said so
    bool seenIntent_ = false;

    struct PendingParent {
        std::string child, parent;
        SourceLocation childLocation, parentLocation;
    };
    struct PendingMatrix {
        std::string part;
        Matrix4 matrix;
        SourceLocation location;
    };
    std::vector<PendingParent> parents_;
    std::vector<PendingMatrix> matrices_;
};

template <typename Record>
bool Reader::forEachLine(const Line& header, Record&& record)
{
    const Line headerCopy = header;
    while (const Line* line = cursor_.peek()) {
        if (cursor_.stopped())
            return false;
        if (line->is(0, "END"))
            return checkEnd(*cursor_.next());
        if (sectionHeader(*line)) {
            reportMissingEnd(headerCopy, line);
            return false;
        }
        record(*cursor_.next());
    }
    reportMissingEnd(headerCopy, nullptr);
    return false;
}

}  // namespace somod::legacy
