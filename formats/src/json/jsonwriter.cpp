#include "jsonwriter.h"

#include <cmath>
#include <iterator>
#include <set>
#include <vector>

#include "somod/formats/jsondocument.h"
#include "jsonkeys.h"
#include "jsontext.h"
#include "somod/common/catalog.h"
#include "somod/common/numbers.h"

namespace somod::json {
namespace {

// What a value belongs to ("state 'open' of state machine 'door'"). It holds views only and is
// spelled out when an error needs it, so that writing costs no message text.
struct Owner {
    std::string_view kind;
    std::string_view name;
    std::size_t number = 0;  // names the owner by its 1-based number when it has no name
    const Owner* parent = nullptr;

    std::string describe() const
    {
        std::string out(kind);
        out += ' ';
        out += number > 0 ? std::to_string(number) : quoted(name);
        if (parent)
            out += " of " + parent->describe();
        return out;
    }
};

// Which value of its owner: "name", or "argument 2".
struct Field {
    // Implicit, so that most calls name the field by its key alone.
    Field(const char* name) : key(name) {}
    Field(std::string_view name, std::size_t index) : key(name), number(index) {}
    std::string describe() const { return number > 0 ? std::string(key) + " " + std::to_string(number) : std::string(key); }

    std::string_view key;
    std::size_t number = 0;
};

// Appends objects and arrays in the canonical layout: each container either on one line or
// with one member a line, indented two spaces a level.
class Emitter {
public:
    explicit Emitter(std::string& out) : out_(out) {}

    void open(char bracket, bool multiLine)
    {
        out_ += bracket;
        frames_.push_back({multiLine, true});
    }
    void close(char bracket)
    {
        const auto frame = frames_.back();
        frames_.pop_back();
        if (frame.multiLine && !frame.first)
            newline(frames_.size());
        out_ += bracket;
    }
    // Starts the next element of the innermost array.
    void element()
    {
        auto& frame = frames_.back();
        if (!frame.first)
            out_ += frame.multiLine ? "," : ", ";
        if (frame.multiLine)
            newline(frames_.size());  // one level deeper than the bracket
        frame.first = false;
    }
    // Starts the next member of the innermost object.
    void key(std::string_view key)
    {
        element();
        appendQuoted(out_, key);
        out_ += ": ";
    }

private:
    struct Frame {
        bool multiLine = false;
        bool first = true;
    };
    void newline(std::size_t depth)
    {
        out_ += '\n';
        out_.append(2 * depth, ' ');
    }

    std::string& out_;
    std::vector<Frame> frames_;
};

// Turns model values into JSON text, checking on the way that each reads back the same.
class Writer {
public:
    explicit Writer(DiagnosticSink& sink) : sink_(sink), emit_(out_) {}

    std::string write(const SmartObject& object);

private:
    void text(std::string_view value, SourceLocation where, const Field& field, const Owner& owner);
    void number(double value, SourceLocation where, const Field& field, const Owner& owner);
    void numbers(const double* values, std::size_t count, SourceLocation where, const Field& field, const Owner& owner);
    void matrix(const Matrix4& matrix, SourceLocation where, const Field& field, const Owner& owner);
    void flag(bool value) { out_ += value ? "true" : "false"; }
    void cannotWrite(SourceLocation where, const Field& field, const Owner& owner, const std::string& why);

    template <typename Feature, typename Write>
    void list(std::string_view key, const std::vector<Feature>& features, Write&& write)
    {
        if (features.empty())
            return;
        emit_.key(key);
        emit_.open('[', true);
        for (const auto& feature : features) {
            emit_.element();
            write(feature);
        }
        emit_.close(']');
    }

    void description(const Description& description);
    void part(const Part& part);
    void action(const Action& action);
    void command(const CommandLine& command);
    void position(const Position& position);
    void gesture(const Gesture& gesture);
    void variable(const Variable& variable);
    void behavior(const Behavior& behavior);
    void instruction(const Instruction& instruction, const Owner& behavior);
    void stateMachine(const StateMachine& machine);
    void unknownSection(const UnknownSection& section);
    void unknownMembers(const SmartObject& object);

