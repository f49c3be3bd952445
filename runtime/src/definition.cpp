#include "somod/runtime/definition.h"

#include <algorithm>

#include "somod/common/availability.h"
#include "somod/common/numbers.h"
#include "somod/common/planblocks.h"
#include "somod/common/validator.h"
#include "somod/formats/fileio.h"

namespace somod::runtime {
Definition::Definition(SmartObject object, std::string fileName)
    : model_(std::move(object)), names_(model_), fileName_(std::move(fileName))
{
}

std::shared_ptr<const Definition> Definition::compile(SmartObject object, const std::string& fileName,
                                                      std::vector<Diagnostic>& diagnostics)
{
    diagnostics = validate(object, fileName);
    if (hasErrors(diagnostics))
        return nullptr;
    std::shared_ptr<Definition> definition(new Definition(std::move(object), fileName));
    definition->compileParts();
    definition->compileCommands();
    definition->compilePlans();
    definition->compileAvailability();
    return definition;
}

std::shared_ptr<const Definition> Definition::load(const std::filesystem::path& file,
                                                   std::vector<Diagnostic>& diagnostics, bool* readable)
{
    auto read = readSmartObject(file);
    for (auto& diagnostic : read.diagnostics)
        diagnostics.push_back(std::move(diagnostic));
    if (readable)
        *readable = read.ok();
    if (!read.ok())
        return nullptr;
    std::vector<Diagnostic> validation;
    auto definition = compile(std::move(*read.object), file.string(), validation);
    for (auto& diagnostic : validation)
        if (diagnostic.severity == Severity::Error)
            diagnostics.push_back(std::move(diagnostic));
    return definition;
}

std::optional<std::uint32_t> Definition::behavior(std::string_view name) const
{
    return names_.find(FeatureKind::Behavior, name);
}

// What somod::availability() decides, taken apart once (the model does not change): the
// type, then the CheckVars that open the plan (openingChecks()); only a UseIndex among them
// makes the variables depend on the values, and then availability() is asked each time.
void Definition::compileAvailability()
{
    for (const auto& behavior : model_.behaviors) {
        Decision decision;
        decision.kind = Decision::Kind::Equal;
        decision.begin = static_cast<std::uint32_t>(equalPairs_.size());
        if (behaviorType(behavior) != BehaviorType::UserSelectable)
            decision.kind = Decision::Kind::Never;
        for (const auto& [check, useIndex] : openingChecks(behavior)) {
            if (decision.kind != Decision::Kind::Equal)
                break;
            if (check->args.size() != 2) {
                decision.kind = Decision::Kind::Never;
            } else if (useIndex) {
                decision.kind = Decision::Kind::Ask;
            } else {
                // With no index a name stands for itself (NameTable::indexed).
                const auto a = names_.find(FeatureKind::Variable, check->args[0].text);
                const auto b = names_.find(FeatureKind::Variable, check->args[1].text);
                if (a && b)
                    equalPairs_.emplace_back(*a, *b);
                else
                    decision.kind = Decision::Kind::Never;
            }
        }
        if (decision.kind != Decision::Kind::Equal)
            equalPairs_.resize(decision.begin);
        decision.count = static_cast<std::uint32_t>(equalPairs_.size()) - decision.begin;
        decisions_.push_back(decision);
    }
}

bool Definition::available(std::uint32_t behavior, std::span<const double> values) const
{
    const auto& decision = decisions_[behavior];
    switch (decision.kind) {
    case Decision::Kind::Never: return false;
    case Decision::Kind::Equal: {
        const auto pairs = std::span(equalPairs_).subspan(decision.begin, decision.count);
        return std::all_of(pairs.begin(), pairs.end(), [&](const auto& pair) {
            return pair.first < values.size() && pair.second < values.size() &&
                   valuesEqual(values[pair.first], values[pair.second]);
        });
    }
    case Decision::Kind::Ask: break;
    }
    return availability(names_, model_.behaviors[behavior], values).available;
}

std::span<const std::pair<std::uint32_t, std::uint32_t>> Definition::variants(const Operand& operand) const
{
    return {variants_.data() + operand.variantsBegin, operand.variantsCount};
}

std::span<const std::uint32_t> Definition::list(const Operand& operand) const
{
    return {lists_.data() + operand.listBegin, operand.listCount};
}

// Parents before children; the validator has excluded cycles and unknown parents.
void Definition::compileParts()
{
    const auto& parts = model_.parts;
    parents_.assign(parts.size(), -1);
    for (std::size_t i = 0; i < parts.size(); ++i)
        if (!parts[i].parent.empty())
            parents_[i] = static_cast<std::int32_t>(*names_.find(FeatureKind::Part, parts[i].parent));
    std::vector<std::uint8_t> placed(parts.size(), 0);
    std::vector<std::uint32_t> chain;
    for (std::uint32_t i = 0; i < parts.size(); ++i) {
        chain.clear();
        for (auto p = static_cast<std::int32_t>(i); p >= 0 && !placed[static_cast<std::size_t>(p)];
             p = parents_[static_cast<std::size_t>(p)])
            chain.push_back(static_cast<std::uint32_t>(p));
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            placed[*it] = 1;
            partOrder_.push_back(*it);
        }
    }
    partPairs_.assign(parts.size(), {});
    for (const auto& part : parts) {
        rest_.push_back(toAffine(part.matrix));
        restInverse_.push_back(rest_.back().inverse());
    }
    for (const auto& action : model_.actions)
        motions_.emplace_back(action);
}

