#include "legacyreader.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "legacylexer.h"
#include "legacysections.h"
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

namespace {

std::string inQuotes(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

bool looksNumeric(std::string_view text)
{
    if (text.empty())
        return false;
    const char c = text.front();
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

bool isUpperWord(std::string_view text)
{
    if (text.size() < 2 || text.front() < 'A' || text.front() > 'Z')
        return false;
    for (const char c : text)
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
            return false;
    return true;
}

bool knownKeyword(std::string_view word)
{
    for (const auto& name : sectionNames)
        if (name.keyword == word)
            return true;
    return word == "BEHAVIORS:";
}

std::string upper(std::string_view text)
{
    std::string result(text);
    for (auto& c : result)
        if (c >= 'a' && c <= 'z')
            c = static_cast<char>(c - 'a' + 'A');
    return result;
}

// A line that opens a section somod does not know: one word in capitals.
bool isUnknownSectionHeader(const Line& line)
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

void Reader::readParts(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        constexpr std::string_view form = "name file [mass [x y z of the centre of mass]]";
        if (!arity(line, 2, 6, form))
            return;
        Part part;
        part.name = line.tokens[0].text;
        part.file = line.tokens[1].text;
        part.location = line.at(0);
        part.fileLocation = line.at(1);
        const std::string what = "part " + inQuotes(part.name);
        if (line.tokens.size() >= 3) {
            double mass = 0;
            if (!number(line, 2, mass, "the mass of " + what))
                return;
            part.mass = mass;
        }
        if (line.tokens.size() == 4 || line.tokens.size() == 5) {
            sink_.error(line.at(3), "the centre of mass of " + what + " needs three numbers; found " +
                                        std::to_string(line.tokens.size() - 3));
            return;
        }
        if (line.tokens.size() == 6) {
            Vec3 center{};
            if (!numbers(line, 3, center.data(), 3, "the centre of mass of " + what))
                return;
            part.centerOfMass = center;
        }
        object_.parts.push_back(std::move(part));
    });
}

void Reader::readHierarchy(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 2, 2, "parent child (ROOT for a part with no parent)"))
            return;
        const auto parent = line.tokens[0].text;
        parents_.push_back({std::string(line.tokens[1].text), parent == "ROOT" ? std::string() : std::string(parent),
                            line.at(1), line.at(0)});
    });
}

void Reader::readMatrices(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        PendingMatrix pending;
        pending.part = line.tokens[0].text;
        pending.location = line.at(0);
        if (readMatrix(line, 1, pending.matrix, "the matrix of part " + inQuotes(pending.part)))
            matrices_.push_back(std::move(pending));
    });
}

void Reader::readActions(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        Action action;
        action.name = line.tokens[0].text;
        action.location = line.at(0);
        if (line.tokens.size() < 2) {
            sink_.error(line.start(), "action " + inQuotes(action.name) + " has no type; expected matrix or rotation");
            skipNumberLines();
            return;
        }
        const auto type = line.tokens[1].text;
        const std::string what = "action " + inQuotes(action.name);
        if (type == "matrix") {
            action.type = ActionType::Matrix;
            action.dataLocation = line.tokens.size() > 2 ? line.at(2) : SourceLocation{line.number + 1, 1};
            if (readMatrix(line, 2, action.matrix, "the matrix of " + what))
                object_.actions.push_back(std::move(action));
            return;
        }
        if (type == "rotation") {
            action.type = ActionType::Rotation;
            double data[7] = {};
            bool ok = false;
            if (line.tokens.size() == 9) {
                action.dataLocation = line.at(2);
                ok = numbers(line, 2, data, 7, "the rotation of " + what);
            } else if (line.tokens.size() == 2) {
                if (const Line* next = cursor_.peek())
                    action.dataLocation = next->start();
                ok = readNumberLine(line, data, 7, "the rotation of " + what + " (centre, axis, angle)");
            } else {
                sink_.error(line.at(2), "the rotation of " + what +
                                            " has 7 numbers (centre x y z, axis x y z, angle); this line has " +
                                            std::to_string(line.tokens.size() - 2));
                skipNumberLines();
            }
            if (!ok)
                return;
            action.center = {data[0], data[1], data[2]};
            action.axis = {data[3], data[4], data[5]};
            action.angle = data[6];
            object_.actions.push_back(std::move(action));
            return;
        }
        sink_.error(line.at(1), what + " has unknown type " + inQuotes(type) + "; expected matrix or rotation");
        skipNumberLines();
    });
}

