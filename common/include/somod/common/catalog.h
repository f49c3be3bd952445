#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "somod/common/featurekind.h"

namespace somod {

// What a parameter of a plan instruction names or holds.
enum class ParamKind { Variable, Value, Position, PositionList, Gesture, Hand, Part, Command, Behavior, Text };
std::string_view toString(ParamKind kind);  // "variable", "number", "position", ...
// The kind of feature a parameter of `kind` names (a position list: positions), if it names one.
std::optional<FeatureKind> namedFeature(ParamKind kind);

// Every instruction of appendix 10.1, in catalog order.
enum class Op : unsigned char {
#define SOMOD_INSTRUCTION(name, group, params, user, isLong, indexed, help) name,
#include "somod/common/instructions.def"
#undef SOMOD_INSTRUCTION
};

enum class InstructionGroup { User, Variables, Object, Flow, BehaviorType, Extension };
std::string_view toString(InstructionGroup group);

struct ParamSpec {
    std::string_view name;
    ParamKind kind = ParamKind::Text;
    bool optional = false;
    bool returnValue = false;  // left alone by UseIndex
};

// The catalog entry of one instruction.
struct InstructionSpec {
    Op op;
    std::string_view name;
    InstructionGroup group;
    std::vector<ParamSpec> params;
    bool user = false;     // an instruction for the object's user
    bool isLong = false;   // takes frames to complete (thesis 5.3)
    bool indexed = false;  // affected by UseIndex
    std::string_view help;

    std::size_t minArity() const;
    std::size_t maxArity() const { return params.size(); }
    // True when the last parameter takes the rest of the line (text and position lists).
    bool lastTakesRestOfLine() const;
};

// The instruction catalog: data read by the validator, the interpreter, the editor and the docs.
class Catalog {
public:
    static const Catalog& instance();

    std::span<const InstructionSpec> instructions() const { return specs_; }
    const InstructionSpec& spec(Op op) const { return specs_[static_cast<std::size_t>(op)]; }
    const InstructionSpec* find(std::string_view name) const;
    // The catalog name that differs from `name` only in letter case, if any.
    const InstructionSpec* findIgnoringCase(std::string_view name) const;

private:
    Catalog();
    std::vector<InstructionSpec> specs_;
    // Specs by name length: a plan instruction is found with a few short compares, no hashing.
    std::vector<std::vector<std::size_t>> byLength_;
};

inline const InstructionSpec* findInstruction(std::string_view name) { return Catalog::instance().find(name); }

// The hand names UserDoGest accepts.
inline constexpr std::string_view leftHandName = "LeftHand";
inline constexpr std::string_view rightHandName = "RightHand";

}  // namespace somod
