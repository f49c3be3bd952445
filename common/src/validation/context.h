#pragma once

#include <array>
#include <string>
#include <string_view>
#include <unordered_set>

#include "somod/common/catalog.h"
#include "somod/common/diagnostic.h"
#include "somod/common/nametable.h"
#include "somod/common/smartobject.h"
#include "somod/common/validator.h"

namespace somod::validation {

inline std::string inQuotes(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

// A message for the sink; one that cites another element also says which element that is,
// and where the text cites it ("on line 12"), so that the modeler can name it there instead.
struct Message {
    // Implicit: any text is a message that cites nothing.
    Message(std::string words) : text(std::move(words)) {}
    Message(const char* words) : text(words) {}

    Message& operator+=(std::string_view more)
    {
        text += more;
        return *this;
    }
    // Appends `phrase`, the text that cites `element`.
    Message& cite(Subject element, std::string_view phrase)
    {
        related = element;
        citation = {text.size(), phrase.size()};
        text += phrase;
        return *this;
    }

    std::string text;
    Subject related;
    Citation citation;
};

inline std::string lineText(SourceLocation where)
{
    return "line " + std::to_string(where.line);
}

inline Subject subject(FeatureKind kind, std::size_t index)
{
    return {kind, static_cast<int>(index)};
}

// What the checks share: the object, its names, where diagnostics go, and which names the
// plans use (for the warnings about unused features).
struct Context {
    Context(const SmartObject& o, DiagnosticSink& s, const ValidationOptions& opts);

    const SmartObject& object;
    const NameTable names;
    DiagnosticSink& sink;
    const ValidationOptions& options;

    // The catalog entry of each instruction (null when it has none), looked up once by
    // checkPlans: specs[planStart[b] + i] is for instruction i of behavior b.
    std::vector<const InstructionSpec*> specs;
    std::vector<std::size_t> planStart;
    // Each behavior's type, found in the same pass (behaviorType() would read every plan again).
    std::vector<BehaviorType> types;
    const InstructionSpec* spec(std::size_t behavior, std::size_t instruction) const
    {
        return specs[planStart[behavior] + instruction];
    }

    // Which features something refers to, by kind and index; and the names used under
    // UseIndex, whose name_<n> variants count as used too.
    std::array<std::vector<char>, featureKindCount> used;
    std::array<std::unordered_set<std::string_view>, featureKindCount> usedIndexed;

    // Every diagnostic of the validator says what it is about.
    void error(SourceLocation where, const Subject& about, Message message)
    {
        add(Severity::Error, where, about, std::move(message));
    }
    void warning(SourceLocation where, const Subject& about, Message message)
    {
        add(Severity::Warning, where, about, std::move(message));
    }
    void add(Severity severity, SourceLocation where, const Subject& about, Message message)
    {
        sink.add({severity, sink.file(), where, std::move(message.text), about, message.related, message.citation});
    }
    // Instruction `instruction` of behavior `behavior`'s plan (and one of its arguments).
    Subject subject(std::size_t behavior, const Instruction& instruction, int argument = -1) const
    {
        const auto& plan = object.behaviors[behavior].plan;
        return {FeatureKind::Behavior, static_cast<int>(behavior), static_cast<int>(&instruction - plan.data()),
                argument};
    }
    // Marks the features of `kind` named `name` as used; returns whether there is one.
    bool use(FeatureKind kind, std::string_view name, bool indexed)
    {
        const auto k = static_cast<std::size_t>(kind);
        if (indexed)
            usedIndexed[k].insert(name);
        const auto found = names.findAll(kind, name);
        for (const auto index : found)
            used[k][index] = 1;
        return !found.empty();
    }
    bool stopped() const { return sink.full(); }
};

void checkNames(Context& context);
void checkParts(Context& context);
void checkActions(Context& context);
void checkCommands(Context& context);
void checkGestures(Context& context);
void checkPlans(Context& context);  // before the checks that use specs and types
void checkStateMachines(Context& context);
void checkCalls(Context& context);
void checkUnused(Context& context);

}  // namespace somod::validation