void Definition::compileCommands()
{
    const auto& lines = model_.commands;
    commandGroupOf_.assign(lines.size(), none);
    // Pairs in the order of the object's actions, so that a part's actions compose in a fixed order.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> found;
    for (const auto& line : lines)
        found.emplace_back(*names_.find(FeatureKind::Action, line.action), *names_.find(FeatureKind::Part, line.part));
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    for (const auto& [action, part] : found) {
        partPairs_[part].push_back(static_cast<std::uint32_t>(pairs_.size()));
        pairs_.push_back({part, action});
    }
    const auto pairOf = [&](std::uint32_t part, std::uint32_t action) {
        const auto it = std::lower_bound(found.begin(), found.end(), std::pair{action, part});
        return static_cast<std::uint32_t>(it - found.begin());
    };
    for (const auto name : names_.names(FeatureKind::Command)) {
        const auto group = static_cast<std::uint32_t>(commandGroups_.size());
        auto& compiled = commandGroups_.emplace_back();
        commandNames_.push_back(name);
        for (const auto index : names_.findAll(FeatureKind::Command, name)) {
            const auto& line = lines[index];
            commandGroupOf_[index] = group;
            compiled.push_back({pairOf(*names_.find(FeatureKind::Part, line.part),
                                       *names_.find(FeatureKind::Action, line.action)),
                                line.ini, line.end, line.inc});
        }
    }
    positionGroupOf_.assign(model_.positions.size(), none);
    for (const auto name : names_.names(FeatureKind::Position)) {
        const auto group = static_cast<std::uint32_t>(positionGroups_.size());
        auto& slots = positionGroups_.emplace_back();
        for (const auto index : names_.findAll(FeatureKind::Position, name)) {
            positionGroupOf_[index] = group;
            slots.push_back(index);
        }
    }
}

std::uint32_t Definition::resolve(FeatureKind kind, std::string_view name) const
{
    const auto index = names_.find(kind, name);
    if (!index)
        return none;
    if (kind == FeatureKind::Position)
        return positionGroupOf_[*index];
    if (kind == FeatureKind::Command)
        return commandGroupOf_[*index];
    return *index;
}

std::uint32_t Definition::addOperand(FeatureKind kind, ParamKind param, const Argument& arg, bool indexed)
{
    Operand operand;
    operand.text = arg.text;
    operand.index = resolve(kind, arg.text);
    if (indexed) {
        // name_<k> variants that exist, for UseIndex.
        operand.variantsBegin = static_cast<std::uint32_t>(variants_.size());
        const std::string prefix = arg.text + "_";
        for (const auto candidate : names_.names(kind)) {
            if (!candidate.starts_with(prefix) || candidate.size() == prefix.size())
                continue;
            const auto digits = candidate.substr(prefix.size());
            if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
                digits.size() > 9)
                continue;
            variants_.emplace_back(static_cast<std::uint32_t>(std::stoul(std::string(digits))), resolve(kind, candidate));
        }
        operand.variantsCount = static_cast<std::uint32_t>(variants_.size()) - operand.variantsBegin;
    }
    (void)param;
    operands_.push_back(operand);
    return static_cast<std::uint32_t>(operands_.size() - 1);
}

void Definition::compilePlans()
{
    const auto& catalog = Catalog::instance();
    behaviors_.reserve(model_.behaviors.size());
    for (std::uint32_t b = 0; b < model_.behaviors.size(); ++b) {
        const auto& behavior = model_.behaviors[b];
        auto& compiled = behaviors_.emplace_back();
        compiled.name = behavior.name;
        compiled.type = behaviorType(behavior);
        if (compiled.type == BehaviorType::ObjectControl)
            objectControl_.push_back(b);
        const auto blocks = matchBlocks(behavior.plan);
        for (std::size_t at = 0; at < behavior.plan.size(); ++at) {
            const auto& instruction = behavior.plan[at];
            const InstructionSpec& spec = *catalog.find(instruction.name);
            CompiledInstruction out;
            out.op = spec.op;
            out.line = instruction.location.line;
            out.argc = static_cast<std::uint8_t>(instruction.args.size());
            for (std::size_t i = 0; i < instruction.args.size(); ++i) {
                const auto& param = spec.params[i];
                const auto& arg = instruction.args[i];
                const bool indexed = spec.indexed && !param.returnValue;
                if (param.kind == ParamKind::PositionList) {
                    Operand list;
                    list.text = arg.text;
                    std::vector<std::uint32_t> items;
                    std::string_view text = arg.text;
                    for (std::size_t start = 0; start <= text.size();) {
                        const auto comma = std::min(text.find(',', start), text.size());
                        items.push_back(addOperand(FeatureKind::Position, param.kind,
                                                   {std::string(text.substr(start, comma - start)), arg.location},
                                                   indexed));
                        start = comma + 1;
                    }
                    list.listBegin = static_cast<std::uint32_t>(lists_.size());
                    list.listCount = static_cast<std::uint32_t>(items.size());
                    lists_.insert(lists_.end(), items.begin(), items.end());
                    operands_.push_back(list);
                    out.args[i] = static_cast<std::uint32_t>(operands_.size() - 1);
                } else if (const auto kind = namedFeature(param.kind)) {
                    out.args[i] = addOperand(*kind, param.kind, arg, indexed);
                } else {
                    Operand plain;
                    plain.text = arg.text;
                    if (param.kind == ParamKind::Value)
                        plain.value = parseNumber(arg.text).value;
                    operands_.push_back(plain);
                    out.args[i] = static_cast<std::uint32_t>(operands_.size() - 1);
                }
            }
            out.nextBranch = blocks.branches[at].next;
            out.endIf = blocks.branches[at].end;
            compiled.plan.push_back(out);
        }
    }
}

}  // namespace somod::runtime
