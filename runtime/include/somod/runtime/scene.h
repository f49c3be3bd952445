#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "somod/runtime/callstack.h"
#include "somod/runtime/definition.h"
#include "somod/runtime/instance.h"
#include "somod/runtime/trace.h"
#include "somod/runtime/user.h"
#include "somod/runtime/world.h"

namespace somod::runtime {

enum class RequestStatus {
    Waiting,      // asked for, not started yet (its user is busy with an earlier request)
    Running,
    Done,
    Unavailable,  // not available when it started
    Stopped,      // a CheckVar of its own behavior ended it
    Failed,       // an error; the reason says which
};
std::string_view toString(RequestStatus status);  // "running", "done", ... (Waiting is "running")

struct RequestState {
    RequestStatus status = RequestStatus::Waiting;
    std::string reason;
    std::optional<std::uint32_t> user;
    std::uint32_t instance = none;  // none for a walk
    std::uint32_t behavior = none;
    std::optional<Vector> walkTo;
    std::optional<double> walkYaw;  // radians: the direction to face at the end of a walk, if any
    std::int64_t started = -1;
    std::int64_t ended = -1;
    bool ended_() const { return status != RequestStatus::Waiting && status != RequestStatus::Running; }
};

// Runs a PythonFunc's text for the instance whose plan calls it: nothing when it ran, or why it
// failed (the Python exception, or the time budget it ran over).
using PythonHook = std::function<std::optional<std::string>(std::uint32_t instance, std::string_view call)>;

struct SceneOptions {
    double framesPerSecond = 25;
    // A thread that runs more local instructions than this in one frame is stopped: an
    // endless DoBh recursion or a plan that never reaches a long instruction.
    std::size_t localInstructionBudget = 10000;
    std::size_t callDepthLimit = 256;
    // A gesture of the hand whose reach ends farther than this from its target (mm) fails its
    // request: "gesture 'G' out of reach by N mm". (DirectUser's tolerance is as much.)
    double reachToleranceMm = 50;
    // PythonFunc runs only when the file is trusted and the application gives an
    // interpreter; otherwise it is skipped and reported. The interpreter is given the instance
    // whose plan calls and the call's text; an error it returns ("ZeroDivisionError: division
    // by zero") fails the request with that reason.
    bool trustPython = false;
    PythonHook python;
    TraceSink* trace = nullptr;
};

// A simulation (thesis chapter 6): smart object instances, their users, and the plan
// threads of the interactions asked for, stepped at a fixed rate. Deterministic: the same
// calls give the same frames.
class Scene final : public World {
public:
    explicit Scene(SceneOptions options = {});
    ~Scene() override;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Places an instance; its object control behaviors start at the next frame.
    std::uint32_t place(std::shared_ptr<const Definition> definition, std::string name, const Vector& position,
                        double yawDegrees);
    std::uint32_t addUser(std::unique_ptr<SmartObjUser> user);

    // Asks for an interaction (a user-selectable behavior) by a user, or by none for the
    // object alone. It starts at the next frame, once the user has finished its earlier
    // requests. Returns the request, or an error message when the behavior is not one to ask for.
    std::optional<std::uint32_t> request(std::uint32_t instance, std::string_view behavior,
                                         std::optional<std::uint32_t> user, std::string& error);
    // Asks a user to walk to a world position (like ACE's vhwalk), turning there to face
    // `yawDegrees` when given.
    std::uint32_t walk(std::uint32_t user, const Vector& target, std::optional<double> yawDegrees = std::nullopt);
    // Stops a user's walks: the one it is on ends where the user is now, those waiting are
    // dropped; each ends as stopped. Returns whether there was one (aglib's vhstop 'walk').
    bool stopWalk(std::uint32_t user);

