#pragma once

// The natural-language shell of thesis 6.5 (docs/aglib.md, "Natural-language shell"): sentences
// turned into aglib calls over one AgWorld. "What can you do, Bob?" lists what Bob perceives and
// can do; "Bob, open the book." finds the interaction by the words of its name, of the parts it
// works on and of the object's description; "walk to the desk" and "look at the lamp" are the
// actor's own actions. A missing actor or object comes from the dialog's context: the last ones
// named or used.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "somod/runtime/agcall.h"

namespace somod::runtime {

class AgWorld;

// The answer to one sentence: the lines to print, and the calls that carry out its orders, in
// order, each run to its end (an interaction is followed by sowait, a walk by its wait).
struct AgReply {
    std::vector<std::string> lines;
    std::vector<AgCall> calls;
};

// A dialog with the actors of one world, keeping its context from one sentence to the next.
class AgDialog {
public:
    explicit AgDialog(AgWorld& world) : world_(world) {}

    // Reads the world (what actors perceive, what is available) and answers; the world is not
    // changed until the calls run. A blank line, or one that begins with #, gets no answer.
    AgReply say(std::string_view sentence);

    // Runs a reply's calls through AgWorld, as a program without Python does: the lines to print
    // after the answer (a refused call as "error: MESSAGE", the calls after it not run, then
    // outcome()).
    std::vector<std::string> carryOut(const AgReply& reply);
    // One line for each request from `firstRequest` on (Scene::requestCount() before the calls
    // ran) that ended other than done: "bob: open_book (desk) failed: REASON".
    std::vector<std::string> outcome(std::size_t firstRequest) const;

    int actor() const { return actor_; }    // the context's actor, -1 when none yet
    int object() const { return object_; }  // the context's smart object, -1 when none yet

private:
    struct Said;
    struct Target;
    AgReply whatCanYouDo(const Said& said);
    AgReply interact(const Said& said);
    AgReply walkOrLook(const Said& said, bool walk);
    // The actor to do it: named, else the context's, else the only one; -1 for the object
    // alone when there is no actor; -2 (with the line in `reply`) when it cannot be told.
    int performer(const Said& said, AgReply& reply) const;
    std::vector<int> perceived(int vh) const;
    std::string notUnderstood(const Said& said, const std::string& why, int vh) const;
    std::string unknown(const std::vector<std::string>& words) const;
    bool resolve(const Said& said, int vh, Target& target, AgReply& reply) const;

    AgWorld& world_;
    int actor_ = -1;
    int object_ = -1;
};

}  // namespace somod::runtime
