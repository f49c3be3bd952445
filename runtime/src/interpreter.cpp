// The plan interpreter: each thread runs its local instructions without interruption up to
// and including the start of its next long instruction (thesis 5.3, SPEC.md sections 4, 5).
#include <algorithm>
#include <cmath>
#include <limits>

#include "somod/common/numbers.h"
#include "somod/runtime/scene.h"

namespace somod::runtime {
namespace {

// The catalog, looked up once (Catalog::instance() is out of line).
const Catalog& catalog()
{
    static const Catalog& instance = Catalog::instance();
    return instance;
}

}  // namespace

std::uint32_t Scene::resolve(Thread& thread, std::uint32_t operandIndex, bool indexed)
{
    const auto& definition = instances_[thread.instance].definition();
    const Operand& operand = definition.operand(operandIndex);
    if (!indexed || !thread.indexPending)
        return operand.index;
    const auto k = integerValue(thread.index);
    if (!k || *k <= 1)
        return operand.index;
    for (const auto& [variant, index] : definition.variants(operand))
        if (variant == *k)
            return index;
    return operand.index;
}

double& Scene::variable(Thread& thread, std::uint32_t operand, bool indexed)
{
    return instances_[thread.instance].variables[resolve(thread, operand, indexed)];
}

std::string_view Scene::resolvedName(const Instance& instance, FeatureKind kind, std::uint32_t index) const
{
    const auto& model = instance.definition().model();
    switch (kind) {
    case FeatureKind::Position:
        return model.positions[instance.definition().positionSlots(index).front()].name;
    case FeatureKind::Command: return instance.definition().commandName(index);
    case FeatureKind::Variable: return model.variables[index].name;
    case FeatureKind::Behavior: return model.behaviors[index].name;
    case FeatureKind::Gesture: return model.gestures[index].name;
    case FeatureKind::Part: return model.parts[index].name;
    default: return {};
    }
}

void Scene::trace(const Thread& thread, const CompiledInstruction& instruction)
{
    const auto& instance = instances_[thread.instance];
    const auto& definition = instance.definition();
    const auto& spec = catalog().spec(instruction.op);
    TraceRecord record;
    record.frame = frame_;
    record.thread = thread.id;
    record.object = instance.name();
    record.actor = thread.user != none ? &users_[thread.user]->name() : nullptr;
    record.behavior = definition.behaviors()[thread.stack.back().behavior].name;
    record.instruction = spec.name;
    record.line = instruction.line;
    record.request = thread.request;
    record.instance = thread.instance;
    record.behaviorIndex = thread.stack.back().behavior;
    record.instructionIndex = thread.stack.back().pc;
    for (std::uint8_t i = 0; i < instruction.argc; ++i)
        record.args.push_back(definition.operand(instruction.args[i]).text);
    options_.trace->write(record);
}

void Scene::event(const Thread& thread, std::string_view name, std::string_view command)
{
    if (!options_.trace)
        return;
    const auto& instance = instances_[thread.instance];
    TraceRecord record;
    record.frame = frame_;
    record.thread = thread.id;
    record.object = instance.name();
    record.actor = thread.user != none ? &users_[thread.user]->name() : nullptr;
    record.behavior = instance.definition().behaviors()[thread.stack.empty() ? thread.root : thread.stack.back().behavior].name;
    record.event = name;
    record.command = command;
    record.request = thread.request;
    record.instance = thread.instance;
    if (!thread.stack.empty()) {
        record.behaviorIndex = thread.stack.back().behavior;
        record.instructionIndex = thread.stack.back().pc;
    }
    if (name == "request_start")
        record.interaction = record.behavior;
    options_.trace->write(record);
}

void Scene::fail(Thread& thread, std::string reason)
{
    thread.finished = true;
    thread.outcome = RequestStatus::Failed;
    thread.reason = std::move(reason);
    if (thread.request == none)
        notes_.push_back(instances_[thread.instance].name() + ": object control behavior '" +
                         std::string(instances_[thread.instance].definition().behaviors()[thread.root].name) +
                         "' failed: " + thread.reason);
}

// Leaves the current behavior: at its end, or because a CheckVar failed.
void Scene::returnFromBehavior(Thread& thread, bool checkFailed)
{
    const bool tail = thread.stack.back().tail;
    thread.stack.pop_back();
    if (!thread.stack.empty()) {
        ++thread.stack.back().pc;  // past the DoBh
        return;
    }
    thread.finished = true;
    // A CheckVar that ends the behavior the request asked for stops it; one in a behavior
    // reached by a last-instruction DoBh only ends what would have ended anyway.
    thread.outcome = checkFailed && !tail ? RequestStatus::Stopped : RequestStatus::Done;
}

bool Scene::waitOver(Thread& thread)
{
    const auto& instance = instances_[thread.instance];
    switch (thread.wait) {
    case Wait::None: return true;
    case Wait::User: return !users_[thread.user]->busy();
    case Wait::Command:
        if (!instance.commandDone(thread.waitA))
            return false;
        instances_[thread.instance].releaseCommand(thread.waitA);
        return true;
    case Wait::Variables: return valuesEqual(instance.variables[thread.waitA], instance.variables[thread.waitB]);
    case Wait::Pause: return frame_ > static_cast<std::int64_t>(thread.waitA);
    case Wait::UserProperty: return allUsersHave(thread.instance, thread.waitText);
    }
    return true;
}

// Whether every user interacting with the instance now has the property.
bool Scene::allUsersHave(std::uint32_t instance, std::string_view property) const
{
    for (const auto& active : active_) {
        const Thread& other = threads_[active.place];
        if (other.instance == instance && other.user != none && !other.finished &&
            users_[other.user]->countProperty(property) == 0)
            return false;
    }
    return true;
}

void Scene::run(Thread& thread)
{
    if (thread.finished)
        return;
    if (thread.wait != Wait::None) {
        if (!waitOver(thread))
            return;
        thread.wait = Wait::None;
        ++thread.stack.back().pc;  // the long instruction is done
    }
    std::size_t budget = options_.localInstructionBudget;
    const auto behaviors = instances_[thread.instance].definition().behaviors();
    while (!thread.finished) {
        auto& frame = thread.stack.back();
        const auto& plan = behaviors[frame.behavior].plan;
        if (frame.pc >= plan.size()) {
            returnFromBehavior(thread, false);
            continue;
        }
        if (budget-- == 0) {
            fail(thread, "behavior '" + std::string(behaviors[frame.behavior].name) +
                             "' ran " + std::to_string(options_.localInstructionBudget) +
                             " instructions in one frame without a long one; it was stopped (an endless DoBh "
                             "recursion?)");
            return;
        }
        const auto& instruction = plan[frame.pc];
        if (options_.trace)
            trace(thread, instruction);
        if (!execute(thread, instruction))
            return;
    }
}

// Runs `instruction`, moving the program counter on. A long instruction starts and leaves
// the counter on itself until it is over; then execute returns false.
bool Scene::execute(Thread& thread, const CompiledInstruction& ins)
{
    auto& instance = instances_[thread.instance];
    const auto& definition = instance.definition();
    const auto& spec = catalog().spec(ins.op);
    // UseIndex applies to the next indexed instruction, and only to it.
    const bool indexed = spec.indexed && thread.indexPending;
    const auto done = [&] {
        if (spec.indexed)
            thread.indexPending = false;
        ++thread.stack.back().pc;
        return true;
    };
    const auto wait = [&](Wait kind, std::uint32_t a = 0, std::uint32_t b = 0) {
        if (spec.indexed)
            thread.indexPending = false;
        if (kind == Wait::Command)
            commandEnded_[thread.place] = 0;
        thread.wait = kind;
        thread.waitA = a;
        thread.waitB = b;
        return false;
    };
    SmartObjUser* user = thread.user != none ? users_[thread.user].get() : nullptr;
    const auto text = [&](std::uint8_t arg) { return definition.operand(ins.args[arg]).text; };

    switch (ins.op) {
    case Op::UserAddProp:
        if (user)
            user->addProperty(text(0));
        return done();
    case Op::UserDelProp:
        if (user)
            user->removeProperty(text(0));
        return done();
    case Op::UserNumProp:
        variable(thread, ins.args[0], false) = user ? static_cast<double>(user->countProperty(text(1))) : 0;
        return done();
    case Op::UserGoTo: {
        const auto group = resolve(thread, ins.args[0], indexed);
        if (!user)
            return done();
        // Among the slots of the name, the one with the fewest users now (the first on a tie).
        const auto slots = definition.positionSlots(group);
        std::uint32_t slot = slots.front();
        for (const auto candidate : slots)
            if (instance.slotUsers[candidate] < instance.slotUsers[slot])
                slot = candidate;
        if (thread.slot != none)
            --instance.slotUsers[thread.slot];
        ++instance.slotUsers[slot];
        thread.slot = slot;
        const auto& position = instance.positions[slot];
        const Vector direction = instance.frame().linear() * toVector(position.direction);
        const bool turn = direction.norm() > 1e-9;
        user->goTo({instance.frame() * toVector(position.point), yawOf(direction, user->yaw()), turn}, *this);
        return user->busy() ? wait(Wait::User) : done();
    }
    case Op::UserGetClosest: {
        const Operand& list = definition.operand(ins.args[2]);
        std::uint32_t best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        const auto items = definition.list(list);
        for (std::uint32_t i = 0; i < items.size(); ++i) {
            const auto group = resolve(thread, items[i], indexed);
            const auto& point = instance.positions[definition.positionSlots(group).front()].point;
            const double distance = user ? (instance.frame() * toVector(point) - user->position()).norm() : 0;
            if (distance < bestDistance) {
                bestDistance = distance;
                best = i;
            }
        }
        const auto chosen = resolve(thread, items[best], indexed);
        const auto& value = instance.positions[definition.positionSlots(chosen).front()];
        for (const auto slot : definition.positionSlots(resolve(thread, ins.args[0], false))) {
            instance.positions[slot].point = value.point;
            instance.positions[slot].direction = value.direction;
        }
        variable(thread, ins.args[1], false) = best + 1.0;
        return done();
    }
    case Op::UserDoGest: {
        const auto gesture = resolve(thread, ins.args[0], indexed);
        if (!user)
            return done();
        const auto& g = definition.model().gestures[gesture];
        Hand hand = g.modeledFor;
        if (ins.argc > 1)
            hand = text(1) == leftHandName ? Hand::Left : Hand::Right;
        user->doGesture({thread.instance, gesture, hand}, *this);
        return user->busy() ? wait(Wait::User) : done();
    }
    case Op::UserAttachTo: {
        const auto part = resolve(thread, ins.args[0], indexed);
        if (user)
            user->attachTo({thread.instance, part}, *this);
        return done();
    }
    case Op::UserDetach:
        if (user)
            user->detach();
        return done();
    case Op::WaitVar: {
        const auto a = resolve(thread, ins.args[0], indexed);
        const auto b = resolve(thread, ins.args[1], indexed);
        if (valuesEqual(instance.variables[a], instance.variables[b]))
            return done();
        return wait(Wait::Variables, a, b);
    }
    case Op::DoCmd: {
        const auto group = resolve(thread, ins.args[0], indexed);
        takenOver_.clear();
        const auto handle = instance.startCommand(group, thread.id, thread.place, takenOver_);
        for (const auto ended : takenOver_)
            if (const auto place = instance.commandTag(ended); place != none)
                commandEnded_[place] = 1;
        if (instance.animating() && !isAnimating_[thread.instance]) {
            isAnimating_[thread.instance] = 1;
            startedAnimating_.push_back(thread.instance);
        }
        if (instance.commandDone(handle)) {
            instance.releaseCommand(handle);
            event(thread, "command_end", definition.commandName(group));
            return done();
        }
        return wait(Wait::Command, handle);
    }
    case Op::SetPos: {
        const auto to = resolve(thread, ins.args[0], indexed);
        const auto from = resolve(thread, ins.args[1], indexed);
        const auto value = instance.positions[definition.positionSlots(from).front()];
        for (const auto slot : definition.positionSlots(to)) {
            instance.positions[slot].point = value.point;
            instance.positions[slot].direction = value.direction;
        }
        return done();
    }
    case Op::SetVar: {
        const double value = variable(thread, ins.args[1], indexed);
        variable(thread, ins.args[0], indexed) = value;
        return done();
    }
    case Op::InitVar:
        variable(thread, ins.args[0], false) = definition.operand(ins.args[1]).value;
        return done();
    case Op::CheckVar: {
        const double a = variable(thread, ins.args[0], indexed);
        const double b = variable(thread, ins.args[1], indexed);
        if (spec.indexed)
            thread.indexPending = false;
        if (valuesEqual(a, b)) {
            ++thread.stack.back().pc;
            return true;
        }
        if (thread.stack.size() == 1 && !thread.stack.back().tail)
            thread.reason = "CheckVar " + std::string(text(0)) + " " + std::string(text(1)) + " failed (" +
                            std::string(text(0)) + " is " + formatShortestNumber(a) + ", " + std::string(text(1)) +
                            " is " + formatShortestNumber(b) + ")";
        returnFromBehavior(thread, true);
        return true;
    }
    case Op::AddVar: {
        const double value = variable(thread, ins.args[1], indexed);
        variable(thread, ins.args[0], indexed) += value;
        return done();
    }
    case Op::IncVar:
        variable(thread, ins.args[0], false) += definition.operand(ins.args[1]).value;
        return done();
    case Op::WaitUserProp:
        if (allUsersHave(thread.instance, text(0)))
            return done();
        thread.waitText = text(0);
        return wait(Wait::UserProperty);
    case Op::Private:
    case Op::ObjectControl:
    case Op::VrClue:
    case Op::EndIf: return done();
    case Op::UseIndex:
        thread.index = variable(thread, ins.args[0], false);
        thread.indexPending = true;
        ++thread.stack.back().pc;
        return true;
    case Op::DoBh: {
        const auto callee = resolve(thread, ins.args[0], indexed);
        thread.indexPending = false;
        auto& frame = thread.stack.back();
        const auto& plan = definition.behaviors()[frame.behavior].plan;
        if (frame.pc + 1 == plan.size()) {
            // The caller has nothing left to do: the callee takes its place, so that a
            // behavior that calls itself last loops without growing the stack.
            frame = {callee, 0, true};
            return true;
        }
        if (thread.stack.size() >= options_.callDepthLimit) {
            fail(thread, "behaviors call each other more than " + std::to_string(options_.callDepthLimit) +
                             " deep (DoBh " + std::string(definition.behaviors()[callee].name) + ")");
            return false;
        }
        thread.stack.push_back({callee, 0, false});
        return true;
    }
    case Op::If:
    case Op::ElseIf: {
        if (ins.op == Op::ElseIf) {
            // Reached by running the branch before it: the block is over.
            thread.indexPending = indexed ? false : thread.indexPending;
            thread.stack.back().pc = ins.endIf + 1;
            return true;
        }
        const auto& plan = definition.behaviors()[thread.stack.back().behavior].plan;
        bool taken = valuesEqual(variable(thread, ins.args[0], indexed), variable(thread, ins.args[1], indexed));
        thread.indexPending = false;
        auto at = thread.stack.back().pc;
        // Try the branches in turn until one holds or the block ends.
        while (!taken) {
            at = plan[at].nextBranch;
            const auto& branch = plan[at];
            if (branch.op == Op::EndIf || branch.op == Op::Else)
                break;
            taken = valuesEqual(instance.variables[resolve(thread, branch.args[0], false)],
                                instance.variables[resolve(thread, branch.args[1], false)]);
        }
        thread.stack.back().pc = at + 1;
        return true;
    }
    case Op::Else:
        // Reached by running the branch before it.
        thread.stack.back().pc = ins.endIf + 1;
        return true;
    case Op::Pause: return wait(Wait::Pause, static_cast<std::uint32_t>(frame_));
    case Op::PythonFunc:
        if (options_.trustPython && options_.python) {
            if (auto error = options_.python(thread.instance, text(0))) {
                fail(thread, std::move(*error));
                return false;
            }
        } else {
            notes_.push_back(instance.name() + ": PythonFunc '" + std::string(text(0)) + "' skipped: " +
                             (options_.trustPython ? "no Python interpreter is available"
                                                   : "the file is not trusted"));
            event(thread, "python_skipped");
        }
        return done();
    }
    return done();
}

}  // namespace somod::runtime