    DiagnosticSink& sink_;
    std::string out_;
    Emitter emit_;
};

void Writer::cannotWrite(SourceLocation where, const Field& field, const Owner& owner, const std::string& why)
{
    sink_.error(where, "cannot write the " + field.describe() + " of " + owner.describe() + " to a JSON file: " + why);
}

void Writer::text(std::string_view value, SourceLocation where, const Field& field, const Owner& owner)
{
    if (const auto bad = firstInvalidUtf8(value); bad != std::string_view::npos) {
        cannotWrite(where, field, owner,
                    "it is not UTF-8 text (byte " + hexByte(static_cast<unsigned char>(value[bad])) + " at position " +
                        std::to_string(bad + 1) + ")");
        value = {};
    }
    appendQuoted(out_, value);
}

void Writer::number(double value, SourceLocation where, const Field& field, const Owner& owner)
{
    if (!std::isfinite(value)) {
        cannotWrite(where, field, owner, "it is not a finite number (" + formatShortestNumber(value) + ")");
        value = 0;
    }
    out_ += formatShortestNumber(value);
}

void Writer::numbers(const double* values, std::size_t count, SourceLocation where, const Field& field,
                     const Owner& owner)
{
    out_ += '[';
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0)
            out_ += ", ";
        number(values[i], where, field, owner);
    }
    out_ += ']';
}

void Writer::matrix(const Matrix4& matrix, SourceLocation where, const Field& field, const Owner& owner)
{
    out_ += '[';
    for (std::size_t row = 0; row < 4; ++row) {
        if (row > 0)
            out_ += ", ";
        numbers(&matrix.values[row * 4], 4, where, field, owner);
    }
    out_ += ']';
}

std::string Writer::write(const SmartObject& object)
{
    emit_.open('{', true);
    emit_.key("format");
    appendQuoted(out_, keys::formatTag);
    emit_.key("version");
    out_ += "1";
    description(object.description);
    list("parts", object.parts, [&](const Part& p) { part(p); });
    list("actions", object.actions, [&](const Action& a) { action(a); });
    list("commands", object.commands, [&](const CommandLine& c) { command(c); });
    list("positions", object.positions, [&](const Position& p) { position(p); });
    list("gestures", object.gestures, [&](const Gesture& g) { gesture(g); });
    list("variables", object.variables, [&](const Variable& v) { variable(v); });
    list("behaviors", object.behaviors, [&](const Behavior& b) { behavior(b); });
    list("state_machines", object.stateMachines, [&](const StateMachine& m) { stateMachine(m); });
    std::vector<UnknownSection> legacySections;
    for (const auto& section : object.unknownSections)
        if (section.format == "so")
            legacySections.push_back(section);
    list("unknown_sections", legacySections, [&](const UnknownSection& s) { unknownSection(s); });
    unknownMembers(object);
    emit_.close('}');
    out_ += '\n';
    return std::move(out_);
}

void Writer::description(const Description& description)
{
    if (description.name.empty() && description.intent.empty() && description.texts.empty())
        return;
    const Owner object{"the", "object"};
    emit_.key("description");
    emit_.open('{', true);
    if (!description.name.empty()) {
        emit_.key("name");
        text(description.name, description.nameLocation, "name", object);
    }
    if (!description.intent.empty()) {
        emit_.key("intent");
        text(description.intent, description.intentLocation, "intent", object);
    }
    list("texts", description.texts, [&](const DescriptionText& entry) {
        const Owner owner{"description text", entry.type};
        emit_.open('{', false);
        emit_.key("type");
        text(entry.type, entry.location, "type", owner);
        emit_.key("text");
        text(entry.text, entry.location, "text", owner);
        emit_.close('}');
    });
    emit_.close('}');
}

void Writer::part(const Part& part)
{
    const Owner owner{toString(FeatureKind::Part), part.name};
    emit_.open('{', false);
    emit_.key("name");
    text(part.name, part.location, "name", owner);
    emit_.key("file");
    text(part.file, part.fileLocation, "file", owner);
    if (!part.parent.empty()) {
        emit_.key("parent");
        text(part.parent, part.parentLocation, "parent", owner);
    }
    if (!part.matrix.isIdentity()) {
        emit_.key("matrix");
        matrix(part.matrix, part.matrixLocation, "matrix", owner);
    }
    if (part.mass) {
        emit_.key("mass");
        number(*part.mass, part.location, "mass", owner);
    }
    if (part.centerOfMass) {
        emit_.key("center_of_mass");
        numbers(part.centerOfMass->data(), 3, part.location, "center_of_mass", owner);
    }
    emit_.close('}');
}

