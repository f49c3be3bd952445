#include <span>
#include <vector>

#include "context.h"
#include "somod/common/catalog.h"
#include "somod/common/names.h"
#include "somod/common/numbers.h"
#include "somod/common/planblocks.h"

namespace somod::validation {
namespace {

std::string parameterList(const InstructionSpec& spec)
{
    std::string list;
    for (const auto& param : spec.params) {
        if (!list.empty())
            list += ' ';
        list += param.optional ? "[" + std::string(param.name) + "]" : std::string(param.name);
    }
    return list;
}

std::string countText(std::size_t count, std::string_view word)
{
    return std::to_string(count) + " " + std::string(word) + (count == 1 ? "" : "s");
}

class PlanChecker {
public:
    PlanChecker(Context& context, std::size_t index)
        : context_(context), index_(index), behavior_(context.object.behaviors[index]) {}

    void check();

private:
    void instruction(const Instruction& instruction, const InstructionSpec* spec);
    bool arity(const Instruction& instruction, const InstructionSpec& spec);
    void argument(const Instruction& instruction, const ParamSpec& param, const Argument& arg, bool indexed);
    void reference(const Instruction& instruction, FeatureKind kind, std::string_view name, SourceLocation where,
                   bool indexed);
    void blocks(std::uint32_t at);
    void unclosedBlocks();
    void markUsed(const Instruction& instruction, const InstructionSpec* likely);
    Subject about(const Instruction& instruction, int argument = -1) const
    {
        return context_.subject(index_, instruction, argument);
    }

