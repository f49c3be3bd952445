// The preview's re-simulation (issue 15 "Speed"): re-simulating 30 s of preview (750 frames, 3
// articulated actors) after an edit takes under 200 ms, so that scrubbing and hot reload feel
// immediate. A PreviewSession (modeler/editor/preview) rehearses an object with three test actors,
// each asking for its next interaction in the frame after its last one ended, as a designer would
// (ask, step, ask again), for 750 frames: the automatic door, each actor entering again and again
// (walking through as the door opens and closes), and the desk, each actor opening and closing a
// drawer or the door of its own (walking up, reaching with IK, following the part). (--quick loads
// the same requests into the session, found by a bare player asked while it plays; the full run
// asks them one by one and checks they are the same.) Then, repetition by repetition and
// taking turns:
// - a hot reload at frame 750: setObject with an edit (a panel sliding further, a gesture's hand
//   lower) or its undo, in turn, which records the 750 frames again;
// - a hot reload at frame 375: the same, then the frame shown played again to 375;
// - a seek from frame 750 back to 375 (a scrub), played again from frame 0;
// - the peer: the same 750 frames played by a fresh runtime::ScenarioPlayer of the session's
//   scenario (articulated actors, the session's actor kit, no record): load and play.
// Each of ours is reported against the 200 ms budget and as a ratio to the peer.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchreport.h"
#include "interleaved.h"
#include "previewsession.h"
#include "somod/formats/fileio.h"
#include "somod/runtime/actor/articulatedactor.h"

using namespace somod;

namespace {

const std::filesystem::path source = SOMOD_SOURCE_DIR;
constexpr std::int64_t frames = 750;  // 30 s at 25 frames a second
constexpr std::int64_t middle = 375;
constexpr double budgetMs = 200;  // issue 15

// An object rehearsed by three test actors, each going round its own interactions.
struct Rehearsal {
    std::string name;
    std::filesystem::path file;
    std::vector<std::vector<std::string>> cycles;  // by actor
    std::function<void(SmartObject&)> edit;        // what the designer changes
};

std::vector<Rehearsal> rehearsals()
{
    return {{"door",
             source / "templates/autodoor/autodoor.so",
             {{"enter"}, {"enter"}, {"enter"}},
             [](SmartObject& door) {
                 // The first panel slides 10 % further (its action's translation).
                 for (auto& action : door.actions)
                     if (action.name == "trans1")
                         action.matrix.at(3, 2) *= 1.1;
             }},
            {"desk",
             source / "templates/desk/desk.so",
             {{"open_1", "close_1"}, {"open_2", "close_2"}, {"open_3", "close_3"}},
             [](SmartObject& desk) {
                 // The first drawer's handle is held 20 mm lower (the gesture's hand frame).
                 for (auto& gesture : desk.gestures)
                     if (gesture.name == "gest1")
                         gesture.handMatrix.at(3, 1) -= 20;
             }}};
}

SmartObject readObject(const std::filesystem::path& file)
{
    auto read = readSmartObject(file);
    if (!read.ok())
        throw std::runtime_error("cannot read " + file.string());
    return std::move(*read.object);
}

// Whether the player's request k has ended in the frames played so far.
bool ended(const runtime::ScenarioPlayer& player, std::size_t k)
{
    const auto id = player.requestId(k);
    return id != runtime::none && player.scene().requestState(id).ended_();
}

// The rehearsal's requests: each actor asks for its first interaction at frame 0 and for the next
// in the frame after its last one ended, to frame 750. `ask` and `step` are a session's or a bare
// player's, `player` what plays now. Returns the share of the actors' frames with a request running.
double askInTurn(const Rehearsal& rehearsal, const std::function<const runtime::ScenarioPlayer&()>& player,
                 const std::function<void(std::size_t, const std::string&)>& ask, const std::function<void()>& step)
{
    const std::size_t actors = rehearsal.cycles.size();
    std::vector<std::optional<std::size_t>> last(actors);
    std::vector<std::size_t> next(actors, 0);
    std::int64_t busyFrames = 0;
    while (player().scene().frame() < frames) {
        for (std::size_t a = 0; a < actors; ++a)
            if (!last[a] || ended(player(), *last[a])) {
                const auto& cycle = rehearsal.cycles[a];
                ask(a, cycle[next[a]++ % cycle.size()]);
                last[a] = player().scenario().requests.size() - 1;
            }
        step();
        for (const auto& k : last)
            busyFrames += !ended(player(), *k);
    }
    return double(busyFrames) / double(std::int64_t(actors) * frames);
}

// A designer's rehearsal in the session: ask, step, ask again (each ask cuts the session's record
// at the frame it is at, and the session plays on with the request).
double rehearse(editor::PreviewSession& session, const Rehearsal& rehearsal)
{
    return askInTurn(
        rehearsal, [&]() -> const runtime::ScenarioPlayer& { return *session.player(); },
        [&](std::size_t actor, const std::string& interaction) {
            std::string error;
            if (!session.ask(actor, interaction, error))
                throw std::runtime_error("cannot ask: " + error);
        },
        [&] { session.step(); });
}

// The same requests asked of a bare player of the session's scenario, which does not play again
// for each (quicker than rehearse() by the asks' replays, the same requests: the runtime is
// deterministic); the scenario to frame 750 with them, and the player's final state.
struct Plan {
    runtime::Scenario scenario;
    std::string finalState;
    double busy = 0;
};

Plan plan(const editor::PreviewSession& session, const Rehearsal& rehearsal)
{
    auto scenario = session.scenario();
    runtime::ScenarioPlayer player(scenario, runtime::SceneOptions{});
    player.useActors(runtime::ScenarioPlayer::Actors::Articulated);
    player.shareKit(session.player()->kit());
    DiagnosticSink sink(rehearsal.file.string());
    if (!player.load(sink))
        throw std::runtime_error("cannot play the preview's scenario");
    const double busy = askInTurn(
        rehearsal, [&]() -> const runtime::ScenarioPlayer& { return player; },
        [&](std::size_t actor, const std::string& interaction) {
            std::string error;
            if (!player.addRequest({0, actor, 0, interaction, std::nullopt, std::nullopt, {}, {}}, error))
                throw std::runtime_error("cannot ask: " + error);
        },
        [&] { player.playOn(); });
    scenario.requests = player.scenario().requests;
    scenario.frames = frames;
    return {std::move(scenario), player.finalState(), busy};
}

bool sameRequests(const std::vector<runtime::Scenario::Request>& a, const std::vector<runtime::Scenario::Request>& b)
{
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
        return x.frame == y.frame && x.actor == y.actor && x.object == y.object && x.interaction == y.interaction;
    });
}