void Writer::action(const Action& action)
{
    const Owner owner{toString(FeatureKind::Action), action.name};
    emit_.open('{', false);
    emit_.key("name");
    text(action.name, action.location, "name", owner);
    emit_.key("type");
    if (action.type == ActionType::Matrix) {
        out_ += "\"matrix\"";
        emit_.key("matrix");
        matrix(action.matrix, action.dataLocation, "matrix", owner);
    } else {
        out_ += "\"rotation\"";
        emit_.key("center");
        numbers(action.center.data(), 3, action.dataLocation, "center", owner);
        emit_.key("axis");
        numbers(action.axis.data(), 3, action.dataLocation, "axis", owner);
        emit_.key("angle");
        number(action.angle, action.dataLocation, "angle", owner);
    }
    emit_.close('}');
}

void Writer::command(const CommandLine& command)
{
    const Owner owner{toString(FeatureKind::Command), command.name};
    emit_.open('{', false);
    emit_.key("name");
    text(command.name, command.location, "name", owner);
    emit_.key("action");
    text(command.action, command.actionLocation, "action", owner);
    emit_.key("part");
    text(command.part, command.partLocation, "part", owner);
    emit_.key("ini");
    number(command.ini, command.location, "ini", owner);
    emit_.key("end");
    number(command.end, command.location, "end", owner);
    emit_.key("inc");
    number(command.inc, command.incLocation, "inc", owner);
    emit_.close('}');
}

void Writer::position(const Position& position)
{
    const Owner owner{toString(FeatureKind::Position), position.name};
    emit_.open('{', false);
    emit_.key("name");
    text(position.name, position.location, "name", owner);
    emit_.key("point");
    numbers(position.point.data(), 3, position.location, "point", owner);
    emit_.key("direction");
    numbers(position.direction.data(), 3, position.location, "direction", owner);
    emit_.close('}');
}

void Writer::gesture(const Gesture& gesture)
{
    const Owner owner{toString(FeatureKind::Gesture), gesture.name};
    emit_.open('{', false);
    emit_.key("name");
    text(gesture.name, gesture.location, "name", owner);
    emit_.key("hand_shape");
    text(gesture.handShape, gesture.handShapeLocation, "hand_shape", owner);
    emit_.key("algorithm");
    text(gesture.algorithm, gesture.algorithmLocation, "algorithm", owner);
    if (!gesture.part.empty()) {
        emit_.key("part");
        text(gesture.part, gesture.partLocation, "part", owner);
    }
    emit_.key("follow");
    flag(gesture.follow);
    emit_.key("take");
    flag(gesture.take);
    emit_.key("put");
    flag(gesture.put);
    emit_.key("parameter");
    number(gesture.parameter, gesture.location, "parameter", owner);
    emit_.key("hand_matrix");
    matrix(gesture.handMatrix, gesture.location, "hand_matrix", owner);
    emit_.key("modeled_for");
    appendQuoted(out_, toString(gesture.modeledFor));
    emit_.close('}');
}

void Writer::variable(const Variable& variable)
{
    const Owner owner{toString(FeatureKind::Variable), variable.name};
    emit_.open('{', false);
    emit_.key("name");
    text(variable.name, variable.location, "name", owner);
    emit_.key("value");
    number(variable.value, variable.location, "value", owner);
    emit_.close('}');
}

void Writer::behavior(const Behavior& behavior)
{
    const Owner owner{toString(FeatureKind::Behavior), behavior.name};
    emit_.open('{', true);
    emit_.key("name");
    text(behavior.name, behavior.location, "name", owner);
    list("plan", behavior.plan, [&](const Instruction& step) { instruction(step, owner); });
    emit_.close('}');
}

