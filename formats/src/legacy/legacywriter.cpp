#include "legacywriter.h"

#include <algorithm>
#include <unordered_map>

#include "legacysections.h"
#include "somod/common/catalog.h"
#include "somod/common/names.h"
#include "somod/common/numbers.h"

namespace somod::legacy {
namespace {

constexpr std::size_t nameWidth = 16;
constexpr std::size_t instructionWidth = 12;

std::string inQuotes(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

bool startsWithEndWord(std::string_view line)
{
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos)
        return false;
    line.remove_prefix(first);
    const auto word = line.substr(0, line.find_first_of(" \t"));
    return word == "END";
}

// Everything the writer emits goes through here, so that a value it cannot write in a way
// that reads back the same is refused with an error instead of silently changed.
class Writer {
public:
    explicit Writer(DiagnosticSink& sink) : sink_(sink) {}

    std::string write(const SmartObject& object);

private:
    void section(Section section) { out_ += keyword(section); out_ += '\n'; }
    void sectionWithWord(Section section, std::string_view word, SourceLocation where, std::string_view what);
    void end(Section section);
    void comment(std::string_view text) { out_ += "# "; out_ += text; out_ += '\n'; }

    // A word of a line; `what` names it in an error.
    void token(std::string_view text, SourceLocation where, std::string_view what);
    void padded(std::string_view text, SourceLocation where, std::string_view what, std::size_t width);
    // A fixed word of the format (ROOT, -), padded like a name.
    void paddedWord(std::string_view word, std::size_t width);
    void number(double value);
    void numbers(const double* values, std::size_t count);
    void matrixRows(const Matrix4& matrix, std::string_view indent);
    void textLines(std::string_view text, SourceLocation where, std::string_view what);
    void newline() { out_ += '\n'; }
    void space() { out_ += ' '; }

    void info(const Description& description);
    void parts(const SmartObject& object);
    void refuseRepeatedPartNames(const SmartObject& object);
    void actions(const SmartObject& object);
    void gestures(const SmartObject& object);
    void plans(const SmartObject& object);
    void instruction(const Instruction& instruction, std::string_view behavior);
    void stateMachine(const StateMachine& machine);

    DiagnosticSink& sink_;
    std::string out_;
};

void Writer::sectionWithWord(Section section, std::string_view word, SourceLocation where, std::string_view what)
{
    out_ += keyword(section);
    space();
    token(word, where, what);
    newline();
}

void Writer::end(Section section)
{
    for (const auto& name : sectionNames)
        if (name.section == section) {
            out_ += "END ";
            out_ += name.endComment;
            out_ += "\n\n";
        }
}

void Writer::token(std::string_view text, SourceLocation where, std::string_view what)
{
    if (const auto problem = nameProblem(text); !problem.empty())
        sink_.error(where, "cannot write " + std::string(what) + " " + inQuotes(text) + " to a .so file: it " +
                               std::string(problem));
    out_ += text;
}

void Writer::padded(std::string_view text, SourceLocation where, std::string_view what, std::size_t width)
{
    token(text, where, what);
    const auto length = codePointCount(text);
    out_.append(length < width ? width - length : 1, ' ');
}

void Writer::paddedWord(std::string_view word, std::size_t width)
{
    out_ += word;
    out_.append(word.size() < width ? width - word.size() : 1, ' ');
}

void Writer::number(double value)
{
    out_ += formatLegacyNumber(value);
}

void Writer::numbers(const double* values, std::size_t count)
{
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0)
            space();
        number(values[i]);
    }
}

void Writer::matrixRows(const Matrix4& matrix, std::string_view indent)
{
    for (std::size_t row = 0; row < 4; ++row) {
        out_ += indent;
        numbers(&matrix.values[row * 4], 4);
        newline();
    }
}

