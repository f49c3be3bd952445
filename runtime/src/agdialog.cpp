// AgDialog: sentences into aglib calls (agdialog.h, docs/aglib.md "Natural-language shell").
// The words are compared in agwords.cpp; what is known of each object is in agknown.cpp.
#include "somod/runtime/agdialog.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <regex>

#include "agknown.h"
#include "agwords.h"
#include "somod/runtime/agworld.h"

namespace somod::runtime {

using agdialog::KnownInteraction;
using agdialog::KnownObject;
using agwords::Match;

// A sentence taken apart: the actor and the smart object it names (-1: none), and its other
// words without fillers.
struct AgDialog::Said {
    std::string text;  // as typed, without the spaces around it
    int actor = -1;
    int object = -1;
    std::vector<std::string> words;    // the rest, fillers too (the question needs them)
    std::vector<std::string> content;  // the rest without fillers
};

// What a walk or a look goes to: a smart object, one of its parts, or a place on the floor.
struct AgDialog::Target {
    int so = -1;
    std::optional<std::uint32_t> part;
    std::optional<std::pair<double, double>> place;  // x, z
    std::string said;                                // how the answer names it
};

namespace {

std::string joined(const std::vector<std::string>& items, std::string_view separator = ", ")
{
    std::string text;
    for (const auto& item : items)
        text += (text.empty() ? "" : std::string(separator)) + item;
    return text;
}

// A number as the answer writes it: 1200, -350.5.
std::string numberText(double v)
{
    char buffer[32];
    return {buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr};
}

Vector floorOf(const Vector& v)
{
    return {v.x(), 0, v.z()};
}

double roundedMm(double v)
{
    return std::round(v);
}

double roundedFacing(double v)
{
    const double r = std::round(v * 1000) / 1000;
    return r == 0 ? 0.0 : r;  // no -0.0
}

// The earliest of `ids` whose name's words appear in `words`, the longer name first where two
// begin at the same word; its words are taken out.
int takeName(const AgWorld& world, const std::vector<int>& ids, std::vector<std::string>& words)
{
    int found = -1;
    std::size_t at = std::string::npos, length = 0;
    for (const int id : ids) {
        const auto name = agwords::wordsOf(world.name(id));
        const auto where = agwords::find(words, name);
        if (where == std::string::npos)
            continue;
        if (found < 0 || where < at || (where == at && name.size() > length)) {
            found = id;
            at = where;
            length = name.size();
        }
    }
    if (found >= 0)
        words.erase(words.begin() + static_cast<std::ptrdiff_t>(at),
                    words.begin() + static_cast<std::ptrdiff_t>(at + length));
    return found;
}

bool has(const std::vector<std::string>& words, std::string_view word)
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

// How well an interaction of an object fits the words: each word must be one of the
// interaction's (or, not a number, one of the words that name the object), and one at least the
// interaction's. Better: more of the interaction's words said, more of them the same word, fewer
// of them left unsaid, available now.
struct Fit {
    int said = 0;
    int same = 0;
    int unsaid = 0;
    bool available = false;
    bool operator>(const Fit& o) const
    {
        if (said != o.said)
            return said > o.said;
        if (same != o.same)
            return same > o.same;
        if (unsaid != o.unsaid)
            return unsaid < o.unsaid;
        return available && !o.available;
    }
};

bool names(const KnownObject& object, const std::string& word)
{
    const auto matches = [&](const std::vector<std::string>& words) {
        return std::any_of(words.begin(), words.end(),
                           [&](const std::string& w) { return agwords::match(word, w) != Match::None; });
    };
    return !agwords::isNumber(word) && (matches(object.nameWords) || matches(object.described));
}

std::optional<Fit> fit(const std::vector<std::string>& content, const KnownObject& object,
                       const KnownInteraction& interaction)
{
    Fit f;
    f.available = interaction.available;
    for (const auto& word : content) {
        auto best = Match::None;
        for (const auto& w : interaction.words)
            best = std::max(best, agwords::match(word, w));
        if (best != Match::None) {
            ++f.said;
            f.same += best == Match::Same ? 1 : 0;
        } else if (!names(object, word)) {
            return std::nullopt;
        }
    }
    if (f.said == 0)
        return std::nullopt;
    for (const auto& w : interaction.words)
        if (std::none_of(content.begin(), content.end(),
                         [&](const std::string& word) { return agwords::match(word, w) != Match::None; }))
            ++f.unsaid;
    return f;
}

// Whether the words fit all of a part's words and how well (as Fit, without availability).
std::optional<Fit> fitPart(const std::vector<std::string>& words, const std::vector<std::string>& part)
{
    Fit f;
    for (const auto& word : words) {
        auto best = Match::None;
        for (const auto& w : part)
            best = std::max(best, agwords::match(word, w));
        if (best == Match::None)
            return std::nullopt;
        ++f.said;
        f.same += best == Match::Same ? 1 : 0;
    }
    f.unsaid = static_cast<int>(part.size()) - f.said;
    return f;
}

std::vector<std::string> availableOf(const KnownObject& object)
{
    std::vector<std::string> names;
    for (const auto& interaction : object.interactions)
        if (interaction.available)
            names.push_back(interaction.name);
    return names;
}

}  // namespace

AgReply AgDialog::say(std::string_view sentence)
{
    const auto first = sentence.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos || sentence[first] == '#')  // blank, or a comment
        return {};
    Said said;
    said.text = std::string(sentence.substr(first, sentence.find_last_not_of(" \t\r\n") - first + 1));
    said.words = agwords::wordsOf(said.text);
    std::vector<int> actors, objects;
    for (int vo = 0; vo < world_.objectCount(); ++vo)
        (world_.isActor(vo) ? actors : objects).push_back(vo);
    said.actor = takeName(world_, actors, said.words);
    said.object = takeName(world_, objects, said.words);
    for (const auto& word : said.words)
        if (!agwords::isFiller(word))
            said.content.push_back(word);
    if (has(said.words, "what") && has(said.words, "do"))
        return whatCanYouDo(said);
    if (!said.content.empty() && (said.content.front() == "walk" || said.content.front() == "go"))
        return walkOrLook(said, true);
    if (!said.content.empty() && said.content.front() == "look")
        return walkOrLook(said, false);
    return interact(said);
}