void Reader::readGestures(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        constexpr std::string_view form = "name hand-shape action-algorithm part follow";
        if (!arity(line, 5, 5, form)) {
            skipGestureRest();
            return;
        }
        Gesture gesture;
        gesture.name = line.tokens[0].text;
        gesture.handShape = line.tokens[1].text;
        gesture.algorithm = line.tokens[2].text;
        gesture.part = line.is(3, "-") ? std::string() : std::string(line.tokens[3].text);
        gesture.location = line.at(0);
        gesture.handShapeLocation = line.at(1);
        gesture.algorithmLocation = line.at(2);
        gesture.partLocation = line.at(3);
        const std::string what = "gesture " + inQuotes(gesture.name);
        if (!boolean(line, 4, gesture.follow, "follow of " + what)) {
            skipGestureRest();
            return;
        }
        const Line* flags = cursor_.peek();
        if (!flags || flags->tokens.size() != 3 || sectionHeader(*flags) || flags->is(0, "END")) {
            sink_.error(flags ? flags->start() : SourceLocation{line.number, 1},
                        what + " needs a line 'take put parameter' (true or false, true or false, a number) after line " +
                            std::to_string(line.number));
            skipGestureRest();
            return;
        }
        bool ok = boolean(*flags, 0, gesture.take, "take of " + what);
        ok = boolean(*flags, 1, gesture.put, "put of " + what) && ok;
        ok = number(*flags, 2, gesture.parameter, "the parameter of " + what) && ok;
        const Line flagsCopy = *flags;
        cursor_.skip();
        if (!ok) {
            skipGestureRest();
            return;
        }
        if (!readMatrix(flagsCopy, flagsCopy.tokens.size(), gesture.handMatrix, "the hand matrix of " + what)) {
            skipGestureRest();
            return;
        }
        if (const Line* hand = cursor_.peek(); hand && hand->is(0, "RightHandGeom:")) {
            if (arity(*hand, 2, 2, "RightHandGeom: true|false")) {
                bool right = false;
                if (boolean(*hand, 1, right, "RightHandGeom of " + what))
                    gesture.modeledFor = right ? Hand::Right : Hand::Left;
            }
            cursor_.skip();
        }
        object_.gestures.push_back(std::move(gesture));
    });
}

void Reader::readPositions(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 7, 7, "name x y z direction-x direction-y direction-z"))
            return;
        Position position;
        position.name = line.tokens[0].text;
        position.location = line.at(0);
        const std::string what = "position " + inQuotes(position.name);
        if (numbers(line, 1, position.point.data(), 3, "the point of " + what) &&
            numbers(line, 4, position.direction.data(), 3, "the direction of " + what))
            object_.positions.push_back(std::move(position));
    });
}

void Reader::readCommands(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 6, 6, "name action part ini end inc"))
            return;
        CommandLine command;
        command.name = line.tokens[0].text;
        command.action = line.tokens[1].text;
        command.part = line.tokens[2].text;
        command.location = line.at(0);
        command.actionLocation = line.at(1);
        command.partLocation = line.at(2);
        command.incLocation = line.at(5);
        const std::string what = "command " + inQuotes(command.name);
        bool ok = number(line, 3, command.ini, "ini of " + what);
        ok = number(line, 4, command.end, "end of " + what) && ok;
        ok = number(line, 5, command.inc, "inc of " + what) && ok;
        if (ok)
            object_.commands.push_back(std::move(command));
    });
}