// Free text goes out line by line; a line the reader would take for a comment or an END,
// or spaces it would trim, cannot be written faithfully.
void Writer::textLines(std::string_view text, SourceLocation where, std::string_view what)
{
    std::size_t start = 0;
    std::size_t lineNumber = 1;
    while (start <= text.size()) {
        const auto stop = std::min(text.find('\n', start), text.size());
        const auto line = text.substr(start, stop - start);
        const auto first = line.find_first_not_of(" \t");
        const auto problem = [&](std::string_view why) {
            sink_.error(where, "cannot write " + std::string(what) + " to a .so file: its line " +
                                   std::to_string(lineNumber) + " " + std::string(why));
        };
        if (first != std::string_view::npos && line[first] == '#')
            problem("starts with '#', which would make it a comment");
        else if (startsWithEndWord(line))
            problem("starts with END, which would end the section");
        else if (!line.empty() && (line.back() == ' ' || line.back() == '\t'))
            problem("ends with spaces, which would be lost");
        else if ((lineNumber == 1 || stop == text.size()) && first == std::string_view::npos && !text.empty())
            problem("is blank, and blank lines around a text are not kept");
        else if (std::any_of(line.begin(), line.end(), [](char c) {
                     return (static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f;
                 }))
            problem("holds a control character");
        out_ += line;
        newline();
        start = stop + 1;
        ++lineNumber;
    }
}

std::string Writer::write(const SmartObject& object)
{
    out_ += fileHeader;
    out_ += "\n\n";
    info(object.description);
    parts(object);
    actions(object);
    gestures(object);

    if (!object.positions.empty()) {
        section(Section::Positions);
        comment("name          position / orientation");
        for (const auto& position : object.positions) {
            padded(position.name, position.location, "position name", nameWidth);
            numbers(position.point.data(), 3);
            space();
            numbers(position.direction.data(), 3);
            newline();
        }
        end(Section::Positions);
    }
    if (!object.commands.empty()) {
        section(Section::Commands);
        comment("name          action          part            ini      end      inc");
        for (const auto& command : object.commands) {
            padded(command.name, command.location, "command name", nameWidth);
            padded(command.action, command.actionLocation, "action name", nameWidth);
            padded(command.part, command.partLocation, "part name", nameWidth);
            for (const double value : {command.ini, command.end}) {
                const auto text = formatLegacyNumber(value);
                out_ += text;
                out_.append(text.size() < 9 ? 9 - text.size() : 1, ' ');
            }
            number(command.inc);
            newline();
        }
        end(Section::Commands);
    }
    if (!object.variables.empty()) {
        section(Section::Variables);
        for (const auto& variable : object.variables) {
            padded(variable.name, variable.location, "variable name", nameWidth);
            number(variable.value);
            newline();
        }
        end(Section::Variables);
    }
    plans(object);
    if (!object.description.intent.empty()) {
        section(Section::Intent);
        textLines(object.description.intent, object.description.intentLocation, "the intent");
        end(Section::Intent);
    }
    for (const auto& text : object.description.texts) {
        sectionWithWord(Section::Description, text.type, text.location, "description type");
        textLines(text.text, text.location, "description " + inQuotes(text.type));
        end(Section::Description);
    }
    for (const auto& machine : object.stateMachines)
        stateMachine(machine);
    for (const auto& unknown : object.unknownSections) {
        if (unknown.format != "so")
            continue;  // reported by losses()
        out_ += unknown.name;
        newline();
        if (!unknown.text.empty()) {
            out_ += unknown.text;
            newline();
        }
        out_ += "END\n\n";
    }
    out_ += "END # of file\n";
    return std::move(out_);
}

void Writer::info(const Description& description)
{
    if (description.name.empty())
        return;
    section(Section::Info);
    comment("name");
    const auto& name = description.name;
    const bool control = std::any_of(name.begin(), name.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (control || name.front() == '#' || name.front() == ' ' || name.back() == ' ' || startsWithEndWord(name))
        sink_.error(description.nameLocation,
                    "cannot write the object's name " + inQuotes(name) +
                        " to a .so file: it must be one line that starts with neither '#' nor END nor a space");
    out_ += name;
    newline();
    end(Section::Info);
}

// HIERARCHY and MATRICES name parts, so two parts of one name cannot both be placed.
void Writer::refuseRepeatedPartNames(const SmartObject& object)
{
    std::unordered_map<std::string_view, const Part*> first;
    for (const auto& part : object.parts) {
        const auto [it, fresh] = first.try_emplace(part.name, &part);
        if (!fresh)
            sink_.error(part.location, "cannot write part " + inQuotes(part.name) +
                                           " to a .so file: part " + inQuotes(part.name) + " (line " +
                                           std::to_string(it->second->location.line) +
                                           ") has the same name, and HIERARCHY and MATRICES name parts");
    }
}

void Writer::parts(const SmartObject& object)
{
    if (object.parts.empty())
        return;
    section(Section::Parts);
    comment("name          filename          | mass masscenter");
    for (const auto& part : object.parts) {
        padded(part.name, part.location, "part name", nameWidth);
        token(part.file, part.fileLocation, "part file name");
        if (part.mass) {
            space();
            number(*part.mass);
            if (part.centerOfMass) {
                space();
                numbers(part.centerOfMass->data(), 3);
            }
        } else if (part.centerOfMass) {
            sink_.error(part.location, "cannot write part " + inQuotes(part.name) +
                                           " to a .so file: it has a centre of mass but no mass");
        }
        newline();
    }
    end(Section::Parts);

    const bool hierarchy = std::any_of(object.parts.begin(), object.parts.end(),
                                       [](const Part& part) { return !part.parent.empty(); });
    const bool matrices = std::any_of(object.parts.begin(), object.parts.end(),
                                      [](const Part& part) { return !part.matrix.isIdentity(); });
    if (hierarchy || matrices)
        refuseRepeatedPartNames(object);
    if (hierarchy) {
        section(Section::Hierarchy);
        comment("parent        sun");
        for (const auto& part : object.parts) {
            if (part.parent.empty())
                paddedWord("ROOT", nameWidth);
            else
                padded(part.parent, part.parentLocation, "parent name", nameWidth);
            token(part.name, part.location, "part name");
            newline();
        }
        end(Section::Hierarchy);
    }

    if (matrices) {
        section(Section::Matrices);
        comment("name          type and matrix data");
        for (const auto& part : object.parts) {
            if (part.matrix.isIdentity())
                continue;
            padded(part.name, part.location, "part name", nameWidth);
            numbers(&part.matrix.values[0], 4);
            newline();
            const std::string indent(nameWidth, ' ');
            for (std::size_t row = 1; row < 4; ++row) {
                out_ += indent;
                numbers(&part.matrix.values[row * 4], 4);
                newline();
            }
        }
        end(Section::Matrices);
    }
}

void Writer::actions(const SmartObject& object)
{
    if (object.actions.empty())
        return;
    section(Section::Actions);
    comment("name          type and data (matrix, rot:cent/axis/ang)");
    bool first = true;
    for (const auto& action : object.actions) {
        if (!first)
            newline();
        first = false;
        padded(action.name, action.location, "action name", nameWidth);
        if (action.type == ActionType::Matrix) {
            out_ += "matrix\n";
            matrixRows(action.matrix, "");
        } else {
            out_ += "rotation\n";
            numbers(action.center.data(), 3);
            space();
            numbers(action.axis.data(), 3);
            space();
            number(action.angle);
            newline();
        }
    }
    end(Section::Actions);
}

void Writer::gestures(const SmartObject& object)
{
    if (object.gestures.empty())
        return;
    section(Section::Gestures);
    comment("name          filename          actionfile          part          follow");
    for (const auto& gesture : object.gestures) {
        padded(gesture.name, gesture.location, "gesture name", nameWidth);
        padded(gesture.handShape, gesture.handShapeLocation, "hand shape", nameWidth + 2);
        padded(gesture.algorithm, gesture.algorithmLocation, "action algorithm", nameWidth + 4);
        if (gesture.part.empty())
            paddedWord("-", nameWidth);
        else
            padded(gesture.part, gesture.partLocation, "part name", nameWidth);
        out_ += gesture.follow ? "true" : "false";
        newline();
        out_ += gesture.take ? "true " : "false ";
        out_ += gesture.put ? "true " : "false ";
        number(gesture.parameter);
        newline();
        matrixRows(gesture.handMatrix, "");
        out_ += gesture.modeledFor == Hand::Right ? "RightHandGeom: true\n\n" : "RightHandGeom: false\n\n";
    }
    end(Section::Gestures);
}

void Writer::plans(const SmartObject& object)
{
    if (object.behaviors.empty())
        return;
    out_ += "BEHAVIORS :\n\n";
    for (const auto& behavior : object.behaviors) {
        out_ += "BEHAVIOR ";
        token(behavior.name, behavior.location, "behavior name");
        newline();
        for (const auto& instruction : behavior.plan)
            this->instruction(instruction, behavior.name);
        out_ += "END # of behavior\n\n";
    }
    out_ += "# END OF BEHAVIORS\n\n";
}

void Writer::instruction(const Instruction& instruction, std::string_view behavior)
{
    out_ += "  ";
    const std::string what = "instruction in behavior " + inQuotes(behavior);
    if (instruction.args.empty())
        token(instruction.name, instruction.location, what);
    else
        padded(instruction.name, instruction.location, what, instructionWidth);
    if (instruction.name == "BEHAVIOR")
        sink_.error(instruction.location, "cannot write an instruction named BEHAVIOR to a .so file");
    for (const auto& keyword : sectionNames)
        if (instruction.name == keyword.keyword)
            sink_.error(instruction.location, "cannot write an instruction named " + instruction.name +
                                                  " to a .so file: it would start a section");
    const InstructionSpec* spec = findInstruction(instruction.name);
    for (std::size_t i = 0; i < instruction.args.size(); ++i) {
        const auto& arg = instruction.args[i];
        if (i > 0)
            space();
        const bool restOfLine = spec && spec->lastTakesRestOfLine() && i + 1 == spec->params.size() &&
                                i + 1 == instruction.args.size() && spec->params.back().kind == ParamKind::Text;
        if (!restOfLine) {
            if (spec && i < spec->params.size() && spec->params[i].kind == ParamKind::PositionList) {
                std::string_view list = arg.text;
                for (std::size_t start = 0; start <= list.size();) {
                    const auto comma = std::min(list.find(',', start), list.size());
                    token(list.substr(start, comma - start), arg.location, "position name");
                    if (comma < list.size())
                        out_ += ',';
                    start = comma + 1;
                }
            } else {
                token(arg.text, arg.location, "parameter of " + instruction.name);
            }
            continue;
        }
        const auto& text = arg.text;
        const bool bad = text.empty() || text.front() == '#' || text.front() == ' ' || text.front() == '\t' ||
                         text.back() == ' ' || text.back() == '\t' ||
                         text.find_first_of("\n\r") != std::string::npos ||
                         text.find(" #") != std::string::npos || text.find("\t#") != std::string::npos;
        if (bad)
            sink_.error(arg.location, "cannot write the text " + inQuotes(text) + " of " + instruction.name +
                                          " to a .so file: it must be one non-empty line without surrounding "
                                          "spaces and without ' #', which would start a comment");
        out_ += text;
    }
    newline();
}

void Writer::stateMachine(const StateMachine& machine)
{
    sectionWithWord(Section::StateMachine, machine.name, machine.location, "state machine name");
    if (!machine.initialState.empty()) {
        out_ += "INITIAL ";
        token(machine.initialState, machine.location, "state name");
        newline();
    }
    for (const auto& state : machine.states) {
        out_ += "STATE ";
        token(state.name, state.location, "state name");
        space();
        number(state.x);
        space();
        number(state.y);
        if (!state.entryBehavior.empty()) {
            space();
            token(state.entryBehavior, state.location, "behavior name");
        }
        newline();
    }
    for (const auto& transition : machine.transitions) {
        out_ += "TRANSITION ";
        token(transition.from, transition.location, "state name");
        space();
        token(transition.to, transition.location, "state name");
        space();
        token(transition.interaction, transition.location, "behavior name");
        newline();
    }
    end(Section::StateMachine);
}

}  // namespace

std::string write(const SmartObject& object, DiagnosticSink& sink)
{
    return Writer(sink).write(object);
}

void reportLosses(const SmartObject& object, DiagnosticSink& sink)
{
    for (const auto& unknown : object.unknownSections)
        if (unknown.format != "so")
            sink.warning(unknown.location, "the .so format cannot hold the unknown " + unknown.format + " member " +
                                               inQuotes(unknown.name) + "; it is left out");
}

}  // namespace somod::legacy
