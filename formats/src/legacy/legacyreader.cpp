#include "legacyreader.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "legacyreaderimpl.h"
#include "somod/common/catalog.h"
#include "somod/common/names.h"
#include "somod/common/numbers.h"

namespace somod::legacy {

std::optional<Section> sectionHeader(const Line& line)
{
    if (line.tokens.empty() || line.tokens.size() > 2)
        return std::nullopt;
    const auto word = line.tokens[0].text;
    if (word == "BEHAVIORS:" && line.tokens.size() == 1)
        return Section::Behaviors;
    for (const auto& name : sectionNames) {
        if (name.keyword != word)
            continue;
        const bool takesWord = name.section == Section::Description || name.section == Section::StateMachine;
        if (takesWord)
            return line.tokens.size() == 2 ? std::optional(name.section) : std::nullopt;
        if (line.tokens.size() == 1 || (name.section == Section::Behaviors && line.is(1, ":")))
            return name.section;
    }
    return std::nullopt;
}

std::string_view keyword(Section section)
{
    for (const auto& name : sectionNames)
        if (name.section == section)
            return name.keyword;
    return "?";
}

std::optional<SmartObject> Reader::read()
{
    // One error for a file that is not text at all, rather than one per line.
    if (const auto nul = input_.substr(0, 8192).find('\0'); nul != std::string_view::npos) {
        const auto before = input_.substr(0, nul);
        const auto line = static_cast<std::uint32_t>(std::count(before.begin(), before.end(), '\n') + 1);
        sink_.error({line, 1}, "the file holds binary data (a NUL byte on line " + std::to_string(line) +
                                   "); a .so file is text");
        return std::nullopt;
    }
    const Line* first = cursor_.peek();
    if (!first) {
        if (!sink_.hasErrors()) {
            const bool blank = input_.find_first_not_of(" \t\r\n") == std::string_view::npos;
            sink_.error({1, 1}, std::string(blank ? "the file is empty" : "the file has only comments and blank lines") +
                                    "; a smart object starts with SMART OBJECT DESCRIPTION");
        }
        return std::nullopt;
    }
    if (first->rest(0) == fileHeader)
        cursor_.next();

    bool ended = false;
    while (const Line* line = cursor_.next()) {
        if (line->is(0, "END")) {
            checkEnd(*line);
            ended = true;
            if (const Line* after = cursor_.peek())
                sink_.error(after->start(), "text after the final END of the file (line " +
                                                std::to_string(line->number) + "); nothing may follow it");
            break;
        }
        if (const auto section = sectionHeader(*line)) {
            readSection(*section, *line);
            continue;
        }
        if (isUnknownSectionHeader(*line)) {
            readUnknownSection(*line);
            continue;
        }
        if (knownKeyword(line->tokens[0].text) || (line->tokens.size() == 1 && knownKeyword(upper(line->tokens[0].text)))) {
            badHeader(*line);
            continue;
        }
        sink_.error(line->start(), "expected a section such as PARTS or BEHAVIORS, found " +
                                       inQuotes(line->tokens[0].text));
    }
    if (!ended && !cursor_.stopped() && !reportedTruncation_)
        sink_.error({cursor_.lastLineNumber(), 1},
                    "the file ends without its final END; it may be truncated");
    resolvePending();
    if (sink_.hasErrors())
        return std::nullopt;
    return std::move(object_);
}

void Reader::readSection(Section section, const Line& header)
{
    switch (section) {
    case Section::Info: return readInfo(header);
    case Section::Parts: return readParts(header);
    case Section::Hierarchy: return readHierarchy(header);
    case Section::Matrices: return readMatrices(header);
    case Section::Actions: return readActions(header);
    case Section::Gestures: return readGestures(header);
    case Section::Positions: return readPositions(header);
    case Section::Commands: return readCommands(header);
    case Section::Variables: return readVariables(header);
    case Section::Behaviors: return readBehaviors(header);
    case Section::Intent:
        if (seenIntent_)
            sink_.error(header.start(), "a second INTENT section; an object has one intent");
        seenIntent_ = true;
        return readText(header, object_.description.intent, object_.description.intentLocation);
    case Section::Description: {
        DescriptionText text;
        text.type = header.tokens[1].text;
        readText(header, text.text, text.location);
        object_.description.texts.push_back(std::move(text));
        return;
    }
    case Section::StateMachine: return readStateMachine(header);
    }
}

bool Reader::checkEnd(const Line& line)
{
    if (line.tokens.size() > 1) {
        sink_.error(line.at(1), "unexpected " + inQuotes(line.tokens[1].text) +
                                    " after END; only a comment (# ...) may follow END");
        return false;
    }
    return true;
}

void Reader::reportMissingEnd(const Line& header, const Line* next)
{
    const std::string opened = "section " + std::string(header.tokens[0].text) + " (line " +
                               std::to_string(header.number) + ") has no END";
    if (next)
        sink_.error(next->start(), opened + " before " + std::string(next->tokens[0].text));
    else
        truncated(opened + "; the file may be truncated");
}

void Reader::truncated(std::string message)
{
    sink_.error({cursor_.lastLineNumber(), 1}, std::move(message));
    reportedTruncation_ = true;
}

bool Reader::number(const Line& line, std::size_t token, double& value, std::string_view what)
{
    const auto& text = line.tokens[token].text;
    const auto parsed = parseNumber(text);
    if (parsed.ok()) {
        value = parsed.value;
        return true;
    }
    if (parsed.problem == NumberProblem::OutOfRange)
        sink_.error(line.at(token), "the number " + inQuotes(text) + " for " + std::string(what) +
                                        " is out of range");
    else
        sink_.error(line.at(token), "expected a number for " + std::string(what) + ", found " + inQuotes(text));
    return false;
}

bool Reader::boolean(const Line& line, std::size_t token, bool& value, std::string_view what)
{
    const auto& text = line.tokens[token].text;
    if (text == "true" || text == "false") {
        value = text == "true";
        return true;
    }
    sink_.error(line.at(token), "expected true or false for " + std::string(what) + ", found " + inQuotes(text));
    return false;
}

bool Reader::numbers(const Line& line, std::size_t first, double* values, std::size_t count, std::string_view what)
{
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i)
        ok = number(line, first + i, values[i], what) && ok;
    return ok;
}