int AgDialog::performer(const Said& said, AgReply& reply) const
{
    if (said.actor >= 0)
        return said.actor;
    if (actor_ >= 0 && actor_ < world_.objectCount())
        return actor_;
    std::vector<std::string> actors;
    int only = -1;
    for (int vo = 0; vo < world_.objectCount(); ++vo)
        if (world_.isActor(vo)) {
            actors.push_back(world_.name(vo));
            only = vo;
        }
    if (actors.size() <= 1)
        return only;
    reply.lines.push_back("Who should do it? The actors are " + joined(actors) + ".");
    return -2;
}

// The smart objects an actor perceives, in id order; all of them for the object alone.
std::vector<int> AgDialog::perceived(int vh) const
{
    std::vector<int> seen;
    if (vh >= 0) {
        for (const int vo : world_.perceive(vh))
            if (world_.isSmartObject(vo))
                seen.push_back(vo);
        return seen;
    }
    for (int vo = 0; vo < world_.objectCount(); ++vo)
        if (world_.isSmartObject(vo))
            seen.push_back(vo);
    return seen;
}

AgReply AgDialog::whatCanYouDo(const Said& said)
{
    AgReply reply;
    for (const auto& word : said.content)
        if (word != "what" && word != "do" && word != "with") {
            reply.lines.push_back(unknown({word}));
            return reply;
        }
    const int vh = performer(said, reply);
    if (vh == -2)
        return reply;
    if (vh == -1) {
        reply.lines.push_back("There is no actor to ask (vhnew makes one).");
        return reply;
    }
    actor_ = vh;
    const auto objects = said.object >= 0 ? std::vector<int>{said.object} : perceived(vh);
    std::vector<std::string> seen;
    for (const int so : objects) {
        const auto known = agdialog::know(world_, so);
        seen.push_back(known.name);
        for (const auto& name : availableOf(known))
            reply.lines.push_back(known.name + ": " + name);
    }
    if (reply.lines.empty())
        reply.lines.push_back(objects.empty() ? world_.name(vh) + " perceives no smart object."
                                              : "Nothing is available now in " + joined(seen) + ".");
    return reply;
}