    Context& context_;
    std::size_t index_;
    const Behavior& behavior_;
    int argument_ = -1;  // the one argument() is checking, for reference()
    std::vector<const Instruction*> userInstructions_;
    const Instruction* pendingIndex_ = nullptr;
    const Instruction* firstPrivate_ = nullptr;
    const Instruction* firstObjectControl_ = nullptr;
    // The plan's block errors (planblocks.h), reported as the checker reaches each one.
    std::vector<PlanBlocks::Error> blockErrors_;
    std::size_t nextBlockError_ = 0;
};

void PlanChecker::check()
{
    if (behavior_.plan.empty())
        context_.warning(behavior_.location, subject(FeatureKind::Behavior, index_),
                         "behavior " + inQuotes(behavior_.name) + " has no instructions");
    // The catalog entries first, for the blocks (and for the later checks: nothing runs
    // after the sink is full, so the specs of a plan left unchecked are never read).
    const auto& catalog = Catalog::instance();
    const auto start = context_.specs.size();
    for (const auto& instruction : behavior_.plan)
        context_.specs.push_back(catalog.find(instruction.name));
    const std::span<const InstructionSpec* const> specs(context_.specs.data() + start, behavior_.plan.size());
    blockErrors_ = blockErrors(specs);
    for (std::uint32_t at = 0; at < behavior_.plan.size(); ++at) {
        if (context_.stopped())
            return;
        this->instruction(behavior_.plan[at], specs[at]);
        blocks(at);
    }
    // Markers may stand anywhere in a plan, so the type is known only now.
    const auto type = firstObjectControl_ ? BehaviorType::ObjectControl
                      : firstPrivate_     ? BehaviorType::Private
                                          : BehaviorType::UserSelectable;
    context_.types.push_back(type);
    if (type == BehaviorType::ObjectControl)
        for (const auto* user : userInstructions_)
            context_.error(user->location, about(*user),
                           "object control behavior " + inQuotes(behavior_.name) + " cannot use " + user->name +
                               ": object control behaviors run without a user");
    unclosedBlocks();
    if (pendingIndex_)
        context_.warning(pendingIndex_->location, about(*pendingIndex_),
                         "UseIndex affects nothing: no indexed instruction follows it in behavior " +
                             inQuotes(behavior_.name));
    if (firstPrivate_ && firstObjectControl_)
        context_.error(firstObjectControl_->location, about(*firstObjectControl_),
                       Message("behavior " + inQuotes(behavior_.name) + " is marked both Private (")
                               .cite(about(*firstPrivate_), lineText(firstPrivate_->location)) +=
                           ") and ObjectControl; a behavior has one type");
}

void PlanChecker::instruction(const Instruction& instruction, const InstructionSpec* spec)
{
    const auto& catalog = Catalog::instance();
    if (!spec) {
        std::string message = "unknown instruction " + inQuotes(instruction.name);
        const InstructionSpec* close = catalog.findIgnoringCase(instruction.name);
        if (!close) {
            std::vector<std::string_view> names;
            for (const auto& s : catalog.instructions())
                names.push_back(s.name);
            if (const auto closest = closestName(instruction.name, names); !closest.empty())
                close = catalog.find(closest);
        }
        if (close)
            message += "; did you mean " + std::string(close->name) + "?";
        context_.error(instruction.location, about(instruction), message);
        markUsed(instruction, close);
        return;
    }
    const Op op = spec->op;
    if (op == Op::Private || op == Op::ObjectControl) {
        auto& first = op == Op::Private ? firstPrivate_ : firstObjectControl_;
        if (first)
            context_.warning(instruction.location, about(instruction),
                             Message("behavior " + inQuotes(behavior_.name) + " is already marked " +
                                     std::string(spec->name) + " on ")
                                 .cite(about(*first), lineText(first->location)));
        else
            first = &instruction;
    }
    if (spec->user)
        userInstructions_.push_back(&instruction);

    bool indexed = false;
    if (op == Op::UseIndex) {
        if (pendingIndex_)
            context_.warning(pendingIndex_->location, about(*pendingIndex_),
                             Message("this UseIndex is replaced by the one on ")
                                     .cite(about(instruction), lineText(instruction.location)) +=
                                 " before any instruction uses it");
        pendingIndex_ = &instruction;
    } else if (spec->indexed) {
        indexed = pendingIndex_ != nullptr;
        pendingIndex_ = nullptr;
    }

    if (arity(instruction, *spec)) {
        for (std::size_t i = 0; i < instruction.args.size(); ++i)
            argument(instruction, spec->params[i], instruction.args[i], indexed && !spec->params[i].returnValue);
    } else {
        markUsed(instruction, spec);
    }
}

bool PlanChecker::arity(const Instruction& instruction, const InstructionSpec& spec)
{
    const auto count = instruction.args.size();
    if (count > spec.maxArity()) {
        const auto& extra = instruction.args[spec.maxArity()];
        context_.error(extra.location.known() ? extra.location : instruction.location,
                       about(instruction, static_cast<int>(spec.maxArity())),
                       "unexpected " + inQuotes(extra.text) + ": " + std::string(spec.name) +
                           (spec.maxArity() == 0 ? " takes no parameters"
                                                 : " takes " + countText(spec.maxArity(), "parameter") + " (" +
                                                       parameterList(spec) + ")"));
        return false;
    }
    if (count < spec.minArity()) {
        const std::string needed = spec.minArity() == spec.maxArity()
                                       ? countText(spec.minArity(), "parameter")
                                       : std::to_string(spec.minArity()) + " to " + std::to_string(spec.maxArity()) +
                                             " parameters";
        context_.error(instruction.location, about(instruction),
                       std::string(spec.name) + " needs " + needed + " (" + parameterList(spec) + "); found " +
                           std::to_string(count));
        return false;
    }
    return true;
}

void PlanChecker::argument(const Instruction& instruction, const ParamSpec& param, const Argument& arg, bool indexed)
{
    const auto where = arg.location.known() ? arg.location : instruction.location;
    argument_ = static_cast<int>(&arg - instruction.args.data());
    switch (param.kind) {
    case ParamKind::Value:
        if (!parseNumber(arg.text).ok())
            context_.error(where, about(instruction, argument_),
                           instruction.name + " needs a number for " + std::string(param.name) + ", found " +
                               inQuotes(arg.text));
        return;
    case ParamKind::Hand:
        if (arg.text != leftHandName && arg.text != rightHandName)
            context_.error(where, about(instruction, argument_),
                           inQuotes(arg.text) + " is not a hand; " + instruction.name + " takes " +
                               std::string(leftHandName) + " or " + std::string(rightHandName));
        return;
    case ParamKind::Text:
        return;
    case ParamKind::PositionList: {
        std::string_view list = arg.text;
        std::size_t start = 0;
        while (start <= list.size()) {
            const auto comma = std::min(list.find(',', start), list.size());
            const auto name = list.substr(start, comma - start);
            const SourceLocation at{where.line,
                                    where.column + static_cast<std::uint32_t>(codePointCount(list.substr(0, start)))};
            if (name.empty())
                context_.error(at, about(instruction, argument_),
                               "the position list " + inQuotes(list) + " of " + instruction.name +
                                   " has an empty name");
            else
                reference(instruction, FeatureKind::Position, name, at, indexed);
            start = comma + 1;
        }
        return;
    }
    default:
        reference(instruction, *namedFeature(param.kind), arg.text, where, indexed);
        return;
    }
}

void PlanChecker::reference(const Instruction& instruction, FeatureKind kind, std::string_view name,
                            SourceLocation where, bool indexed)
{
    if (context_.use(kind, name, indexed))
        return;
    std::string message = instruction.name + " names no " + std::string(toString(kind)) + " " + inQuotes(name);
    if (kind == FeatureKind::Variable && parseNumber(name).ok())
        message += " (its parameters are variable names; use a variable that holds " + std::string(name) + ")";
    context_.error(where, about(instruction, argument_), message);
}

// An instruction with an error still names features: they are not unused, only misused.
// Without a catalog entry to say what kind each name is, a name counts for every kind.
void PlanChecker::markUsed(const Instruction& instruction, const InstructionSpec* likely)
{
    for (std::size_t i = 0; i < instruction.args.size(); ++i) {
        const auto& text = instruction.args[i].text;
        if (likely && i < likely->params.size()) {
            if (const auto kind = namedFeature(likely->params[i].kind)) {
                std::string_view list = text;
                for (std::size_t start = 0; start <= list.size();) {
                    const auto comma = likely->params[i].kind == ParamKind::PositionList
                                           ? std::min(list.find(',', start), list.size())
                                           : list.size();
                    context_.use(*kind, list.substr(start, comma - start), false);
                    start = comma + 1;
                }
            }
            continue;
        }
        for (int kind = 0; kind < featureKindCount; ++kind)
            context_.use(static_cast<FeatureKind>(kind), text, false);
    }
}

// If, ElseIf, Else and EndIf must nest like the blocks of a program: the errors of instruction
// `at`, reported after its other errors.
void PlanChecker::blocks(std::uint32_t at)
{
    using Problem = PlanBlocks::Problem;
    for (; nextBlockError_ < blockErrors_.size(); ++nextBlockError_) {
        const auto& error = blockErrors_[nextBlockError_];
        if (error.problem == Problem::IfWithoutEndIf || error.instruction != at)
            return;
        const auto& instruction = behavior_.plan[at];
        // A message that cites the If of the block the instruction stands in.
        const auto opened = [&](std::string text) {
            const auto& opener = behavior_.plan[error.opener];
            Message message(std::move(text));
            message.cite(about(opener), lineText(opener.location));
            return message;
        };
        switch (error.problem) {
        case Problem::ElseIfWithoutIf:
            context_.error(instruction.location, about(instruction), "ElseIf without an If before it");
            break;
        case Problem::ElseIfAfterElse:
            context_.error(instruction.location, about(instruction), opened("ElseIf after the Else of the If on "));
            break;
        case Problem::ElseWithoutIf:
            context_.error(instruction.location, about(instruction), "Else without an If before it");
            break;
        case Problem::SecondElse:
            context_.error(instruction.location, about(instruction), opened("a second Else for the If on "));
            break;
        case Problem::EndIfWithoutIf:
            context_.error(instruction.location, about(instruction), "EndIf without an If before it");
            break;
        case Problem::IfWithoutEndIf: break;
        }
    }
}

// The Ifs still open at the end of the plan, outermost first.
void PlanChecker::unclosedBlocks()
{
    for (const auto& error : blockErrors_) {
        if (error.problem != PlanBlocks::Problem::IfWithoutEndIf)
            continue;
        const auto& opener = behavior_.plan[error.instruction];
        context_.error(opener.location, about(opener),
                       "this If has no EndIf before the end of behavior " + inQuotes(behavior_.name));
    }
}

}  // namespace

void checkPlans(Context& context)
{
    const auto count = context.object.behaviors.size();
    context.planStart.reserve(count + 1);
    context.types.reserve(count);
    for (std::size_t b = 0; b < count && !context.stopped(); ++b) {
        context.planStart.push_back(context.specs.size());
        PlanChecker(context, b).check();
    }
    context.planStart.push_back(context.specs.size());
}

}  // namespace somod::validation