    // Puts an instance or a user elsewhere at once (aglib's vosetpos). A user on a walk or in
    // an interaction goes on from there.
    void moveInstance(std::uint32_t instance, const Vector& position, double yawDegrees);
    void placeUser(std::uint32_t user, const Vector& position, double yawDegrees);
    // The request a user performs now (a walk or an interaction), or none.
    std::uint32_t runningRequest(std::uint32_t user) const { return userRequest_[user]; }

    // Runs one frame: start the object control behaviors and the requests due, run the plan
    // threads (runThreads, the scheduler), animate the objects, move the users, end the
    // finished threads.
    void step();
    std::int64_t frame() const { return frame_; }
    double secondsPerFrame() const { return 1.0 / options_.framesPerSecond; }
    // True when every request has ended and only object control threads are left.
    bool idle() const;

    const RequestState& requestState(std::uint32_t request) const { return requests_[request]; }
    std::size_t requestCount() const { return requests_.size(); }
    const Instance& instance(std::uint32_t index) const { return instances_[index]; }
    std::size_t instanceCount() const { return instances_.size(); }
    const SmartObjUser& user(std::uint32_t index) const { return *users_[index]; }
    SmartObjUser& user(std::uint32_t index) { return *users_[index]; }
    std::size_t userCount() const { return users_.size(); }
    std::size_t threadCount() const { return active_.size(); }
    // What the scene reports that is not an error of a request (a skipped PythonFunc).
    const std::vector<std::string>& notes() const { return notes_; }

    // Where each running plan thread is, in creation order (a viewer's panel, the preview's
    // monitor): the request it serves (none for object control), its instance, the behavior and
    // the instruction (an index into the model's plan) its innermost call is at, and what it
    // waits for there ("" when it is to run on); its user (none for object control or the object
    // alone), the position slot it last sent its user to (none), and the behavior it began with.
    struct ThreadState {
        std::uint32_t request = none;
        std::uint32_t instance = 0;
        std::uint32_t user = none;
        std::uint32_t slot = none;
        std::uint32_t root = 0;
        std::uint32_t behavior = 0;
        std::uint32_t instruction = 0;
        std::string_view waitingFor;
    };
    std::vector<ThreadState> threadStates() const;

    // The user-selectable behaviors available now (thesis 4.6), in file order.
    std::vector<std::string_view> interactions(std::uint32_t instance) const;

    // World
    Affine instanceFrame(std::uint32_t instance) const override;
    Affine partFrame(std::uint32_t instance, std::uint32_t part) const override;
    const Gesture& gesture(std::uint32_t instance, std::uint32_t gesture) const override;
    bool partMoving(std::uint32_t instance, std::uint32_t part) const override;
    Affine gestureTarget(const GestureTask& task) const override;
    void reachEnded(SmartObjUser& user, const GestureTask& task, const Affine& hand, double errorMm,
                    double errorDeg) override;
    void handMoved(const SmartObjUser& user, const Affine& hand) override;

private:
    enum class Wait : std::uint8_t { None, User, Command, Variables, UserProperty, Pause };
    // A plan thread (thesis 5.3): a program counter and a call stack, not an OS thread.
    // What a waiting thread checks every frame comes first, in one cache line; the call
    // stack's innermost frames follow, within the second (the scheduler asks for both).
    struct alignas(64) Thread {
        bool finished = false;
        Wait wait = Wait::None;
        bool indexPending = false;
        RequestStatus outcome = RequestStatus::Done;
        std::uint32_t user = none;
        std::uint32_t instance = 0;
        std::uint32_t waitA = 0, waitB = 0;  // what it waits for: variables, a command, a frame
        std::uint32_t id = 0;
        std::uint32_t request = none;  // none for object control
        std::uint32_t root = 0;        // the behavior it started with
        std::uint32_t slot = none;     // the position its user was last sent to on this object
        std::uint32_t place = 0;       // in threads_
        CallStack stack;
        std::string_view waitText;
        double index = 0;              // a pending UseIndex
        std::string reason;
    };