void Reader::readVariables(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 2, 2, "name initial-value"))
            return;
        Variable variable;
        variable.name = line.tokens[0].text;
        variable.location = line.at(0);
        if (number(line, 1, variable.value, "the value of variable " + inQuotes(variable.name)))
            object_.variables.push_back(std::move(variable));
    });
}

// BEHAVIORS holds BEHAVIOR blocks and ends where something else starts: a section, or an
// END. An END that more lines follow closes the section; the last END closes the file.
void Reader::readBehaviors(const Line& header)
{
    (void)header;
    while (const Line* line = cursor_.peek()) {
        if (cursor_.stopped() || sectionHeader(*line) || isUnknownSectionHeader(*line))
            return;
        if (line->is(0, "END")) {
            if (cursor_.onlyCommentsAfterPeeked())
                return;  // the END of the file
            checkEnd(*cursor_.next());
            return;
        }
        const Line* taken = cursor_.next();
        if (taken->is(0, "BEHAVIOR")) {
            readBehavior(*taken);
            continue;
        }
        sink_.error(taken->start(), inQuotes(taken->tokens[0].text) +
                                        " outside a behavior; a behavior starts with BEHAVIOR and its name");
    }
}

void Reader::readBehavior(const Line& header)
{
    Behavior behavior;
    behavior.location = header.start();
    if (header.tokens.size() < 2)
        sink_.error(header.start(), "BEHAVIOR needs a name");
    else if (header.tokens.size() > 2)
        sink_.error(header.at(2), "unexpected " + inQuotes(header.tokens[2].text) + " after the behavior's name");
    if (header.tokens.size() >= 2) {
        behavior.name = header.tokens[1].text;
        behavior.location = header.at(1);
    }
    const auto opened = [&] {
        return "behavior " + inQuotes(behavior.name) + " (line " + std::to_string(behavior.location.line) + ") has no END";
    };
    while (const Line* line = cursor_.peek()) {
        if (cursor_.stopped())
            return;
        if (line->is(0, "END")) {
            checkEnd(*cursor_.next());
            object_.behaviors.push_back(std::move(behavior));
            return;
        }
        if (line->is(0, "BEHAVIOR") || sectionHeader(*line)) {
            sink_.error(line->start(), opened() + " before " + std::string(line->tokens[0].text));
            object_.behaviors.push_back(std::move(behavior));
            return;
        }
        behavior.plan.push_back(instruction(*cursor_.next()));
    }
    truncated(opened() + "; the file may be truncated");
}

Instruction Reader::instruction(const Line& line)
{
    Instruction instruction;
    instruction.name = line.tokens[0].text;
    instruction.location = line.at(0);
    const InstructionSpec* spec = findInstruction(instruction.name);
    std::size_t separate = line.tokens.size();
    if (spec && spec->lastTakesRestOfLine() && line.tokens.size() > spec->params.size())
        separate = spec->params.size();  // the last parameter takes the rest of the line
    for (std::size_t i = 1; i < separate; ++i)
        instruction.args.push_back({std::string(line.tokens[i].text), line.at(i)});
    if (separate < line.tokens.size()) {
        std::string rest;
        if (spec->params.back().kind == ParamKind::PositionList) {
            // "a, b" and "a ,b" mean "a,b"; other spaces stay and make a name the validator refuses.
            for (std::size_t i = separate; i < line.tokens.size(); ++i) {
                const auto token = line.tokens[i].text;
                if (!rest.empty() && rest.back() != ',' && token.front() != ',')
                    rest += ' ';
                rest += token;
            }
        } else {
            rest = line.rest(separate);
        }
        instruction.args.push_back({std::move(rest), line.at(separate)});
    }
    // Numbers are kept in one form, so that the formats agree on them.
    if (spec) {
        for (std::size_t i = 0; i < instruction.args.size() && i < spec->params.size(); ++i) {
            if (spec->params[i].kind != ParamKind::Value)
                continue;
            const auto parsed = parseNumber(instruction.args[i].text);
            if (parsed.ok())
                instruction.args[i].text = formatLegacyNumber(parsed.value);
        }
    }
    return instruction;
}

