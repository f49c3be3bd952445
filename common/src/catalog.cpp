#include "somod/common/catalog.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

namespace somod {
namespace {

struct RawEntry {
    Op op;
    std::string_view name;
    InstructionGroup group;
    std::string_view params;
    bool user;
    bool isLong;
    bool indexed;
    std::string_view help;
};

constexpr RawEntry rawEntries[] = {
#define SOMOD_INSTRUCTION(name, group, params, user, isLong, indexed, help) \
    {Op::name, #name, InstructionGroup::group, params, user, isLong, indexed, help},
#include "somod/common/instructions.def"
#undef SOMOD_INSTRUCTION
};

// Each parameter kind once, in the enum's order: its word in instructions.def, its name for
// people, and the kind of feature it names.
struct KindEntry {
    ParamKind kind;
    std::string_view word;
    std::string_view name;
    std::optional<FeatureKind> names;
};

constexpr KindEntry kindEntries[] = {
    {ParamKind::Variable, "variable", "variable", FeatureKind::Variable},
    {ParamKind::Value, "value", "number", std::nullopt},
    {ParamKind::Position, "position", "position", FeatureKind::Position},
    {ParamKind::PositionList, "positions", "position list", FeatureKind::Position},
    {ParamKind::Gesture, "gesture", "gesture", FeatureKind::Gesture},
    {ParamKind::Hand, "hand", "hand", std::nullopt},
    {ParamKind::Part, "part", "part", FeatureKind::Part},
    {ParamKind::Command, "command", "command", FeatureKind::Command},
    {ParamKind::Behavior, "behavior", "behavior", FeatureKind::Behavior},
    {ParamKind::Text, "text", "text", std::nullopt},
};

constexpr bool inEnumOrder()
{
    for (std::size_t i = 0; i < std::size(kindEntries); ++i)
        if (static_cast<std::size_t>(kindEntries[i].kind) != i)
            return false;
    return std::size(kindEntries) == static_cast<std::size_t>(ParamKind::Text) + 1;
}
static_assert(inEnumOrder(), "kindEntries must list every ParamKind in the enum's order");

const KindEntry& entry(ParamKind kind)
{
    return kindEntries[static_cast<std::size_t>(kind)];
}

ParamKind parseKind(std::string_view word)
{
    for (const auto& known : kindEntries)
        if (known.word == word)
            return known.kind;
    throw std::logic_error("instructions.def: unknown parameter kind " + std::string(word));
}

std::vector<ParamSpec> parseParams(std::string_view text)
{
    std::vector<ParamSpec> params;
    while (!text.empty()) {
        const auto space = text.find(' ');
        std::string_view item = text.substr(0, space);
        text = space == std::string_view::npos ? std::string_view{} : text.substr(space + 1);
        ParamSpec param;
        while (!item.empty() && (item.back() == '?' || item.back() == '!')) {
            (item.back() == '?' ? param.optional : param.returnValue) = true;
            item.remove_suffix(1);
        }
        const auto colon = item.find(':');
        param.name = item.substr(0, colon);
        param.kind = parseKind(item.substr(colon + 1));
        params.push_back(param);
    }
    return params;
}

bool equalIgnoringCase(std::string_view a, std::string_view b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

}  // namespace

std::string_view toString(ParamKind kind)
{
    return entry(kind).name;
}

std::optional<FeatureKind> namedFeature(ParamKind kind)
{
    return entry(kind).names;
}

std::string_view toString(InstructionGroup group)
{
    switch (group) {
    case InstructionGroup::User: return "User";
    case InstructionGroup::Variables: return "Variables";
    case InstructionGroup::Object: return "Object";
    case InstructionGroup::Flow: return "Flow";
    case InstructionGroup::BehaviorType: return "Behavior type";
    case InstructionGroup::Extension: return "Extensions";
    }
    return "?";
}

std::size_t InstructionSpec::minArity() const
{
    return static_cast<std::size_t>(
        std::count_if(params.begin(), params.end(), [](const ParamSpec& p) { return !p.optional; }));
}

bool InstructionSpec::lastTakesRestOfLine() const
{
    return !params.empty() &&
           (params.back().kind == ParamKind::Text || params.back().kind == ParamKind::PositionList);
}

const Catalog& Catalog::instance()
{
    static const Catalog catalog;
    return catalog;
}

Catalog::Catalog()
{
    specs_.reserve(std::size(rawEntries));
    for (const auto& raw : rawEntries)
        specs_.push_back({raw.op, raw.name, raw.group, parseParams(raw.params), raw.user, raw.isLong,
                          raw.indexed, raw.help});
    for (std::size_t i = 0; i < specs_.size(); ++i)
    {
        const auto length = specs_[i].name.size();
        if (byLength_.size() <= length)
            byLength_.resize(length + 1);
        byLength_[length].push_back(i);
    }
}

const InstructionSpec* Catalog::find(std::string_view name) const
{
    if (name.size() >= byLength_.size())
        return nullptr;
    for (const auto index : byLength_[name.size()])
        if (specs_[index].name == name)
            return &specs_[index];
    return nullptr;
}

const InstructionSpec* Catalog::findIgnoringCase(std::string_view name) const
{
    const auto it = std::find_if(specs_.begin(), specs_.end(),
                                 [name](const InstructionSpec& spec) { return equalIgnoringCase(spec.name, name); });
    return it == specs_.end() ? nullptr : &*it;
}

}  // namespace somod