std::string AgDialog::unknown(const std::vector<std::string>& words) const
{
    std::vector<std::string> objects;
    for (int vo = 0; vo < world_.objectCount(); ++vo)
        if (world_.isSmartObject(vo))
            objects.push_back(world_.name(vo));
    return "I know no " + joined(words, " ") + ": the objects are " +
           (objects.empty() ? std::string("none yet (sonew makes one)") : joined(objects)) + ".";
}

std::string AgDialog::notUnderstood(const Said& said, const std::string& why, int vh) const
{
    std::string line = "I did not understand \"" + said.text + "\"" + (why.empty() ? "" : ": " + why) + "; ";
    std::vector<std::string> groups;
    for (const int so : perceived(vh)) {
        const auto known = agdialog::know(world_, so);
        const auto names = availableOf(known);
        if (!names.empty())
            groups.push_back(joined(names) + " (" + known.name + ")");
    }
    if (vh >= 0)
        return line + world_.name(vh) + " can walk to or look at an object" +
               (groups.empty() ? std::string(".") : ", or: " + joined(groups) + ".");
    return line + (groups.empty() ? std::string("there is nothing to do (sonew and vhnew make objects and actors).")
                                  : "the objects alone can: " + joined(groups) + ".");
}

AgReply AgDialog::interact(const Said& said)
{
    AgReply reply;
    const int vh = performer(said, reply);
    if (vh == -2)
        return reply;
    std::vector<KnownObject> everything;
    for (int vo = 0; vo < world_.objectCount(); ++vo)
        if (world_.isSmartObject(vo))
            everything.push_back(agdialog::know(world_, vo));
    // Words known nowhere: the first is a verb no object has, a later one an object that is not there.
    const auto known = [&](const std::string& word) {
        return std::any_of(everything.begin(), everything.end(), [&](const KnownObject& object) {
            return names(object, word) ||
                   std::any_of(object.interactions.begin(), object.interactions.end(), [&](const auto& i) {
                       return std::any_of(i.words.begin(), i.words.end(), [&](const std::string& w) {
                           return agwords::match(word, w) != Match::None;
                       });
                   });
        });
    };
    if (said.content.empty() || !known(said.content.front())) {
        reply.lines.push_back(notUnderstood(said, "", vh));
        return reply;
    }
    std::vector<std::string> missing;
    for (const auto& word : said.content)
        if (!known(word))
            missing.push_back(word);
    if (!missing.empty()) {
        reply.lines.push_back(unknown(missing));
        return reply;
    }
    // Where to look: the object named; else the context's, then those the actor perceives.
    std::vector<std::vector<int>> tiers;
    if (said.object >= 0) {
        tiers.push_back({said.object});
    } else {
        const bool context = object_ >= 0 && object_ < world_.objectCount() && world_.isSmartObject(object_);
        if (context)
            tiers.push_back({object_});
        auto seen = perceived(vh);
        std::erase(seen, context ? object_ : -1);
        tiers.push_back(seen);
    }
    const KnownObject* chosenObject = nullptr;
    const KnownInteraction* chosen = nullptr;
    std::vector<std::string> searched;
    for (const auto& tier : tiers) {
        std::optional<Fit> best;
        for (const int so : tier) {
            const auto& object = everything[static_cast<std::size_t>(
                std::find_if(everything.begin(), everything.end(), [so](const auto& o) { return o.so == so; }) -
                everything.begin())];
            searched.push_back(object.name);
            for (const auto& interaction : object.interactions) {
                const auto f = fit(said.content, object, interaction);
                if (f && (!best || *f > *best)) {
                    best = f;
                    chosenObject = &object;
                    chosen = &interaction;
                }
            }
        }
        if (chosen)
            break;
    }
    if (!chosen) {
        reply.lines.push_back(notUnderstood(
            said, searched.empty() ? "there is no smart object to do it with" : "no interaction of " + joined(searched) + " has these words", vh));
        return reply;
    }
    const int so = chosenObject->so;
    object_ = so;
    if (vh >= 0)
        actor_ = vh;
    const std::string who = vh >= 0 ? world_.name(vh) : chosenObject->name;
    if (!chosen->available) {
        const auto offered = availableOf(*chosenObject);
        reply.lines.push_back(chosen->name + " (" + chosenObject->name + ") is not available now; " +
                              chosenObject->name + " offers " +
                              (offered.empty() ? std::string("nothing now") : joined(offered)) + ".");
        return reply;
    }
    reply.lines.push_back(who + ": " + chosen->name + " (" + (vh >= 0 ? chosenObject->name : "alone") + ")");
    if (vh >= 0)
        reply.calls.push_back({"sointeract", {so, vh, chosen->name}});
    else
        reply.calls.push_back({"soexec", {so, -1, chosen->name}});
    reply.calls.push_back({"sowait", {so}});
    return reply;
}