// Value parameters that hold a number are written as JSON numbers; all else as strings.
void Writer::instruction(const Instruction& instruction, const Owner& behavior)
{
    const Owner owner{"instruction", instruction.name, 0, &behavior};
    out_ += '[';
    text(instruction.name, instruction.location, "name", owner);
    const InstructionSpec* spec = findInstruction(instruction.name);
    for (std::size_t i = 0; i < instruction.args.size(); ++i) {
        const auto& arg = instruction.args[i];
        out_ += ", ";
        const bool valueSlot = spec && i < spec->params.size() && spec->params[i].kind == ParamKind::Value;
        const auto parsed = valueSlot ? parseNumber(arg.text) : ParsedNumber{};
        if (parsed.ok())
            out_ += formatShortestNumber(parsed.value);
        else
            text(arg.text, arg.location, Field("argument", i + 1), owner);
    }
    out_ += ']';
}

void Writer::stateMachine(const StateMachine& machine)
{
    const Owner owner{toString(FeatureKind::StateMachine), machine.name};
    emit_.open('{', true);
    emit_.key("name");
    text(machine.name, machine.location, "name", owner);
    if (!machine.initialState.empty()) {
        emit_.key("initial");
        text(machine.initialState, machine.location, "initial", owner);
    }
    list("states", machine.states, [&](const State& state) {
        const Owner stateOwner{"state", state.name, 0, &owner};
        emit_.open('{', false);
        emit_.key("name");
        text(state.name, state.location, "name", stateOwner);
        emit_.key("x");
        number(state.x, state.location, "x", stateOwner);
        emit_.key("y");
        number(state.y, state.location, "y", stateOwner);
        if (!state.entryBehavior.empty()) {
            emit_.key("entry");
            text(state.entryBehavior, state.location, "entry", stateOwner);
        }
        emit_.close('}');
    });
    std::size_t transitionNumber = 0;
    list("transitions", machine.transitions, [&](const Transition& transition) {
        const Owner transitionOwner{"transition", {}, ++transitionNumber, &owner};
        emit_.open('{', false);
        emit_.key("from");
        text(transition.from, transition.location, "from", transitionOwner);
        emit_.key("to");
        text(transition.to, transition.location, "to", transitionOwner);
        emit_.key("interaction");
        text(transition.interaction, transition.location, "interaction", transitionOwner);
        emit_.close('}');
    });
    emit_.close('}');
}

void Writer::unknownSection(const UnknownSection& section)
{
    const Owner owner{"unknown section", section.name};
    emit_.open('{', false);
    emit_.key("name");
    text(section.name, section.location, "name", owner);
    emit_.key("text");
    text(section.text, section.location, "text", owner);
    emit_.close('}');
}

// Members a newer version wrote go back as they came, after the known ones; their text is
// parsed again so that what is written is always one well-formed JSON value.
void Writer::unknownMembers(const SmartObject& object)
{
    std::set<std::string_view> written(std::begin(keys::topLevel), std::end(keys::topLevel));
    for (const auto& section : object.unknownSections) {
        if (section.format == "so")
            continue;
        if (section.format != "json") {
            sink_.warning(section.location, "the JSON format cannot hold the unknown " + section.format + " section " +
                                                quoted(section.name) + "; it is left out");
            continue;
        }
        const Owner owner{"unknown member", section.name};
        const auto cannot = [&](const std::string& why) {
            sink_.error(section.location, "cannot write the " + owner.describe() + " to a JSON file: " + why);
        };
        if (const auto bad = firstInvalidUtf8(section.name); bad != std::string_view::npos) {
            cannot("its name is not UTF-8 text (byte " + hexByte(static_cast<unsigned char>(section.name[bad])) + ")");
            continue;
        }
        if (!written.insert(section.name).second) {
            cannot("the file already has a member of that name");
            continue;
        }
        Document document;
        DiagnosticSink problems("text");
        if (!parse(section.text, document, problems, maxNestingDepth - 1)) {
            const auto& first = problems.diagnostics().front();
            cannot("its text is not one JSON value (" + first.message + ", at line " +
                   std::to_string(first.location.line) + ", column " + std::to_string(first.location.column) +
                   " of the text)");
            continue;
        }
        emit_.key(section.name);
        appendCompact(document, document.root, out_);
    }
}

}  // namespace

std::string write(const SmartObject& object, DiagnosticSink& sink)
{
    return Writer(sink).write(object);
}

}  // namespace somod::json