// What the actors did in the session's 750 frames.
void describe(const editor::PreviewSession& session, const Rehearsal& rehearsal, double busy)
{
    const auto& scene = session.player()->scene();
    const std::size_t actors = rehearsal.cycles.size();
    double walked = 0;
    std::size_t articulated = 0;
    for (std::uint32_t u = 0; u < actors; ++u)
        if (const auto* actor = dynamic_cast<const runtime::ArticulatedActor*>(&scene.user(u))) {
            ++articulated;
            walked += actor->distanceWalked();
        }
    std::size_t done = 0, reaches = 0;
    for (const auto& row : session.record().requests())
        done += row.status == runtime::RequestStatus::Done;
    for (const auto& event : session.record().events())
        reaches += event.kind == editor::PreviewRecord::Event::Kind::Reach;
    std::printf("%s: %zu articulated actors, %zu requests (%zu done), %zu reaches, %.1f m walked, an actor busy in "
                "%.1f %% of the frames; frame %lld, furthest %lld\n",
                rehearsal.name.c_str(), articulated, session.requests().size(), done, reaches, walked / 1000,
                100 * busy, static_cast<long long>(session.frame()), static_cast<long long>(session.furthest()));
    if (articulated != actors)
        throw std::runtime_error("the preview's actors are not the articulated actor");
    if (session.frame() != frames || session.furthest() != frames)
        throw std::runtime_error("the rehearsal did not end at frame 750");
}

// The peer: a fresh player of the session's scenario to frame 750, without a record.
std::unique_ptr<runtime::ScenarioPlayer> playPeer(const runtime::Scenario& scenario,
                                                  const std::shared_ptr<const runtime::ActorKit>& kit)
{
    auto player = std::make_unique<runtime::ScenarioPlayer>(scenario, runtime::SceneOptions{});
    player->useActors(runtime::ScenarioPlayer::Actors::Articulated);
    player->shareKit(kit);
    DiagnosticSink sink(scenario.objects.front().file.string());
    if (!player->load(sink))
        throw std::runtime_error("the peer cannot load the preview's scenario");
    player->play(frames);
    return player;
}

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Times `timed` once an iteration, after `prepare` (not timed) has brought the session to the
// frame the case starts from.
bench::Interleaved::Body timedBody(std::function<void()> prepare, std::function<void()> timed)
{
    return [prepare = std::move(prepare), timed = std::move(timed)](benchmark::State& state) {
        for (auto _ : state) {
            prepare();
            const auto start = std::chrono::steady_clock::now();
            timed();
            state.SetIterationTime(millisecondsSince(start) / 1000);
        }
    };
}