bool AgDialog::resolve(const Said& said, int vh, Target& target, AgReply& reply) const
{
    const std::vector<std::string> rest(said.content.begin() + 1, said.content.end());
    // The parts of these objects the words name, the best first.
    const auto part = [&](const std::vector<int>& objects) {
        std::optional<Fit> best;
        for (const int so : objects) {
            const auto known = agdialog::know(world_, so);
            for (const auto& p : known.parts) {
                const auto f = fitPart(rest, p.words);
                if (f && (!best || *f > *best)) {
                    best = f;
                    target = {so, p.index, {}, world_.scene().instance(world_.instanceOf(so)).definition().model()
                                                   .parts[p.index].name + " (" + known.name + ")"};
                }
            }
        }
        return best.has_value();
    };
    if (said.object >= 0) {
        target = {said.object, {}, {}, world_.name(said.object)};
        if (rest.empty() || part({said.object}))
            return true;
        reply.lines.push_back(unknown(rest));
        return false;
    }
    if (rest.empty()) {
        if (object_ >= 0 && object_ < world_.objectCount() && world_.isSmartObject(object_)) {
            target = {object_, {}, {}, world_.name(object_)};
            return true;
        }
        reply.lines.push_back("Where? Name an object, a part of one, or x and z: \"walk to the desk\", "
                              "\"look at the lamp\", \"walk to 1200 300\".");
        return false;
    }
    if (std::all_of(rest.begin(), rest.end(), [](const auto& w) { return agwords::isNumber(w); })) {
        static const std::regex number("-?[0-9]+(\\.[0-9]+)?");
        std::vector<double> numbers;
        for (auto it = std::sregex_iterator(said.text.begin(), said.text.end(), number); it != std::sregex_iterator();
             ++it)
            numbers.push_back(std::stod(it->str()));
        if (numbers.size() >= 2) {
            const double x = numbers[numbers.size() - 2], z = numbers.back();
            target = {-1, {}, std::pair{x, z}, "x " + numberText(x) + ", z " + numberText(z)};
            return true;
        }
    }
    std::vector<int> context;
    if (object_ >= 0 && object_ < world_.objectCount() && world_.isSmartObject(object_))
        context.push_back(object_);
    std::vector<int> all;
    for (int vo = 0; vo < world_.objectCount(); ++vo)
        if (world_.isSmartObject(vo))
            all.push_back(vo);
    if (part(context) || part(perceived(vh)) || part(all))
        return true;
    reply.lines.push_back(unknown(rest));
    return false;
}