bool Reader::arity(const Line& line, std::size_t minimum, std::size_t maximum, std::string_view form)
{
    const auto count = line.tokens.size();
    if (count >= minimum && count <= maximum)
        return true;
    if (count > maximum)
        sink_.error(line.at(maximum), "unexpected " + inQuotes(line.tokens[maximum].text) + "; a line here is: " +
                                          std::string(form));
    else
        sink_.error(line.start(), "this line has " + std::to_string(count) + (count == 1 ? " word" : " words") +
                                      "; a line here is: " + std::string(form));
    return false;
}

void Reader::skipNumberLines()
{
    while (const Line* line = cursor_.peek()) {
        if (!looksNumeric(line->tokens[0].text))
            return;
        cursor_.skip();
    }
}

void Reader::skipGestureRest()
{
    while (const Line* line = cursor_.peek()) {
        const auto word = line->tokens[0].text;
        if (!looksNumeric(word) && word != "true" && word != "false" && word != "RightHandGeom:")
            return;
        cursor_.skip();
    }
}

// Reads `count` numbers from the next line, which must hold exactly those.
bool Reader::readNumberLine(const Line& start, double* values, std::size_t count, const std::string& what)
{
    const Line* line = cursor_.peek();
    if (!line || !looksNumeric(line->tokens[0].text)) {
        const auto where = line ? line->start() : SourceLocation{start.number, 1};
        sink_.error(where, what + " needs a line of " + std::to_string(count) + " numbers after line " +
                               std::to_string(start.number));
        return false;
    }
    if (line->tokens.size() != count) {
        sink_.error(line->start(), what + ": this line has " + std::to_string(line->tokens.size()) +
                                       " numbers; it needs " + std::to_string(count));
        skipNumberLines();
        return false;
    }
    const bool ok = numbers(*line, 0, values, count, what);
    cursor_.skip();
    return ok;
}

// A matrix is 4 rows of 4 numbers, each row on its own line; the first row may stand on the
// record's own line from token `firstToken` on.
bool Reader::readMatrix(const Line& line, std::size_t firstToken, Matrix4& matrix, const std::string& what)
{
    std::size_t row = 0;
    if (line.tokens.size() > firstToken) {
        if (line.tokens.size() - firstToken != 4) {
            sink_.error(line.at(firstToken), "a row of " + what + " has 4 numbers; this one has " +
                                                 std::to_string(line.tokens.size() - firstToken));
            skipNumberLines();
            return false;
        }
        if (!numbers(line, firstToken, &matrix.values[0], 4, what)) {
            skipNumberLines();
            return false;
        }
        row = 1;
    }
    for (; row < 4; ++row) {
        const Line* next = cursor_.peek();
        if (!next || !looksNumeric(next->tokens[0].text)) {
            const auto where = next ? next->start() : SourceLocation{line.number, 1};
            sink_.error(where, what + " has " + std::to_string(row) + " of its 4 rows");
            return false;
        }
        if (next->tokens.size() != 4) {
            sink_.error(next->start(), "a row of " + what + " has 4 numbers; this one has " +
                                           std::to_string(next->tokens.size()));
            skipNumberLines();
            return false;
        }
        const bool ok = numbers(*next, 0, &matrix.values[row * 4], 4, what);
        cursor_.skip();
        if (!ok) {
            skipNumberLines();
            return false;
        }
    }
    return true;
}