// One rehearsed session and what its cases need; it stays where the benchmarks use it.
class Rehearsed {
public:
    // The session rehearsed to frame 750: as a designer asks (rehearse) unless `quick`, when it
    // loads the same requests (plan), which are checked to be the rehearsal's otherwise.
    Rehearsed(Rehearsal rehearsal, bool quick)
        : rehearsal_(std::move(rehearsal)), object_(readObject(rehearsal_.file)), edited_(object_)
    {
        rehearsal_.edit(edited_);
        std::vector<Diagnostic> errors;
        if (!session_.setObject(object_, rehearsal_.file.string(), errors))
            throw std::runtime_error(rehearsal_.file.string() + " is not valid");
        session_.setActorCount(int(rehearsal_.cycles.size()));
        const auto planned = plan(session_, rehearsal_);
        double busy = planned.busy;
        if (quick) {
            std::string error;
            if (!session_.load(planned.scenario, error))
                throw std::runtime_error("cannot load the rehearsal: " + error);
        } else {
            const auto start = std::chrono::steady_clock::now();
            busy = rehearse(session_, rehearsal_);
            std::printf("%s: the rehearsal took %.0f ms (each ask plays the session again to its frame)\n",
                        rehearsal_.name.c_str(), millisecondsSince(start));
            if (!sameRequests(session_.requests(), planned.scenario.requests))
                throw std::runtime_error(rehearsal_.name + ": the rehearsal's requests are not the plan's");
        }
        describe(session_, rehearsal_, busy);
        if (planned.finalState != session_.player()->finalState())
            throw std::runtime_error(rehearsal_.name + ": the plan's player and the preview end in different states");
        // The peer plays what the session plays: the same scenario to frame 750, to the same state.
        scenario_ = session_.scenario();
        scenario_.frames = frames;
        kit_ = session_.player()->kit();
        if (playPeer(scenario_, kit_)->finalState() != session_.player()->finalState())
            throw std::runtime_error(rehearsal_.name + ": the peer and the preview end in different states");
        std::printf("%s: the preview, the peer and the plan's player (asked while it played) end in the same state at "
                    "frame %lld\n",
                    rehearsal_.name.c_str(), static_cast<long long>(frames));
    }

    // The cases, named "<rehearsal>/<case>".
    void addTo(bench::Interleaved& cases, const bench::Interleaved::Setup& setup)
    {
        const auto reload = [this] {
            std::vector<Diagnostic> errors;
            editedNow_ = !editedNow_;  // an edit, then its undo
            if (!session_.setObject(editedNow_ ? edited_ : object_, rehearsal_.file.string(), errors))
                throw std::runtime_error("the edited object is not valid");
        };
        const auto at = [this](std::int64_t frame) {
            return [this, frame] {
                session_.seek(frame);
                if (session_.frame() != frame || session_.furthest() != frames)
                    throw std::runtime_error("the session is not where a case starts");
            };
        };
        cases.add(rehearsal_.name + "/reload_at_750", timedBody(at(frames), reload), setup);
        cases.add(rehearsal_.name + "/reload_at_375", timedBody(at(middle), reload), setup);
        cases.add(rehearsal_.name + "/seek_750_to_375", timedBody(at(frames), [this] { session_.seek(middle); }),
                  setup);
        cases.add(rehearsal_.name + "/scenario_player_750", timedBody([] {}, [this] { playPeer(scenario_, kit_); }),
                  setup);
    }

    void report(const bench::Medians& medians, std::vector<bench::Comparison>& results) const
    {
        const auto median = [&](const char* name) { return medians.at(rehearsal_.name + "/" + name); };
        const auto peer = median("scenario_player_750");
        const std::string peerName = "ScenarioPlayer, the same 750 frames";
        const std::string budgetName = "budget (issue 15)";
        const std::string& n = rehearsal_.name;
        const struct {
            const char* benchmark;
            std::string againstBudget, againstPeer;
        } ours[] = {{"reload_at_750", n + ": hot reload at frame 750 (750 frames recorded)",
                     n + ": hot reload at 750, against the peer"},
                    {"reload_at_375", n + ": hot reload at frame 375 (750 recorded, 375 shown)",
                     n + ": hot reload at 375, against the peer"},
                    {"seek_750_to_375", n + ": seek from frame 750 back to 375",
                     n + ": seek 750 back to 375, against the peer"}};
        for (const auto& c : ours) {
            results.push_back({c.againstBudget, median(c.benchmark), budgetMs, budgetName, "ms", 1.0});
            results.push_back({c.againstPeer, median(c.benchmark), peer, peerName, "ms", std::nullopt});
        }
        results.push_back(
            {n + ": the peer, 750 frames (load and play)", peer, budgetMs, budgetName, "ms", std::nullopt});
    }

private:
    Rehearsal rehearsal_;
    SmartObject object_, edited_;
    bool editedNow_ = false;
    editor::PreviewSession session_;
    runtime::Scenario scenario_;
    std::shared_ptr<const runtime::ActorKit> kit_;
};

}  // namespace

int main(int argc, char** argv)
{
    const bool quick = bench::takeQuickFlag(argc, argv);
    benchmark::Initialize(&argc, argv);
    try {
        std::vector<std::unique_ptr<Rehearsed>> sessions;
        for (auto& rehearsal : rehearsals())
            sessions.push_back(std::make_unique<Rehearsed>(std::move(rehearsal), quick));

        bench::Interleaved cases(benchmark::kMillisecond);
        const auto setup = [quick](benchmark::internal::Benchmark& b) {
            b.UseManualTime();
            if (quick)
                b.Iterations(1);
            else
                b.MinTime(0.5);
        };
        for (auto& session : sessions)
            session->addTo(cases, setup);
        const auto medians = cases.run(quick ? 3 : 7);

        std::vector<bench::Comparison> results;
        for (const auto& session : sessions)
            session->report(medians, results);
        return bench::printReport("bench_preview", results);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_preview: %s\n", e.what());
        return 1;
    }
}
