#include <algorithm>
#include <deque>
#include <unordered_map>
#include <vector>

#include "context.h"
#include "somod/common/catalog.h"

namespace somod::validation {
namespace {

// One DoBh of a plan. `yielded` says whether a long instruction, or a call that may run
// one, can come before it in its behavior.
struct Call {
    std::uint32_t caller;
    std::uint32_t callee;
    const Instruction* site;
    bool yielded;
};

// The behaviors whose names are `base`_<digits>: what DoBh base may call under UseIndex.
std::unordered_map<std::string_view, std::vector<std::uint32_t>> indexedVariants(const SmartObject& object)
{
    std::unordered_map<std::string_view, std::vector<std::uint32_t>> variants;
    for (std::uint32_t i = 0; i < object.behaviors.size(); ++i) {
        const std::string_view name = object.behaviors[i].name;
        const auto underscore = name.rfind('_');
        if (underscore == std::string_view::npos || underscore + 1 == name.size())
            continue;
        const auto digits = name.substr(underscore + 1);
        if (std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            variants[name.substr(0, underscore)].push_back(i);
    }
    return variants;
}

class CallGraph {
public:
    explicit CallGraph(Context& context);

    void checkLoopsWithinOneFrame();
    void checkUsersOfObjectControl();

private:
    void collect();
    // Behaviors reachable backwards from `seeds` along calls: those that may reach one of them.
    std::vector<bool> callersOf(const std::vector<bool>& seeds) const;
    std::string cycleText(const std::vector<bool>& inComponent, std::uint32_t start) const;

    Context& context_;
    const std::vector<Behavior>& behaviors_;
    std::vector<Call> calls_;
    std::vector<std::vector<std::uint32_t>> callsBy_;      // indices into calls_, by caller
    std::vector<std::vector<std::uint32_t>> callersBy_;    // callers, by callee
    std::vector<bool> hasLong_;
    std::vector<const Instruction*> userInstruction_;      // first user instruction, by behavior
};

CallGraph::CallGraph(Context& context)
    : context_(context), behaviors_(context.object.behaviors), callsBy_(behaviors_.size()),
      callersBy_(behaviors_.size()), hasLong_(behaviors_.size(), false), userInstruction_(behaviors_.size(), nullptr)
{
    collect();
}

void CallGraph::collect()
{
    const auto variants = indexedVariants(context_.object);
    for (std::uint32_t b = 0; b < behaviors_.size(); ++b) {
        bool pendingIndex = false;
        bool longSoFar = false;
        const auto& plan = behaviors_[b].plan;
        for (std::size_t i = 0; i < plan.size(); ++i) {
            const auto& instruction = plan[i];
            const InstructionSpec* spec = context_.spec(b, i);
            if (!spec)
                continue;
            const bool indexed = spec->indexed && pendingIndex;
            if (spec->op == Op::UseIndex)
                pendingIndex = true;
            else if (spec->indexed)
                pendingIndex = false;
            if (spec->isLong) {
                hasLong_[b] = true;
                longSoFar = true;
            }
            if (spec->user && !userInstruction_[b])
                userInstruction_[b] = &instruction;
            if (spec->op != Op::DoBh || instruction.args.size() != 1)
                continue;
            const auto call = [&](std::uint32_t callee) {
                callsBy_[b].push_back(static_cast<std::uint32_t>(calls_.size()));
                callersBy_[callee].push_back(b);
                calls_.push_back({b, callee, &instruction, longSoFar});
            };
            for (const auto callee : context_.names.findAll(FeatureKind::Behavior, instruction.args[0].text))
                call(callee);
            if (indexed)
                if (const auto it = variants.find(instruction.args[0].text); it != variants.end())
                    for (const auto callee : it->second)
                        call(callee);
        }
    }
    // A call is yielded when a long instruction, or a call that may run one, comes before it.
    const auto mayYield = callersOf(hasLong_);
    for (std::uint32_t b = 0; b < behaviors_.size(); ++b) {
        bool yieldingCallSeen = false;
        const Instruction* previousSite = nullptr;
        bool previousSiteYields = false;
        for (const auto index : callsBy_[b]) {
            auto& call = calls_[index];
            if (call.site != previousSite) {
                yieldingCallSeen = yieldingCallSeen || previousSiteYields;
                previousSite = call.site;
                previousSiteYields = false;
            }
            call.yielded = call.yielded || yieldingCallSeen;
            previousSiteYields = previousSiteYields || mayYield[call.callee];
        }
    }
}

std::vector<bool> CallGraph::callersOf(const std::vector<bool>& seeds) const
{
    std::vector<bool> reached = seeds;
    std::deque<std::uint32_t> queue;
    for (std::uint32_t b = 0; b < seeds.size(); ++b)
        if (seeds[b])
            queue.push_back(b);
    while (!queue.empty()) {
        const auto b = queue.front();
        queue.pop_front();
        for (const auto caller : callersBy_[b])
            if (!reached[caller]) {
                reached[caller] = true;
                queue.push_back(caller);
            }
    }
    return reached;
}

// Calls with no long instruction before them that form a cycle would run forever within one
// frame (SPEC 4, thesis 5.3). Strongly connected components of those calls, found with an
// iterative Tarjan so that deep call chains cannot exhaust the stack.
void CallGraph::checkLoopsWithinOneFrame()
{
    const auto n = static_cast<std::uint32_t>(behaviors_.size());
    std::vector<std::vector<std::uint32_t>> edges(n);
    for (const auto& call : calls_)
        if (!call.yielded)
            edges[call.caller].push_back(call.callee);

    constexpr std::uint32_t unvisited = UINT32_MAX;
    std::vector<std::uint32_t> index(n, unvisited), low(n, 0);
    std::vector<bool> onStack(n, false);
    std::vector<bool> inComponent(n, false);
    std::vector<std::uint32_t> stack;
    std::uint32_t counter = 0;
    struct Frame {
        std::uint32_t node;
        std::size_t next;
    };
    std::vector<Frame> frames;
    for (std::uint32_t root = 0; root < n; ++root) {
        if (index[root] != unvisited || edges[root].empty())
            continue;
        frames.push_back({root, 0});
        index[root] = low[root] = counter++;
        stack.push_back(root);
        onStack[root] = true;
        while (!frames.empty()) {
            auto& frame = frames.back();
            const auto v = frame.node;
            if (frame.next < edges[v].size()) {
                const auto w = edges[v][frame.next++];
                if (index[w] == unvisited) {
                    index[w] = low[w] = counter++;
                    stack.push_back(w);
                    onStack[w] = true;
                    frames.push_back({w, 0});
                } else if (onStack[w]) {
                    low[v] = std::min(low[v], index[w]);
                }
                continue;
            }
            if (low[v] == index[v]) {
                std::vector<std::uint32_t> component;
                std::uint32_t w = 0;
                do {
                    w = stack.back();
                    stack.pop_back();
                    onStack[w] = false;
                    component.push_back(w);
                } while (w != v);
                const bool selfLoop =
                    std::find(edges[v].begin(), edges[v].end(), v) != edges[v].end();
                if ((component.size() > 1 || selfLoop) && !context_.stopped()) {
                    const auto start = *std::min_element(component.begin(), component.end());
                    for (const auto member : component)
                        inComponent[member] = true;
                    const Instruction* site = nullptr;
                    for (const auto c : callsBy_[start])
                        if (!calls_[c].yielded && inComponent[calls_[c].callee]) {
                            site = calls_[c].site;
                            break;
                        }
                    const auto& name = behaviors_[start].name;
                    context_.error(site ? site->location : behaviors_[start].location,
                                   site ? context_.subject(start, *site) : subject(FeatureKind::Behavior, start),
                                   component.size() == 1
                                       ? "behavior " + inQuotes(name) +
                                             " calls itself with no long instruction before the call: it would "
                                             "loop forever within one frame"
                                       : "behaviors " + cycleText(inComponent, start) +
                                             " call each other with no long instruction between the calls: they "
                                             "would loop forever within one frame");
                    for (const auto member : component)
                        inComponent[member] = false;
                }
            }
            frames.pop_back();
            if (!frames.empty())
                low[frames.back().node] = std::min(low[frames.back().node], low[v]);
        }
    }
}

// A path around the cycle from `start`, found breadth-first inside the component.
std::string CallGraph::cycleText(const std::vector<bool>& inComponent, std::uint32_t start) const
{
    std::unordered_map<std::uint32_t, std::uint32_t> parent;
    std::deque<std::uint32_t> queue{start};
    std::uint32_t last = start;
    bool closed = false;
    while (!queue.empty() && !closed) {
        const auto b = queue.front();
        queue.pop_front();
        for (const auto c : callsBy_[b]) {
            const auto callee = calls_[c].callee;
            if (calls_[c].yielded || !inComponent[callee])
                continue;
            if (callee == start) {
                last = b;
                closed = true;
                break;
            }
            if (parent.try_emplace(callee, b).second)
                queue.push_back(callee);
        }
    }
    std::vector<std::uint32_t> path;
    for (auto b = last; b != start; b = parent[b])
        path.push_back(b);
    path.push_back(start);
    std::reverse(path.begin(), path.end());
    std::string text;
    constexpr std::size_t shown = 8;
    for (std::size_t i = 0; i < path.size() && i < shown; ++i)
        text += inQuotes(behaviors_[path[i]].name) + " -> ";
    if (path.size() > shown)
        text += "... (" + std::to_string(path.size() - shown) + " more) -> ";
    return text + inQuotes(behaviors_[start].name);
}

// Object control behaviors run without a user, so nothing they call may use one.
void CallGraph::checkUsersOfObjectControl()
{
    std::vector<bool> direct(behaviors_.size());
    for (std::size_t b = 0; b < behaviors_.size(); ++b)
        direct[b] = userInstruction_[b] != nullptr;
    const auto reachesUser = callersOf(direct);
    for (std::uint32_t b = 0; b < behaviors_.size(); ++b) {
        if (context_.stopped())
            return;
        if (context_.types[b] != BehaviorType::ObjectControl)
            continue;
        for (const auto c : callsBy_[b]) {
            const auto& call = calls_[c];
            if (!reachesUser[call.callee])
                continue;
            // Follow calls down to the user instruction, to name it.
            auto at = call.callee;
            std::vector<bool> seen(behaviors_.size(), false);
            while (!userInstruction_[at] && !seen[at]) {
                seen[at] = true;
                for (const auto next : callsBy_[at])
                    if (reachesUser[calls_[next].callee]) {
                        at = calls_[next].callee;
                        break;
                    }
            }
            const auto* user = userInstruction_[at];
            Message message("object control behavior " + inQuotes(behaviors_[b].name) + " calls " +
                            inQuotes(behaviors_[call.callee].name) + ", which " +
                            (at == call.callee ? "uses "
                                               : "leads to " + inQuotes(behaviors_[at].name) + ", which uses "));
            if (user) {
                message += user->name + " (";
                message.cite(context_.subject(at, *user), lineText(user->location)) += ")";
            } else {
                message += "a user instruction";
            }
            message += ": object control behaviors run without a user";
            context_.error(call.site->location, context_.subject(b, *call.site), std::move(message));
            break;
        }
    }
}

}  // namespace

void checkCalls(Context& context)
{
    CallGraph graph(context);
    graph.checkLoopsWithinOneFrame();
    if (!context.stopped())
        graph.checkUsersOfObjectControl();
}

}  // namespace somod::validation