// A known section written wrongly: say how it is written, then read past it.
void Reader::badHeader(const Line& header)
{
    const Line copy = header;
    const auto word = copy.tokens[0].text;
    if (!knownKeyword(word)) {
        sink_.error(copy.start(), "unknown section " + inQuotes(word) + "; did you mean " + upper(word) + "?");
    } else if (word == "DESCRIPTION" && copy.tokens.size() == 1) {
        sink_.error(copy.start(), "DESCRIPTION needs a word after it: the type of its text (DESCRIPTION type)");
    } else if (word == "STATEMACHINE" && copy.tokens.size() == 1) {
        sink_.error(copy.start(), "STATEMACHINE needs a word after it: the machine's name (STATEMACHINE name)");
    } else {
        const std::size_t extra = copy.tokens.size() > 2 || word == "DESCRIPTION" || word == "STATEMACHINE" ? 2 : 1;
        sink_.error(copy.at(extra), "unexpected " + inQuotes(copy.tokens[extra].text) + " after " +
                                        std::string(word) + "; a section name stands alone on its line");
    }
    skipSection(copy);
}

void Reader::skipSection(const Line& header)
{
    std::vector<Line> lines;
    if (!cursor_.rawUntilEnd(lines))
        reportMissingEnd(header, nullptr);
    else
        cursor_.next();
}

void Reader::readUnknownSection(const Line& header)
{
    const std::string name(header.tokens[0].text);
    const auto location = header.start();
    std::vector<std::string_view> known;
    for (const auto& section : sectionNames)
        known.push_back(section.keyword);
    const auto close = closestName(name, known);
    std::vector<Line> lines;
    const bool closed = cursor_.rawUntilEnd(lines);
    if (!close.empty()) {
        sink_.error(location, "unknown section " + inQuotes(name) + "; did you mean " + std::string(close) + "?");
    } else {
        UnknownSection section;
        section.format = "so";
        section.name = name;
        section.location = location;
        for (std::size_t i = 0; i < lines.size(); ++i) {
            if (i > 0)
                section.text += '\n';
            section.text += lines[i].text;
        }
        sink_.warning(location, "unknown section " + inQuotes(name) + " is kept as it is, but somod does not use it");
        object_.unknownSections.push_back(std::move(section));
    }
    if (!closed)
        truncated("section " + name + " (line " + std::to_string(location.line) +
                  ") has no END; the file may be truncated");
    else if (const Line* end = cursor_.next())
        checkEnd(*end);
}

// The hierarchy and the matrices name parts that may come later in the file.
void Reader::resolvePending()
{
    std::unordered_map<std::string_view, std::size_t> parts;
    for (std::size_t i = 0; i < object_.parts.size(); ++i)
        parts.try_emplace(object_.parts[i].name, i);
    std::vector<std::uint32_t> parentLine(object_.parts.size(), 0);
    for (const auto& pending : parents_) {
        const auto it = parts.find(pending.child);
        if (it == parts.end()) {
            sink_.error(pending.childLocation, "HIERARCHY names no part " + inQuotes(pending.child));
            continue;
        }
        auto& part = object_.parts[it->second];
        if (parentLine[it->second] != 0) {
            sink_.error(pending.childLocation, "part " + inQuotes(pending.child) + " already has a parent (line " +
                                                   std::to_string(parentLine[it->second]) + ")");
            continue;
        }
        parentLine[it->second] = pending.childLocation.line;
        part.parent = pending.parent;
        part.parentLocation = pending.parentLocation;
    }
    std::vector<std::uint32_t> matrixLine(object_.parts.size(), 0);
    for (const auto& pending : matrices_) {
        const auto it = parts.find(pending.part);
        if (it == parts.end()) {
            sink_.error(pending.location, "MATRICES names no part " + inQuotes(pending.part));
            continue;
        }
        if (matrixLine[it->second] != 0) {
            sink_.error(pending.location, "part " + inQuotes(pending.part) + " already has a matrix (line " +
                                              std::to_string(matrixLine[it->second]) + ")");
            continue;
        }
        matrixLine[it->second] = pending.location.line;
        object_.parts[it->second].matrix = pending.matrix;
        object_.parts[it->second].matrixLocation = pending.location;
    }
}

std::optional<SmartObject> read(std::string_view input, DiagnosticSink& sink)
{
    return Reader(input, sink).read();
}

}  // namespace somod::legacy