AgReply AgDialog::walkOrLook(const Said& said, bool walk)
{
    AgReply reply;
    const int vh = performer(said, reply);
    if (vh == -2)
        return reply;
    if (vh == -1) {
        reply.lines.push_back(std::string("There is no actor to ") + (walk ? "walk" : "look") + " (vhnew makes one).");
        return reply;
    }
    Target target;
    if (!resolve(said, vh, target, reply))
        return reply;
    actor_ = vh;
    if (target.so >= 0)
        object_ = target.so;
    reply.lines.push_back(world_.name(vh) + ": " + (walk ? "walk to " : "look at ") + target.said);
    if (target.place) {  // the numbers as said
        const auto [x, z] = *target.place;
        reply.calls.push_back({walk ? "vhwalk" : "vhlook", {vh, x, z}});
        if (walk)
            reply.calls.push_back({"vhwalking", {vh}, true});
        return reply;
    }
    const Vector point = target.part ? agdialog::partPoint(world_, target.so, *target.part)
                         : walk      ? world_.scene().instance(world_.instanceOf(target.so)).position()
                                     : agdialog::objectPoint(world_, target.so);
    if (!walk) {
        reply.calls.push_back({"vhlook", {vh, roundedMm(point.x()), roundedMm(point.z()), roundedMm(point.y())}});
        return reply;
    }
    const auto here = world_.place(vh);
    const Vector actorAt(here.x, here.y, here.z);
    // To an object: where it has users stand, the place nearest to the actor (to a part: to the
    // part), facing as it says; without places, a metre short of it, facing it.
    Vector stop = point, facing = Vector::Zero();
    if (const auto stand = agdialog::standNear(world_, target.so, target.part ? point : actorAt)) {
        stop = stand->point;
        facing = stand->facing;
    } else {
        const Vector away = floorOf(actorAt - point);
        const double distance = away.norm();
        if (distance > 1e-9)
            facing = -away / distance;
        stop = distance > 1000 ? Vector(point + away / distance * 1000) : actorAt;
    }
    AgCall go{"vhwalk", {vh, roundedMm(stop.x()), roundedMm(stop.z())}};
    if (roundedFacing(facing.x()) != 0 || roundedFacing(facing.z()) != 0) {
        go.arguments.emplace_back(roundedFacing(facing.x()));
        go.arguments.emplace_back(roundedFacing(facing.z()));
    }
    reply.calls.push_back(std::move(go));
    reply.calls.push_back({"vhwalking", {vh}, true});
    return reply;
}

std::vector<std::string> AgDialog::carryOut(const AgReply& reply)
{
    const auto first = world_.scene().requestCount();
    std::vector<std::string> lines;
    for (const auto& call : reply.calls) {
        try {
            run(world_, call);
        } catch (const AgError& error) {
            lines.push_back(std::string("error: ") + error.what());
            break;
        }
    }
    const auto more = outcome(first);
    lines.insert(lines.end(), more.begin(), more.end());
    return lines;
}

std::vector<std::string> AgDialog::outcome(std::size_t firstRequest) const
{
    const auto& scene = world_.scene();
    std::vector<std::string> lines;
    for (auto r = static_cast<std::uint32_t>(firstRequest); r < scene.requestCount(); ++r) {
        const auto& state = scene.requestState(r);
        if (!state.ended_() || state.status == RequestStatus::Done)
            continue;
        std::string what;
        std::string who;
        if (state.walkTo) {
            what = "walk";
        } else {
            const auto& instance = scene.instance(state.instance);
            what = std::string(instance.definition().behaviors()[state.behavior].name) + " (" +
                   (state.user ? instance.name() : std::string("alone")) + ")";
            who = instance.name();
        }
        if (state.user)
            who = scene.user(*state.user).name();
        lines.push_back(who + ": " + what + " " + std::string(toString(state.status)) +
                        (state.reason.empty() ? "" : ": " + state.reason));
    }
    return lines;
}

}  // namespace somod::runtime
