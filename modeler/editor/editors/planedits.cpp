#include "planedits.h"

#include <algorithm>

#include "somod/common/numbers.h"
#include "somod/common/references.h"
#include "somod/formats/legacyformat.h"

namespace somod::editor {
namespace {

std::string_view nameOf(Op op)
{
    return Catalog::instance().spec(op).name;
}

// The first name of the object's features of `kind` other than `skip`.
std::string firstName(const SmartObject& object, FeatureKind kind, std::string_view skip = {})
{
    for (std::size_t i = 0; i < featureCount(object, kind); ++i)
        if (const auto& name = featureName(object, kind, i); name != skip)
            return name;
    return {};
}

std::string defaultArgument(ParamKind kind, const SmartObject& object, std::string_view behavior)
{
    if (kind == ParamKind::Value)
        return formatLegacyNumber(1);
    if (kind == ParamKind::Hand)
        return std::string(rightHandName);
    if (const auto named = namedFeature(kind))
        return firstName(object, *named, *named == FeatureKind::Behavior ? behavior : std::string_view{});
    return {};
}

void dropEmptyTail(Instruction& instruction)
{
    while (!instruction.args.empty() && instruction.args.back().text.empty())
        instruction.args.pop_back();
}

bool isMarker(const Instruction& instruction)
{
    return instruction.name == nameOf(Op::Private) || instruction.name == nameOf(Op::ObjectControl);
}

bool startsBehaviorBlock(std::string_view text)
{
    std::size_t start = 0;
    while (start < text.size()) {
        auto end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        auto line = text.substr(start, end - start);
        const auto first = line.find_first_not_of(" \t");
        line = first == std::string_view::npos ? std::string_view{} : line.substr(first);
        if (line.starts_with("BEHAVIOR") && (line.size() == 8 || line[8] == ' ' || line[8] == '\t'))
            return true;
        start = end + 1;
    }
    return false;
}

}  // namespace

Instruction newInstruction(const InstructionSpec& spec, const SmartObject& object, std::string_view behavior)
{
    Instruction instruction;
    instruction.name = spec.name;
    for (const auto& param : spec.params) {
        if (param.optional)
            break;
        instruction.args.push_back({defaultArgument(param.kind, object, behavior), {}});
    }
    dropEmptyTail(instruction);
    return instruction;
}

std::vector<Instruction> instructionsToAdd(const InstructionSpec& spec, const SmartObject& object,
                                           std::string_view behavior)
{
    std::vector<Instruction> added{newInstruction(spec, object, behavior)};
    if (spec.op == Op::If)
        added.push_back({std::string(nameOf(Op::EndIf)), {}, {}});
    return added;
}

Instruction changedInstruction(const Instruction& instruction, const InstructionSpec& spec, const SmartObject& object,
                               std::string_view behavior)
{
    Instruction changed = newInstruction(spec, object, behavior);
    changed.location = instruction.location;
    const InstructionSpec* old = findInstruction(instruction.name);
    for (std::size_t i = 0; i < spec.params.size() && i < instruction.args.size(); ++i) {
        // An unknown name is most likely a misspelt instruction: its arguments stay.
        const bool fits = !old || (i < old->params.size() && old->params[i].kind == spec.params[i].kind);
        if (!fits)
            continue;
        if (changed.args.size() <= i)
            changed.args.resize(i + 1);
        changed.args[i] = instruction.args[i];
    }
    dropEmptyTail(changed);
    return changed;
}

void setArgument(Instruction& instruction, int argument, const std::string& text)
{
    const auto at = static_cast<std::size_t>(std::max(0, argument));
    if (instruction.args.size() <= at)
        instruction.args.resize(at + 1);
    instruction.args[at].text = text;
    dropEmptyTail(instruction);
}

std::vector<int> setBehaviorType(std::vector<Instruction>& plan, BehaviorType type)
{
    std::string_view marker;
    if (type == BehaviorType::Private)
        marker = nameOf(Op::Private);
    else if (type == BehaviorType::ObjectControl)
        marker = nameOf(Op::ObjectControl);
    std::vector<Instruction> result;
    std::vector<int> moved(plan.size(), -1);
    // The marker already there keeps its place in the file's history (its location).
    const auto kept = marker.empty() ? plan.end()
                                     : std::find_if(plan.begin(), plan.end(),
                                                    [&](const Instruction& i) { return i.name == marker; });
    if (!marker.empty())
        result.push_back(kept != plan.end() ? *kept : Instruction{std::string(marker), {}, {}});
    for (std::size_t row = 0; row < plan.size(); ++row) {
        if (isMarker(plan[row])) {
            moved[row] = plan.begin() + static_cast<std::ptrdiff_t>(row) == kept ? 0 : -1;
            continue;
        }
        moved[row] = static_cast<int>(result.size());
        result.push_back(std::move(plan[row]));
    }
    plan = std::move(result);
    return moved;
}

void removeRows(std::vector<Instruction>& plan, const std::vector<int>& rows)
{
    for (auto it = rows.rbegin(); it != rows.rend(); ++it)
        if (*it >= 0 && *it < static_cast<int>(plan.size()))
            plan.erase(plan.begin() + *it);
}

std::vector<int> insertRows(std::vector<Instruction>& plan, int at, std::vector<Instruction> instructions)
{
    at = std::clamp(at, 0, static_cast<int>(plan.size()));
    std::vector<int> rows;
    for (int i = 0; i < static_cast<int>(instructions.size()); ++i)
        rows.push_back(at + i);
    plan.insert(plan.begin() + at, std::make_move_iterator(instructions.begin()),
                std::make_move_iterator(instructions.end()));
    return rows;
}

std::vector<int> moveRows(std::vector<Instruction>& plan, const std::vector<int>& rows, int to)
{
    auto moving = instructionsAt(plan, rows);
    const auto before = static_cast<int>(std::count_if(rows.begin(), rows.end(), [to](int row) { return row < to; }));
    removeRows(plan, rows);
    return insertRows(plan, to - before, std::move(moving));
}

std::vector<int> shiftRows(std::vector<Instruction>& plan, const std::vector<int>& rows, int delta)
{
    const int size = static_cast<int>(plan.size());
    if (rows.empty() || rows.front() < 0 || rows.back() >= size || (delta < 0 && rows.front() == 0) ||
        (delta > 0 && rows.back() == size - 1) || delta == 0)
        return rows;
    std::vector<int> result = rows;
    const auto swapAt = [&](std::size_t i) {
        const int row = rows[i];
        std::swap(plan[static_cast<std::size_t>(row)], plan[static_cast<std::size_t>(row + delta)]);
        result[i] = row + delta;
    };
    if (delta < 0) {
        for (std::size_t i = 0; i < rows.size(); ++i)
            swapAt(i);
    } else {
        for (std::size_t i = rows.size(); i-- > 0;)
            swapAt(i);
    }
    return result;
}

std::vector<Instruction> instructionsAt(const std::vector<Instruction>& plan, const std::vector<int>& rows)
{
    std::vector<Instruction> found;
    for (const int row : rows)
        if (row >= 0 && row < static_cast<int>(plan.size()))
            found.push_back(plan[static_cast<std::size_t>(row)]);
    return found;
}

std::string planText(const std::vector<Instruction>& instructions)
{
    std::string text;
    for (const auto& instruction : instructions) {
        text += instruction.name;
        for (const auto& arg : instruction.args)
            text += ' ' + arg.text;
        text += '\n';
    }
    return text;
}

std::optional<std::vector<Instruction>> parsePlanText(std::string_view text, std::string* error)
{
    // The legacy reader knows the syntax: the text becomes the BEHAVIORS section of a file.
    std::string file = "BEHAVIORS :\n";
    if (startsBehaviorBlock(text))
        (file += text) += "\n";
    else
        ((file += "BEHAVIOR clipboard\n") += text) += "\nEND\n";
    file += "# END OF BEHAVIORS\nEND\n";
    auto read = LegacyFormat().read(file, "clipboard");
    if (!read.ok()) {
        if (error) {
            const auto bad = std::find_if(read.diagnostics.begin(), read.diagnostics.end(),
                                          [](const Diagnostic& d) { return d.severity == Severity::Error; });
            *error = bad != read.diagnostics.end() ? bad->message : std::string("not plan instructions");
        }
        return std::nullopt;
    }
    std::vector<Instruction> instructions;
    for (auto& behavior : read.object->behaviors)
        for (auto& instruction : behavior.plan) {
            // They come from no file: no line of the clipboard means anything later.
            instruction.location = {};
            for (auto& arg : instruction.args)
                arg.location = {};
            instructions.push_back(std::move(instruction));
        }
    if (instructions.empty()) {
        if (error)
            *error = "no instructions";
        return std::nullopt;
    }
    return instructions;
}

}  // namespace somod::editor
