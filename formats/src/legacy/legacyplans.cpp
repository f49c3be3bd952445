#include "legacyreaderimpl.h"
#include "somod/common/catalog.h"
#include "somod/common/numbers.h"

namespace somod::legacy {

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

}  // namespace somod::legacy
