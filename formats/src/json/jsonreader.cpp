#include "jsonreader.h"

#include <cmath>
#include <iterator>
#include <string>

#include "somod/formats/jsondocument.h"
#include "jsonkeys.h"
#include "jsonplan.h"
#include "jsonrecord.h"
#include "jsontext.h"
#include "somod/common/names.h"
#include "somod/common/numbers.h"

namespace somod::json {
namespace {

constexpr int readableVersion = 1;

// Maps the Document of a somod file onto the model, one top-level member at a time.
class Reader {
public:
    Reader(const Document& document, DiagnosticSink& sink) : document_(document), values_(document, sink), sink_(sink) {}

    std::optional<SmartObject> read();

private:
    bool header();
    void member(NodeId id);
    void unknownMember(NodeId id);

    // Calls `each` with a Record for each element of the array `id` that is an object, named
    // "KIND 'name'" or "KIND N" in diagnostics.
    template <typename Each>
    void records(NodeId id, std::string_view kind, Each&& each);

    void description(NodeId id);
    void part(const Record& record);
    void action(Record& record);
    void command(const Record& record);
    void position(const Record& record);
    void gesture(const Record& record);
    void variable(const Record& record);
    void behavior(const Record& record);
    void stateMachine(const Record& record);
    void unknownSection(const Record& record);

    const Node& node(NodeId id) const { return document_[id]; }

