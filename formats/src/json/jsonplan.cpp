#include "jsonplan.h"

#include "somod/common/catalog.h"
#include "somod/common/numbers.h"

namespace somod::json {
namespace {

// What a parameter of each kind holds, for "SetVar: parameter var2 names a variable".
std::string_view holds(ParamKind kind)
{
    switch (kind) {
    case ParamKind::Variable: return "names a variable";
    case ParamKind::Value: return "is a number";
    case ParamKind::Position: return "names a position";
    case ParamKind::PositionList: return "lists positions";
    case ParamKind::Gesture: return "names a gesture";
    case ParamKind::Hand: return "names a hand";
    case ParamKind::Part: return "names a part";
    case ParamKind::Command: return "names a command";
    case ParamKind::Behavior: return "names a behavior";
    case ParamKind::Text: return "is text";
    }
    return "?";
}

// Numbers in value slots are kept in the legacy reader's form ("1.00"), so that a plan reads
// the same from either format; a number anywhere the catalog expects a name is a mistake.
bool readArgument(const ValueReader& values, NodeId id, const Instruction& instruction, const InstructionSpec* spec,
                  std::size_t index, Argument& argument)
{
    const auto& document = values.document();
    const ParamSpec* param = spec && index < spec->params.size() ? &spec->params[index] : nullptr;
    // Spelled out only for a diagnostic: plans are most of a file.
    const auto which = [&] {
        return instruction.name + ": " +
               (param ? "parameter " + std::string(param->name) : "argument " + std::to_string(index + 1));
    };
    const auto& element = document[id];
    argument.location = element.location;
    if (element.kind == NodeKind::String) {
        argument.text = document.text(element);
        if (param && param->kind == ParamKind::Value)
            if (const auto parsed = parseNumber(argument.text); parsed.ok())
                argument.text = formatLegacyNumber(parsed.value);
        return true;
    }
    if (element.kind != NodeKind::Number) {
        values.error(id, which() + " must be a string or a number, found " + describe(document, id));
        return false;
    }
    if (param && param->kind != ParamKind::Value) {
        values.error(id, which() + " " + std::string(holds(param->kind)) + "; found " + describe(document, id));
        return false;
    }
    double value = 0;
    if (!values.number(id, value, which()))
        return false;
    argument.text = formatLegacyNumber(value);
    return true;
}

// An instruction that is not ["Name", arguments...]; always false.
bool reportMalformed(const ValueReader& values, NodeId id, const std::string& what)
{
    const auto& document = values.document();
    if (!values.isA(id, NodeKind::Array, what, "an array [\"Name\", arguments...]"))
        return false;
    const auto name = document[id].first;
    if (name == noNode)
        values.error(id, what + " is empty; an instruction is [\"Name\", arguments...]");
    else
        values.error(name, what + " must start with the instruction's name in a string, found " +
                               describe(document, name));
    return false;
}

}  // namespace

bool readInstruction(const ValueReader& values, NodeId id, std::size_t index, const std::string& behavior,
                     Instruction& instruction)
{
    const auto& document = values.document();
    if (document[id].kind != NodeKind::Array || document[id].count == 0 ||
        document[document[id].first].kind != NodeKind::String)
        return reportMalformed(values, id, "instruction " + std::to_string(index + 1) + " of " + behavior);
    const auto name = document[id].first;
    instruction.name = document.text(document[name]);
    instruction.location = document[name].location;
    const InstructionSpec* spec = findInstruction(instruction.name);
    bool ok = true;
    std::size_t argumentIndex = 0;
    for (auto child = document[name].next; child != noNode; child = document[child].next, ++argumentIndex) {
        Argument argument;
        if (readArgument(values, child, instruction, spec, argumentIndex, argument))
            instruction.args.push_back(std::move(argument));
        else
            ok = false;
    }
    return ok;
}

}  // namespace somod::json