    // The phases of step(), in order.
    void restartObjectControl();
    void startRequests();
    void runThreads();
    void animateObjects();
    void moveUsers();
    void endFinishedThreads();
    Thread& startThread(std::uint32_t instance, std::uint32_t behavior, std::uint32_t user, std::uint32_t request);
    void run(Thread& thread);
    bool waitOver(Thread& thread);
    bool allUsersHave(std::uint32_t instance, std::string_view property) const;
    // Executes one instruction; returns false when the thread must stop for this frame.
    bool execute(Thread& thread, const CompiledInstruction& instruction);
    void endThread(Thread& thread);
    void fail(Thread& thread, std::string reason);
    void returnFromBehavior(Thread& thread, bool checkFailed);

    std::uint32_t resolve(Thread& thread, std::uint32_t operand, bool indexed);
    std::string_view resolvedName(const Instance& instance, FeatureKind kind, std::uint32_t index) const;
    double& variable(Thread& thread, std::uint32_t operand, bool indexed);
    void trace(const Thread& thread, const CompiledInstruction& instruction);
    void event(const Thread& thread, std::string_view name, std::string_view command = {});
    void traceGesture(const SmartObjUser& user, const GestureTask& task, std::string_view event, double errorMm = 0,
                      double errorDeg = 0);
    Thread* requestThread(const SmartObjUser& user);
    std::optional<std::uint32_t> gesturePart(const GestureTask& task) const;
    void refuseGesture(const SmartObjUser& user, std::string reason);

    SceneOptions options_;
    std::vector<Instance> instances_;
    std::vector<std::unique_ptr<SmartObjUser>> users_;
    std::vector<std::uint32_t> userRequest_;  // the running request of each user, or none
    std::vector<std::uint8_t> userWalks_;     // whether that request is a walk
    std::unordered_map<const SmartObjUser*, std::uint32_t> userIndex_;
    std::vector<RequestState> requests_;
    std::vector<std::uint32_t> waiting_;      // requests not started, in order
    // The threads live in a pool whose places are reused (with their stacks' memory).
    // `active_` lists the running ones in creation order with what each waited for when it
    // last stopped, so that the scheduler passes over one whose wait goes on without looking
    // at the thread: a user still busy (userBusy_, a copy of each user's flag), a command not
    // ended (commandEnded_, set by place when the command of the thread there ends), a Pause
    // in its frame. The other waits are checked on the thread itself.
    enum class Watch : std::uint8_t { Run, User, Command, Pause, Finished };
    struct Active {
        std::uint32_t place = 0;
        Watch watch = Watch::Run;
        std::uint32_t key = 0;  // the user, or the frame of the Pause
        std::uint32_t instance = 0;
    };
    void watch(Active& active, const Thread& thread);
    bool due(const Active& active) const;
    std::vector<Thread> threads_;
    std::vector<Active> active_;
    std::vector<std::uint32_t> freeThreads_;
    std::vector<std::uint8_t> userBusy_;      // by user
    std::vector<std::uint8_t> commandEnded_;  // by place
    // The instances with a command moving a part, in index order.
    std::vector<std::uint32_t> animating_;
    std::vector<std::uint32_t> startedAnimating_;  // those that joined in this frame
    std::vector<std::uint8_t> isAnimating_;    // by instance: in one of the two lists
    struct Restart {
        std::uint32_t instance, behavior;
        std::int64_t frame;
    };
    std::vector<Restart> restarts_;           // object control behaviors to start again
    std::vector<std::string> notes_;
    // The parts users hold: where each is in its hand's frame.
    struct Holding {
        std::uint32_t user, instance, part;
        Affine offset;
    };
    std::vector<Holding> holdings_;
    std::vector<std::uint32_t> ended_;         // scratch: commands that ended this frame
    std::vector<std::uint32_t> takenOver_;     // scratch: commands a DoCmd ended
    std::uint32_t nextThreadId_ = 1;
    std::int64_t frame_ = 0;
    const Thread* current_ = nullptr;          // the thread running now, for reachEnded
};

}  // namespace somod::runtime