    const Document& document_;
    ValueReader values_;
    DiagnosticSink& sink_;
    SmartObject object_;
    std::vector<UnknownSection> unknownMembers_;
};

std::optional<SmartObject> Reader::read()
{
    const auto root = document_.root;
    if (node(root).kind != NodeKind::Object) {
        values_.error(root, "the file holds " + describe(document_, root) +
                                 ", not an object; a somod JSON file holds one object: {\"format\": \"somod\", "
                                 "\"version\": 1, ...}");
        return std::nullopt;
    }
    if (!header())
        return std::nullopt;
    for (auto child = node(root).first; child != noNode && !sink_.full(); child = node(child).next)
        member(child);
    // The .so sections first and then the JSON members, as the writer puts them.
    for (auto& unknown : unknownMembers_)
        object_.unknownSections.push_back(std::move(unknown));
    if (sink_.hasErrors())
        return std::nullopt;
    return std::move(object_);
}

// "format" and "version" come first: a file of another kind or of a newer version is not
// read further, since its other members may mean something else.
bool Reader::header()
{
    const auto root = document_.root;
    const auto format = document_.member(root, "format");
    if (format == noNode) {
        values_.error(root, "this is not a somod file: it has no \"format\": \"somod\"");
        return false;
    }
    std::string tag;
    if (!values_.text(format, tag, "'format'"))
        return false;
    if (tag != keys::formatTag) {
        values_.error(format, "this is not a somod file: its format is " + quoted(tag) + ", not 'somod'");
        return false;
    }
    const auto version = document_.member(root, "version");
    if (version == noNode) {
        values_.error(root, "the file has no 'version'; a somod file says \"version\": 1");
        return false;
    }
    if (!values_.isA(version, NodeKind::Number, "'version'", "a whole number"))
        return false;
    const auto parsed = parseNumber(document_.text(node(version)));
    if (!parsed.ok() || std::nearbyint(parsed.value) != parsed.value) {
        values_.error(version, "'version' must be a whole number, found " + describe(document_, version));
        return false;
    }
    const double number = parsed.value;
    if (number > readableVersion) {
        values_.error(version, "made by a newer somod (format version " + formatShortestNumber(number) +
                                   "); this one reads version " + std::to_string(readableVersion));
        return false;
    }
    if (number < readableVersion) {
        values_.error(version, "there is no format version " + formatShortestNumber(number) +
                                   "; this somod reads version " + std::to_string(readableVersion));
        return false;
    }
    return true;
}

void Reader::member(NodeId id)
{
    const auto key = document_.key(node(id));
    if (key == "format" || key == "version")
        return;
    if (key == "description")
        return description(id);
    if (key == "parts")
        return records(id, toString(FeatureKind::Part), [&](Record& r) { part(r); });
    if (key == "actions")
        return records(id, toString(FeatureKind::Action), [&](Record& r) { action(r); });
    if (key == "commands")
        return records(id, toString(FeatureKind::Command), [&](Record& r) { command(r); });
    if (key == "positions")
        return records(id, toString(FeatureKind::Position), [&](Record& r) { position(r); });
    if (key == "gestures")
        return records(id, toString(FeatureKind::Gesture), [&](Record& r) { gesture(r); });
    if (key == "variables")
        return records(id, toString(FeatureKind::Variable), [&](Record& r) { variable(r); });
    if (key == "behaviors")
        return records(id, toString(FeatureKind::Behavior), [&](Record& r) { behavior(r); });
    if (key == "state_machines")
        return records(id, toString(FeatureKind::StateMachine), [&](Record& r) { stateMachine(r); });
    if (key == "unknown_sections")
        return records(id, "unknown section", [&](Record& r) { unknownSection(r); });
    unknownMember(id);
}

// A member of a newer version: kept as compact JSON so that writing the object keeps it.
void Reader::unknownMember(NodeId id)
{
    UnknownSection section;
    section.format = "json";
    section.name = document_.key(node(id));
    section.location = node(id).keyLocation;
    appendCompact(document_, id, section.text);
    std::string message = "unknown member " + quoted(section.name) + " is kept as it is, but somod does not use it";
    const std::vector<std::string_view> known(std::begin(keys::topLevel), std::end(keys::topLevel));
    if (const auto close = closestName(section.name, known); !close.empty())
        message += "; did you mean " + std::string(close) + "?";
    sink_.warning(section.location, message);
    unknownMembers_.push_back(std::move(section));
}

template <typename Each>
void Reader::records(NodeId id, std::string_view kind, Each&& each)
{
    const auto key = document_.key(node(id));
    if (!values_.isA(id, NodeKind::Array, quoted(key), "an array"))
        return;
    std::size_t index = 0;
    for (auto child = node(id).first; child != noNode && !sink_.full(); child = node(child).next, ++index) {
        if (!values_.isA(child, NodeKind::Object, std::string(kind) + " " + std::to_string(index + 1), "an object"))
            continue;
        const std::span<const std::string_view> noKeys;
        Record record(values_, child, noKeys);
        record.identify(kind, index);
        each(record);
    }
}

void Reader::description(NodeId id)
{
    if (!values_.isA(id, NodeKind::Object, "'description'", "an object"))
        return;
    auto& description = object_.description;
    Record record(values_, id, keys::description);
    record.identifyAs("the description");
    record.checkKeys();
    record.text("name", description.name, &description.nameLocation, false);
    record.text("intent", description.intent, &description.intentLocation, false);
    const auto texts = record.get("texts");
    if (texts == noNode || !values_.isA(texts, NodeKind::Array, "the texts of the description", "an array"))
        return;
    std::size_t index = 0;
    for (auto child = node(texts).first; child != noNode; child = node(child).next, ++index) {
        const auto what = "description text " + std::to_string(index + 1);
        if (!values_.isA(child, NodeKind::Object, what, "an object"))
            continue;
        Record entry(values_, child, keys::descriptionText);
        entry.identifyAs(what);
        DescriptionText text;
        bool ok = entry.checkKeys();
        ok = entry.require(keys::required::descriptionText) && ok;
        ok = entry.text("type", text.type) && ok;
        ok = entry.text("text", text.text, &text.location) && ok;
        if (ok)
            description.texts.push_back(std::move(text));
    }
}

void Reader::part(const Record& record)
{
    Part part;
    bool ok = record.checkKeys(keys::part);
    ok = record.require(keys::required::part) && ok;
    ok = record.text("name", part.name, &part.location) && ok;
    ok = record.text("file", part.file, &part.fileLocation) && ok;
    ok = record.text("parent", part.parent, &part.parentLocation, false) && ok;
    ok = record.matrix("matrix", part.matrix, &part.matrixLocation, false) && ok;
    if (record.has("mass")) {
        double mass = 0;
        ok = record.number("mass", mass) && ok;
        part.mass = mass;
    }
    if (record.has("center_of_mass")) {
        Vec3 center{};
        ok = record.vec3("center_of_mass", center) && ok;
        part.centerOfMass = center;
    }
    if (ok)
        object_.parts.push_back(std::move(part));
}

void Reader::action(Record& record)
{
    Action action;
    std::string type;
    bool ok = record.require(keys::required::action);
    ok = record.text("name", action.name, &action.location) && ok;
    if (!record.text("type", type)) {
        record.checkKeys(keys::action);  // the keys of either type may follow
        return;
    }
    // The keys that belong to the type are named with it: "unknown key 'angle' in matrix action 'a'".
    const auto typed = [&](std::span<const std::string_view> keys, std::span<const std::string_view> required) {
        const auto plain = record.what();
        record.identifyAs(type + " " + plain);
        const bool keysOk = record.checkKeys(keys);
        record.identifyAs(plain);
        return record.require(required) && keysOk;
    };
    if (type == "matrix") {
        action.type = ActionType::Matrix;
        ok = typed(keys::matrixAction, keys::required::matrixAction) && ok;
        ok = record.matrix("matrix", action.matrix, &action.dataLocation) && ok;
    } else if (type == "rotation") {
        action.type = ActionType::Rotation;
        ok = typed(keys::rotationAction, keys::required::rotationAction) && ok;
        ok = record.vec3("center", action.center, &action.dataLocation) && ok;
        ok = record.vec3("axis", action.axis) && ok;
        ok = record.number("angle", action.angle) && ok;
    } else {
        values_.error(record.get("type"), "the type of " + record.what() + " must be \"matrix\" or \"rotation\", found " +
                                              quoted(type));
        return;
    }
    if (ok)
        object_.actions.push_back(std::move(action));
}

void Reader::command(const Record& record)
{
    CommandLine command;
    bool ok = record.checkKeys(keys::command);
    ok = record.require(keys::required::command) && ok;
    ok = record.text("name", command.name, &command.location) && ok;
    ok = record.text("action", command.action, &command.actionLocation) && ok;
    ok = record.text("part", command.part, &command.partLocation) && ok;
    ok = record.number("ini", command.ini) && ok;
    ok = record.number("end", command.end) && ok;
    ok = record.number("inc", command.inc, &command.incLocation) && ok;
    if (ok)
        object_.commands.push_back(std::move(command));
}

void Reader::position(const Record& record)
{
    Position position;
    bool ok = record.checkKeys(keys::position);
    ok = record.require(keys::required::position) && ok;
    ok = record.text("name", position.name, &position.location) && ok;
    ok = record.vec3("point", position.point) && ok;
    ok = record.vec3("direction", position.direction) && ok;
    if (ok)
        object_.positions.push_back(std::move(position));
}

void Reader::gesture(const Record& record)
{
    Gesture gesture;
    bool ok = record.checkKeys(keys::gesture);
    ok = record.require(keys::required::gesture) && ok;
    ok = record.text("name", gesture.name, &gesture.location) && ok;
    ok = record.text("hand_shape", gesture.handShape, &gesture.handShapeLocation) && ok;
    ok = record.text("algorithm", gesture.algorithm, &gesture.algorithmLocation) && ok;
    ok = record.text("part", gesture.part, &gesture.partLocation, false) && ok;
    ok = record.flag("follow", gesture.follow) && ok;
    ok = record.flag("take", gesture.take) && ok;
    ok = record.flag("put", gesture.put) && ok;
    ok = record.number("parameter", gesture.parameter) && ok;
    ok = record.matrix("hand_matrix", gesture.handMatrix) && ok;
    std::string hand;
    SourceLocation handLocation;
    if (record.text("modeled_for", hand, &handLocation)) {
        if (hand == toString(Hand::Left) || hand == toString(Hand::Right)) {
            gesture.modeledFor = hand == toString(Hand::Left) ? Hand::Left : Hand::Right;
        } else {
            values_.error(record.get("modeled_for"), "the modeled_for of " + record.what() +
                                                         " must be \"left\" or \"right\", found " + quoted(hand));
            ok = false;
        }
    } else {
        ok = false;
    }
    if (ok)
        object_.gestures.push_back(std::move(gesture));
}

void Reader::variable(const Record& record)
{
    Variable variable;
    bool ok = record.checkKeys(keys::variable);
    ok = record.require(keys::required::variable) && ok;
    ok = record.text("name", variable.name, &variable.location) && ok;
    ok = record.number("value", variable.value) && ok;
    if (ok)
        object_.variables.push_back(std::move(variable));
}

void Reader::behavior(const Record& record)
{
    Behavior behavior;
    bool ok = record.checkKeys(keys::behavior);
    ok = record.require(keys::required::behavior) && ok;
    ok = record.text("name", behavior.name, &behavior.location) && ok;
    const auto plan = record.get("plan");
    if (plan != noNode) {
        if (!values_.isA(plan, NodeKind::Array, "the plan of " + record.what(), "an array"))
            return;
        std::size_t index = 0;
        for (auto child = node(plan).first; child != noNode && !sink_.full(); child = node(child).next, ++index) {
            Instruction instruction;
            if (readInstruction(values_, child, index, record.what(), instruction))
                behavior.plan.push_back(std::move(instruction));
            else
                ok = false;
        }
    }
    if (ok)
        object_.behaviors.push_back(std::move(behavior));
}

void Reader::stateMachine(const Record& record)
{
    StateMachine machine;
    bool ok = record.checkKeys(keys::stateMachine);
    ok = record.require(keys::required::stateMachine) && ok;
    ok = record.text("name", machine.name, &machine.location) && ok;
    ok = record.text("initial", machine.initialState, nullptr, false) && ok;
    const std::string owner = " of " + record.what();
    if (const auto states = record.get("states"); states != noNode) {
        if (values_.isA(states, NodeKind::Array, "the states" + owner, "an array")) {
            std::size_t index = 0;
            for (auto child = node(states).first; child != noNode; child = node(child).next, ++index) {
                if (!values_.isA(child, NodeKind::Object, "state " + std::to_string(index + 1) + owner, "an object")) {
                    ok = false;
                    continue;
                }
                Record entry(values_, child, keys::state);
                entry.identify("state", index, owner);
                State state;
                bool stateOk = entry.checkKeys();
                stateOk = entry.require(keys::required::state) && stateOk;
                stateOk = entry.text("name", state.name, &state.location) && stateOk;
                stateOk = entry.number("x", state.x) && stateOk;
                stateOk = entry.number("y", state.y) && stateOk;
                stateOk = entry.text("entry", state.entryBehavior, nullptr, false) && stateOk;
                if (stateOk)
                    machine.states.push_back(std::move(state));
                ok = stateOk && ok;
            }
        } else {
            ok = false;
        }
    }
    if (const auto transitions = record.get("transitions"); transitions != noNode) {
        if (values_.isA(transitions, NodeKind::Array, "the transitions" + owner, "an array")) {
            std::size_t index = 0;
            for (auto child = node(transitions).first; child != noNode; child = node(child).next, ++index) {
                const auto what = "transition " + std::to_string(index + 1) + owner;
                if (!values_.isA(child, NodeKind::Object, what, "an object")) {
                    ok = false;
                    continue;
                }
                Record entry(values_, child, keys::transition);
                entry.identifyAs(what);
                Transition transition;
                bool transitionOk = entry.checkKeys();
                transitionOk = entry.require(keys::required::transition) && transitionOk;
                transitionOk = entry.text("from", transition.from, &transition.location) && transitionOk;
                transitionOk = entry.text("to", transition.to) && transitionOk;
                transitionOk = entry.text("interaction", transition.interaction) && transitionOk;
                if (transitionOk)
                    machine.transitions.push_back(std::move(transition));
                ok = transitionOk && ok;
            }
        } else {
            ok = false;
        }
    }
    if (ok)
        object_.stateMachines.push_back(std::move(machine));
}

void Reader::unknownSection(const Record& record)
{
    UnknownSection section;
    section.format = "so";
    bool ok = record.checkKeys(keys::unknownSection);
    ok = record.require(keys::required::unknownSection) && ok;
    ok = record.text("name", section.name, &section.location) && ok;
    ok = record.text("text", section.text) && ok;
    if (ok)
        object_.unknownSections.push_back(std::move(section));
}

}  // namespace

std::optional<SmartObject> read(std::string_view bytes, DiagnosticSink& sink)
{
    Document document;
    if (!parse(bytes, document, sink))
        return std::nullopt;
    return Reader(document, sink).read();
}

}  // namespace somod::json
