#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/featurekind.h"
#include "somod/common/matrix.h"
#include "somod/common/sourcelocation.h"

namespace somod {

// The smart object model: the eight interaction features of thesis table 4.1, the part
// hierarchy, state-machine graphs and the sections a reader did not understand. Plain data;
// references between features are names, resolved by NameTable. Units are millimetres,
// y is up, angles are radians.

// Free text about the object, by type (semantic properties, purpose, general information).
struct DescriptionText {
    std::string type;
    std::string text;
    SourceLocation location;
    friend bool operator==(const DescriptionText&, const DescriptionText&) = default;
};

// Feature 1: descriptions. `name` is the semantic name (legacy INFO), `intent` the design
// intent (legacy INTENT).
struct Description {
    std::string name;
    std::string intent;
    std::vector<DescriptionText> texts;
    SourceLocation nameLocation;
    SourceLocation intentLocation;
    friend bool operator==(const Description&, const Description&) = default;
};

// Feature 2: a part: geometry file, place in the hierarchy, positioning matrix, optional
// physical properties. The matrix is in object coordinates ("in relation to the object's
// skeleton root", thesis table 4.1), not relative to the parent: the hierarchy says whose
// motion the part follows (docs/semantics.md, Parts).
struct Part {
    std::string name;
    std::string file;  // relative to the object's folder
    std::optional<double> mass;
    std::optional<Vec3> centerOfMass;
    std::string parent;  // empty: a root part
    Matrix4 matrix;
    SourceLocation location;
    SourceLocation fileLocation;
    SourceLocation parentLocation;
    SourceLocation matrixLocation;
    friend bool operator==(const Part&, const Part&) = default;
};

enum class ActionType {
    Matrix,    // the transform reached at parameter 1
    Rotation,  // `angle` radians about `axis` through `center`, reached at parameter 1
};

// Feature 3: a movement, defined independently of any part.
struct Action {
    std::string name;
    ActionType type = ActionType::Matrix;
    Matrix4 matrix;     // for Matrix
    Vec3 center{};      // for Rotation
    Vec3 axis{0, 1, 0};
    double angle = 0;
    SourceLocation location;
    SourceLocation dataLocation;
    // Only the data of the action's type counts: the formats store nothing else.
    friend bool operator==(const Action& a, const Action& b)
    {
        if (a.name != b.name || a.type != b.type)
            return false;
        if (a.type == ActionType::Matrix)
            return a.matrix == b.matrix;
        return a.center == b.center && a.axis == b.axis && a.angle == b.angle;
    }
};

// Feature 4: one line of a command: an action applied to a part from `ini` to `end` by `inc`
// per frame. Several lines with one name form one command and run together.
struct CommandLine {
    std::string name;
    std::string action;
    std::string part;
    double ini = 0;
    double end = 1;
    double inc = 0.05;
    SourceLocation location;
    SourceLocation actionLocation;
    SourceLocation partLocation;
    SourceLocation incLocation;
    friend bool operator==(const CommandLine&, const CommandLine&) = default;
};

// Feature 5: a place and facing direction relative to the object's root. Several positions
// may share a name: they are slots for several users.
struct Position {
    std::string name;
    Vec3 point{};
    Vec3 direction{};
    SourceLocation location;
    friend bool operator==(const Position&, const Position&) = default;
};

enum class Hand { Left, Right };

// Feature 6: a gesture proposed to the user: hand shape and hand matrix, the action
// algorithm that performs it, the part it manipulates and what happens to that part.
struct Gesture {
    std::string name;
    std::string handShape;
    std::string algorithm;
    std::string part;  // empty: no part
    bool follow = false;
    bool take = false;
    bool put = false;
    double parameter = 0;
    Matrix4 handMatrix;
    Hand modeledFor = Hand::Left;  // the hand the shape was modeled for
    SourceLocation location;
    SourceLocation handShapeLocation;
    SourceLocation algorithmLocation;
    SourceLocation partLocation;
    friend bool operator==(const Gesture&, const Gesture&) = default;
};

// Feature 7: a state variable with its initial value.
struct Variable {
    std::string name;
    double value = 0;
    SourceLocation location;
    friend bool operator==(const Variable&, const Variable&) = default;
};

// One parameter of an instruction as written: a name, a number, a position list or text.
struct Argument {
    std::string text;
    SourceLocation location;
    friend bool operator==(const Argument&, const Argument&) = default;
};

// One instruction of a plan. `name` need not be in the catalog: the validator says so.
struct Instruction {
    std::string name;
    std::vector<Argument> args;
    SourceLocation location;
    friend bool operator==(const Instruction&, const Instruction&) = default;
};

enum class BehaviorType { UserSelectable, Private, ObjectControl };

// Feature 8: a named plan. Its type is given by the Private and ObjectControl instructions
// in the plan itself, as in somod.
struct Behavior {
    std::string name;
    std::vector<Instruction> plan;
    SourceLocation location;
    friend bool operator==(const Behavior&, const Behavior&) = default;
};

BehaviorType behaviorType(const Behavior& behavior);
std::string_view toString(BehaviorType type);

// A state of a state-machine graph, placed in the editor's canvas.
struct State {
    std::string name;
    std::string entryBehavior;  // empty: none
    double x = 0;
    double y = 0;
    SourceLocation location;
    friend bool operator==(const State&, const State&) = default;
};

// A transition taken when the user-selectable behavior `interaction` is performed.
struct Transition {
    std::string from;
    std::string to;
    std::string interaction;
    SourceLocation location;
    friend bool operator==(const Transition&, const Transition&) = default;
};

// A state-machine graph of the modeler (thesis 4.4.4); data only.
struct StateMachine {
    std::string name;
    std::string initialState;
    std::vector<State> states;
    std::vector<Transition> transitions;
    SourceLocation location;
    friend bool operator==(const StateMachine&, const StateMachine&) = default;
};

// A section a reader did not understand, kept verbatim so that writing it back loses nothing.
struct UnknownSection {
    std::string format;  // "so" or "json": the format the text is in
    std::string name;
    std::string text;
    SourceLocation location;
    friend bool operator==(const UnknownSection&, const UnknownSection&) = default;
};

struct SmartObject {
    Description description;
    std::vector<Part> parts;
    std::vector<Action> actions;
    std::vector<CommandLine> commands;
    std::vector<Position> positions;
    std::vector<Gesture> gestures;
    std::vector<Variable> variables;
    std::vector<Behavior> behaviors;
    std::vector<StateMachine> stateMachines;
    std::vector<UnknownSection> unknownSections;
    friend bool operator==(const SmartObject&, const SmartObject&) = default;
};

std::string_view toString(Hand hand);  // "left", "right"

}  // namespace somod