void Reader::readInfo(const Line& header)
{
    if (seenInfo_)
        sink_.error(header.start(), "a second INFO section; an object has one name");
    seenInfo_ = true;
    std::vector<Line> lines;
    const bool closed = cursor_.rawUntilEnd(lines);
    for (const auto& line : lines) {
        if (line.tokens.empty())
            continue;
        const auto text = line.rest(0);
        if (object_.description.name.empty() && !object_.description.nameLocation.known()) {
            object_.description.name = text;
            object_.description.nameLocation = line.start();
        } else {
            sink_.error(line.start(), "INFO holds the object's name on one line; this is a second line");
        }
    }
    if (!closed)
        reportMissingEnd(header, nullptr);
    else if (const Line* end = cursor_.next())
        checkEnd(*end);
}

// Free text: every line up to END except comment lines, kept as written.
void Reader::readText(const Line& header, std::string& text, SourceLocation& location)
{
    const Line headerCopy = header;
    std::vector<Line> lines;
    const bool closed = cursor_.rawUntilEnd(lines);
    std::vector<std::string_view> kept;
    for (const auto& line : lines) {
        if (line.tokens.empty() && line.commentOffset < line.text.size())
            continue;  // a comment line
        if (kept.empty() && line.tokens.empty())
            continue;  // blank lines before the text
        if (kept.empty())
            location = line.start();
        kept.push_back(line.trimmedRight());
    }
    while (!kept.empty() && kept.back().empty())
        kept.pop_back();
    text.clear();
    for (std::size_t i = 0; i < kept.size(); ++i) {
        if (i > 0)
            text += '\n';
        text += kept[i];
    }
    if (!closed)
        reportMissingEnd(headerCopy, nullptr);
    else if (const Line* end = cursor_.next())
        checkEnd(*end);
}

void Reader::readStateMachine(const Line& header)
{
    StateMachine machine;
    machine.name = header.tokens[1].text;
    machine.location = header.at(1);
    const std::string what = "state machine " + inQuotes(machine.name);
    forEachLine(header, [&](const Line& line) {
        const auto word = line.tokens[0].text;
        if (word == "INITIAL") {
            if (arity(line, 2, 2, "INITIAL state"))
                machine.initialState = line.tokens[1].text;
        } else if (word == "STATE") {
            if (!arity(line, 4, 5, "STATE name x y [entry-behavior]"))
                return;
            State state;
            state.name = line.tokens[1].text;
            state.location = line.at(1);
            if (!number(line, 2, state.x, "x of state " + inQuotes(state.name)) ||
                !number(line, 3, state.y, "y of state " + inQuotes(state.name)))
                return;
            if (line.tokens.size() == 5)
                state.entryBehavior = line.tokens[4].text;
            machine.states.push_back(std::move(state));
        } else if (word == "TRANSITION") {
            if (!arity(line, 4, 4, "TRANSITION from-state to-state interaction"))
                return;
            machine.transitions.push_back({std::string(line.tokens[1].text), std::string(line.tokens[2].text),
                                           std::string(line.tokens[3].text), line.at(1)});
        } else {
            sink_.error(line.start(), "expected INITIAL, STATE or TRANSITION in " + what + ", found " + inQuotes(word));
        }
    });
    object_.stateMachines.push_back(std::move(machine));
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
}  // namespace

std::optional<SmartObject> read(std::string_view input, DiagnosticSink& sink)
{
    return Reader(input, sink).read();
}

}  // namespace somod::legacy
