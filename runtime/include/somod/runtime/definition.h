#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/catalog.h"
#include "somod/common/diagnostic.h"
#include "somod/common/nametable.h"
#include "somod/common/smartobject.h"
#include "somod/runtime/transform.h"

namespace somod::runtime {

inline constexpr std::uint32_t none = UINT32_MAX;

// A resolved parameter of a compiled instruction. `index` is a feature index (parts,
// actions, gestures, variables, behaviors), or for positions and commands the index of the
// name's group (several slots, several lines). Under UseIndex the name becomes name_<k>
// where that exists: `variants` lists those (k, index) pairs.
struct Operand {
    std::uint32_t index = none;
    std::uint32_t variantsBegin = 0;
    std::uint32_t variantsCount = 0;
    double value = 0;            // for numbers
    std::uint32_t listBegin = 0; // for position lists: operands in `Definition::lists`
    std::uint32_t listCount = 0;
    std::string_view text;       // as written, for text parameters and the trace
};

// One instruction of a plan, with its references resolved once at load.
struct CompiledInstruction {
    Op op = Op::Pause;
    std::uint8_t argc = 0;
    std::uint32_t line = 0;
    std::uint32_t args[3] = {none, none, none};  // into Definition::operands
    // If and ElseIf: the next branch (ElseIf, Else or EndIf) to try when the condition
    // fails. If, ElseIf and Else: the EndIf that closes the block.
    std::uint32_t nextBranch = none;
    std::uint32_t endIf = none;
};

struct CompiledBehavior {
    std::string_view name;
    BehaviorType type = BehaviorType::UserSelectable;
    std::vector<CompiledInstruction> plan;
};

// One line of a command, resolved: which (part, action) pair it moves and how.
struct CompiledCommandLine {
    std::uint32_t pair = 0;  // into Definition::pairs
    double ini = 0;
    double end = 1;
    double inc = 0.05;
};

// A (part, action) pair that some command moves; each instance keeps its parameter.
struct PartAction {
    std::uint32_t part = 0;
    std::uint32_t action = 0;
};

// A smart object compiled for the runtime: loaded once, shared by every instance placed
// in a scene. Immutable after construction.
class Definition {
public:
    // Compiles a valid object; returns null and the validator's diagnostics otherwise.
    static std::shared_ptr<const Definition> compile(SmartObject object, const std::string& fileName,
                                                     std::vector<Diagnostic>& diagnostics);
    // Reads a smart object file and compiles it: `diagnostics` gets the reader's diagnostics and
    // the validator's errors (its warnings are the modeler's business). Null when the file cannot
    // be read (then `readable`, when given, is false) or the object is not valid.
    static std::shared_ptr<const Definition> load(const std::filesystem::path& file,
                                                  std::vector<Diagnostic>& diagnostics, bool* readable = nullptr);

    const SmartObject& model() const { return model_; }
    const NameTable& names() const { return names_; }
    const std::string& fileName() const { return fileName_; }

    std::span<const CompiledBehavior> behaviors() const { return behaviors_; }
    std::span<const std::uint32_t> objectControl() const { return objectControl_; }
    std::optional<std::uint32_t> behavior(std::string_view name) const;
    // somod::availability() of a behavior with these variable values, decided from what was
    // worked out at load where no UseIndex comes into it.
    bool available(std::uint32_t behavior, std::span<const double> values) const;

    const Operand& operand(std::uint32_t index) const { return operands_[index]; }
    std::span<const std::pair<std::uint32_t, std::uint32_t>> variants(const Operand& operand) const;
    std::span<const std::uint32_t> list(const Operand& operand) const;

    // Position names and their slots (indices into model().positions).
    std::span<const std::uint32_t> positionSlots(std::uint32_t positionGroup) const
    {
        return positionGroups_[positionGroup];
    }
    std::size_t positionGroupCount() const { return positionGroups_.size(); }
    // Command names and their lines.
    std::span<const CompiledCommandLine> command(std::uint32_t group) const { return commandGroups_[group]; }
    std::string_view commandName(std::uint32_t group) const { return commandNames_[group]; }

    std::span<const PartAction> pairs() const { return pairs_; }
    // For each part, its pairs in the order of the object's actions (the order actions apply).
    std::span<const std::uint32_t> pairsOfPart(std::uint32_t part) const { return partPairs_[part]; }
    // Parts ordered so that every parent comes before its children.
    std::span<const std::uint32_t> partOrder() const { return partOrder_; }
    std::span<const std::int32_t> parents() const { return parents_; }
    // Each action's movement, and each part's positioning matrix and its inverse, worked out
    // once for every instance.
    const ActionMotion& motion(std::uint32_t action) const { return motions_[action]; }
    const Affine& rest(std::uint32_t part) const { return rest_[part]; }
    const Affine& restInverse(std::uint32_t part) const { return restInverse_[part]; }

private:
    Definition(SmartObject object, std::string fileName);
    void compilePlans();
    void compileCommands();
    void compileParts();
    void compileAvailability();
    std::uint32_t addOperand(FeatureKind kind, ParamKind param, const Argument& arg, bool indexed);
    std::uint32_t resolve(FeatureKind kind, std::string_view name) const;

    SmartObject model_;
    NameTable names_;
    std::string fileName_;
    std::vector<CompiledBehavior> behaviors_;
    std::vector<std::uint32_t> objectControl_;
    std::vector<Operand> operands_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> variants_;
    std::vector<std::uint32_t> lists_;
    std::vector<std::vector<std::uint32_t>> positionGroups_;
    std::vector<std::uint32_t> positionGroupOf_;  // by position index
    std::vector<std::uint32_t> commandGroupOf_;   // by command line index
    std::vector<std::vector<CompiledCommandLine>> commandGroups_;
    std::vector<std::string_view> commandNames_;
    std::vector<PartAction> pairs_;
    std::vector<std::vector<std::uint32_t>> partPairs_;
    std::vector<std::uint32_t> partOrder_;
    std::vector<std::int32_t> parents_;
    std::vector<ActionMotion> motions_;  // by action
    std::vector<Affine> rest_;           // by part
    std::vector<Affine> restInverse_;
    // By behavior: never available, available when each of its pairs of variables (count
    // of equalPairs_ from begin; none: always) holds equal values, or ask somod::availability().
    struct Decision {
        enum class Kind : std::uint8_t { Never, Equal, Ask } kind = Kind::Ask;
        std::uint32_t begin = 0, count = 0;
    };
    std::vector<Decision> decisions_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> equalPairs_;
};

}  // namespace somod::runtime
