// `sotool play` as a user runs it (SPEC.md section 7): the real binary, its final state, its
// trace, its diagnostics and its exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "finalstate.h"
#include "runsotool.h"

namespace somod {
namespace {

using Json = nlohmann::json;

std::filesystem::path scenarioFolder() { return test::sourceDir() / "tests" / "scenarios"; }

using test::Outcome;
using test::runSotool;

class Play : public test::TestFolder {
protected:
    void SetUp() override
    {
        TestFolder::SetUp();
        for (const auto& name : test::appendixObjects)
            std::filesystem::copy_file(test::templatePath(name), folder / (name + ".so"));
        std::filesystem::copy_file(scenarioFolder() / "objects" / "broken.so", folder / "broken.so");
    }

    Outcome run(const std::string& arguments) const { return runSotool(folder, arguments); }

    void write(const std::string& name, const std::string& text) const { std::ofstream(folder / name) << text; }

    // A scenario with one door and one actor, and `request` as its only request.
    void writeDoorScenario(const std::string& name, const std::string& request) const
    {
        write(name, "{\n"
                    "  \"objects\": [{\"name\": \"door\", \"file\": \"autodoor.so\"}],\n"
                    "  \"actors\": [{\"name\": \"bob\", \"position\": [-2000, 0, 300]}],\n"
                    "  \"requests\": [" + request + "]\n"
                    "}\n");
    }

    // Plays a scenario that must be refused: exit 1, nothing on standard output.
    std::string refused(const std::string& file) const
    {
        const auto result = run("play " + file);
        EXPECT_EQ(result.exit, 1) << file << "\n" << result.err;
        EXPECT_EQ(result.out, "") << file;
        return result.err;
    }
};

TEST_F(Play, RefusesRequestsForWhatTheScenarioDoesNotHave)
{
    writeDoorScenario("object.json", R"({"frame": 0, "actor": "bob", "object": "gate", "interaction": "enter"})");
    EXPECT_EQ(refused("object.json"), "object.json:4:55: error: the scenario has no object 'gate' (it has door)\n");

    writeDoorScenario("actor.json", R"({"frame": 0, "actor": "rob", "object": "door", "interaction": "enter"})");
    EXPECT_EQ(refused("actor.json"), "actor.json:4:38: error: the scenario has no actor 'rob' (it has bob)\n");

    writeDoorScenario("offered.json", R"({"frame": 0, "actor": "bob", "object": "door", "interaction": "fly"})");
    EXPECT_EQ(refused("offered.json"),
              "offered.json:4:78: error: object 'door' offers no interaction 'fly'; it offers: enter\n");

    writeDoorScenario("private.json", R"({"frame": 0, "actor": "bob", "object": "door", "interaction": "open"})");
    EXPECT_EQ(refused("private.json"), "private.json:4:78: error: object 'door' offers no interaction 'open' (it is a "
                                       "private or object control behavior); it offers: enter\n");
}

TEST_F(Play, RefusesObjectsThatCannotBeLoaded)
{
    write("missing.json", "{\n  \"objects\": [{\"name\": \"door\", \"file\": \"nothere.so\"}]\n}\n");
    EXPECT_EQ(refused("missing.json"), "nothere.so:1:1: error: cannot open: No such file or directory\n"
                                       "missing.json:2:15: error: cannot load object 'door' from nothere.so\n");

    // The runtime refuses an invalid object with the validator's diagnostics.
    write("invalid.json", "{\n  \"objects\": [{\"name\": \"thing\", \"file\": \"broken.so\"}],\n"
                          "  \"requests\": [{\"frame\": 0, \"object\": \"thing\", \"interaction\": \"b\"}]\n}\n");
    EXPECT_EQ(refused("invalid.json"), "broken.so:12:17: error: SetVar names no variable 'y'\n"
                                       "invalid.json:2:15: error: object 'thing' (broken.so) is not valid; it is "
                                       "refused\n");

    // Object files are relative to the scenario, not to the working folder.
    std::filesystem::create_directories(folder / "sub");
    writeDoorScenario("sub/door.json", R"({"frame": 0, "actor": "bob", "object": "door", "interaction": "enter"})");
    EXPECT_EQ(refused("sub/door.json"), "sub/autodoor.so:1:1: error: cannot open: No such file or directory\n"
                                        "sub/door.json:2:15: error: cannot load object 'door' from sub/autodoor.so\n");
}

TEST_F(Play, RefusesMalformedScenarios)
{
    write("syntax.json", "{\n  \"objects\": [{\"name\": \"door\", \"file\": \"autodoor.so\"}\n  \"requests\": []\n}\n");
    EXPECT_EQ(refused("syntax.json"),
              "syntax.json:3:3: error: invalid JSON: expected ',' or ']' after an array element, found a string\n");

    write("array.json", "[]\n");
    EXPECT_EQ(refused("array.json"), "array.json:1:1: error: a scenario is a JSON object, found an array\n");

    write("members.json",
          "{\"objects\": [{\"name\": \"door\", \"file\": \"autodoor.so\"}], \"actors\": [{\"name\": \"bob\"}],\n"
          " \"requests\": [{\"frame\": -1, \"actor\": \"bob\", \"object\": \"door\"}], \"extra\": 1}\n");
    // In the order they stand in the file.
    EXPECT_EQ(refused("members.json"),
              "members.json:2:15: error: a request needs \"interaction\"\n"
              "members.json:2:25: error: \"frame\" must be a whole number from 0, found -1\n"
              "members.json:2:65: error: unknown key 'extra' in the scenario; expected frames, fps, trust_python, "
              "objects, actors, requests\n");

    EXPECT_EQ(refused("nothing.json"), "nothing.json:1:1: error: cannot open: No such file or directory\n");

    // An empty scenario file is a scenario's mistake: the message must not describe the
    // smart object JSON format (it said: a somod JSON file holds one object: {"format": ...}).
    write("empty.json", "");
    const auto empty = refused("empty.json");
    EXPECT_EQ(empty.substr(0, 24), "empty.json:1:1: error: t");
    EXPECT_EQ(empty.find("\"format\""), std::string::npos) << empty;
}

TEST_F(Play, UnusableCallsExitWithTwo)
{
    writeDoorScenario("door.json", R"({"frame": 0, "actor": "bob", "object": "door", "interaction": "enter"})");
    const std::map<std::string, std::string> calls = {
        {"play", "play needs a scenario file"},
        {"play --bogus door.json", "play: unknown option '--bogus'"},
        {"play --frames 0 door.json", "play: --frames needs a positive whole number"},
        {"play --frames -3 door.json", "play: --frames needs a positive whole number"},
        {"play --frames 10x door.json", "play: --frames needs a positive whole number"},
        {"play door.json --frames", "play: --frames needs a positive whole number"},
        {"play door.json --trace", "play: --trace needs a file"},
        {"play --actor puppet door.json", "play: --actor takes 'kinematic' or 'articulated'"},
        {"play door.json door.json", "play takes one scenario file"},
    };
    for (const auto& [arguments, message] : calls) {
        const auto result = run(arguments);
        EXPECT_EQ(result.exit, 2) << arguments;
        EXPECT_EQ(result.out, "") << arguments;
        EXPECT_EQ(result.err, "sotool: " + message + "\n(sotool play --help lists its arguments and options)\n") << arguments;
    }
    EXPECT_EQ(run("play --actor kinematic door.json").exit, 0);
    EXPECT_EQ(run("play --actor articulated door.json").exit, 0);
}

TEST_F(Play, FramesStopsEarlyAndShowsUnfinishedRequestsRunning)
{
    const auto door = run("play '" + (scenarioFolder() / "three_actors_through_the_door.json").string() +
                          "' --frames 50");
    ASSERT_EQ(door.exit, 0) << door.err;
    const auto state = Json::parse(door.out);
    EXPECT_EQ(state["frame"], 50);
    ASSERT_EQ(state["requests"].size(), 3u);
    for (const auto& request : state["requests"]) {
        EXPECT_EQ(request["status"], "running");
        EXPECT_EQ(request["reason"], "");
    }
    EXPECT_EQ(state["objects"]["door"]["variables"]["state_open"], 1.0);  // open, or opening

    // A request waiting for another is shown running, with why it has not started.
    const auto lift = run("play '" + (scenarioFolder() / "lift_up_and_back.json").string() + "' --frames 100");
    ASSERT_EQ(lift.exit, 0) << lift.err;
    const auto rides = Json::parse(lift.out);
    EXPECT_EQ(rides["frame"], 100);
    EXPECT_EQ(rides["requests"][0]["status"], "running");
    EXPECT_EQ(rides["requests"][1]["status"], "running");
    EXPECT_EQ(rides["requests"][1]["reason"], "not started: the frames ran out first");
}

// A gesture still out of reach after coming as close as it can (ann, 4 m from a push 2.6 m up)
// or from a mat the user is attached to (bob): with each actor, the printed state has each
// request failed with how far its hand missed, as the trace's reach_end says, and play exits 0.
TEST_F(Play, PrintsAGestureOutOfReachAsAFailureWithHowFar)
{
    for (const std::string actor : {"kinematic", "articulated"}) {
        SCOPED_TRACE(actor);
        const auto result = run("play --actor " + actor + " '" +
                                (scenarioFolder() / "gesture_out_of_reach.json").string() + "' --trace trace.jsonl");
        ASSERT_EQ(result.exit, 0) << result.err;
        EXPECT_EQ(result.err, "");
        std::map<std::string, std::string> reasons;  // by actor, from the trace's reach_end
        std::ifstream trace(folder / "trace.jsonl");
        for (std::string text; std::getline(trace, text);) {
            const auto line = Json::parse(text);
            if (line.value("event", "") == "reach_end")
                reasons[line["actor"].get<std::string>()] =
                    "gesture '" + line["gesture"].get<std::string>() + "' out of reach by " +
                    std::to_string(std::lround(line["error_mm"].get<double>())) + " mm";
        }
        ASSERT_EQ(reasons.size(), 2u);
        const auto state = Json::parse(result.out);
        ASSERT_EQ(state["requests"].size(), 2u);
        for (const auto& request : state["requests"]) {
            EXPECT_EQ(request["status"], "failed") << request;
            EXPECT_EQ(request["reason"], reasons[request["actor"].get<std::string>()]) << request;
        }
        EXPECT_EQ(state["requests"][0]["reason"].get<std::string>().rfind("gesture 'press_high' out of reach by ", 0), 0u);
        EXPECT_EQ(state["requests"][1]["reason"].get<std::string>().rfind("gesture 'press_low' out of reach by ", 0), 0u);
    }
}

TEST_F(Play, ReportsASkippedPythonFuncOnStandardError)
{
    const auto scenario = "'" + (scenarioFolder() / "python_skipped.json").string() + "'";
    const auto skipped = run("play " + scenario);
    EXPECT_EQ(skipped.exit, 0);
    EXPECT_EQ(skipped.err, "sotool: py: PythonFunc 'print('hello')' skipped: the file is not trusted\n");
    const auto trusted = run("play --trust " + scenario);  // it runs, printing on standard error
    EXPECT_EQ(trusted.exit, 0);
    EXPECT_EQ(trusted.err, "hello\n");
}

// What is wrong with one trace line, by the keys and kinds of SPEC.md section 7; empty if nothing.
std::string traceLineProblem(const Json& line)
{
    if (!line.is_object())
        return "not a JSON object";
    std::set<std::string> keys = {"frame", "thread", "object", "actor", "behavior"};
    std::set<std::string> optional;
    if (line.contains("instruction")) {
        keys.insert({"instruction", "args", "line"});
    } else if (line.contains("event") && line["event"].is_string()) {
        static const std::map<std::string, std::set<std::string>> extras = {
            {"request_start", {}},
            {"request_end", {"status", "reason"}},
            {"command_end", {"command"}},
            {"reach_end", {"gesture", "hand", "error_mm", "error_deg"}},
            {"python_skipped", {}},
            {"take", {"gesture", "hand", "part"}},  // ours, beyond SPEC.md's "at least"
            {"put", {"gesture", "hand", "part"}},
        };
        const auto event = line["event"].get<std::string>();
        const auto found = extras.find(event);
        if (found == extras.end())
            return "an event SPEC.md does not name: " + event;
        keys.insert("event");
        keys.insert(found->second.begin(), found->second.end());
        // The runtime adds the interaction to request_start (the behavior already names it).
        if (event == "request_start")
            optional.insert("interaction");
    } else {
        return "neither \"instruction\" nor \"event\"";
    }
    std::set<std::string> present;
    for (const auto& [key, value] : line.items())
        present.insert(key);
    for (const auto& key : keys)
        if (!present.count(key))
            return "no \"" + key + "\"";
    for (const auto& key : present)
        if (!keys.count(key) && !optional.count(key))
            return "a key SPEC.md does not name: \"" + key + "\"";

    if (!line["frame"].is_number_unsigned() || !line["thread"].is_number_unsigned())
        return "frame and thread must be whole numbers";
    if (!line["object"].is_string() || !line["behavior"].is_string())
        return "object and behavior must be strings";
    if (!line["actor"].is_string() && !line["actor"].is_null())
        return "actor must be a string or null";
    if (line.contains("instruction")) {
        if (!line["instruction"].is_string() || !line["args"].is_array() || !line["line"].is_number_unsigned() ||
            line["line"].get<unsigned>() == 0)
            return "instruction, args and line must be a string, a list and a line number";
        for (const auto& arg : line["args"])
            if (!arg.is_string())
                return "args must be strings";
    }
    if (line.contains("status")) {
        static const std::set<std::string> ends = {"done", "unavailable", "stopped", "failed"};
        if (!line["status"].is_string() || !ends.count(line["status"].get<std::string>()) ||
            !line["reason"].is_string())
            return "request_end needs a final status and a reason";
    }
    if (line.contains("command") && !line["command"].is_string())
        return "command must be a string";
    if (line.contains("gesture")) {
        if (!line["gesture"].is_string() || (line["hand"] != "LeftHand" && line["hand"] != "RightHand"))
            return "a gesture event needs a gesture and a hand";
        if (line.contains("part"))
            return line["part"].is_string() ? "" : "part must be a string";
        if (!line["error_mm"].is_number() || !line["error_deg"].is_number() || line["error_mm"].get<double>() < 0 ||
            line["error_deg"].get<double>() < 0)
            return "error_mm and error_deg must be numbers, 0 or more";
    }
    return {};
}

std::vector<std::string> scenarioNames()
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(scenarioFolder())) {
        const auto name = entry.path().filename().string();
        if (name.ends_with(".expected.json") || entry.path().extension() != ".json")
            continue;
        if (std::filesystem::exists(scenarioFolder() / (entry.path().stem().string() + ".expected.json")))
            names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// Each scenario in a folder of its own (TestFolder would name it with the parameter's '/').
class PlayScenario : public testing::TestWithParam<std::string> {
protected:
    void SetUp() override
    {
        folder = std::filesystem::temp_directory_path() /
                 ("somod-" + std::to_string(::getpid()) + "-PlayScenario-" + GetParam());
        std::filesystem::remove_all(folder);
        std::filesystem::create_directories(folder);
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    Outcome run(const std::string& arguments) const { return runSotool(folder, arguments); }

    std::filesystem::path folder;
};

// The state sotool prints with the kinematic actor is the expected file, byte for byte; with
// the default, articulated, actor it is the same state, except the frame it ended at (a body
// takes a few frames longer over some gestures) and the N of a reason "out of reach by N mm"
// (each body misses by what it lacks); and every trace line follows SPEC.md.
TEST_P(PlayScenario, PrintsTheExpectedStateAndATraceOfSpecLines)
{
    const auto scenario = scenarioFolder() / (GetParam() + ".json");
    const auto expected = test::readText(scenarioFolder() / (GetParam() + ".expected.json"));
    const auto kinematic = run("play --actor kinematic '" + scenario.string() + "'");
    ASSERT_EQ(kinematic.exit, 0) << kinematic.err;
    EXPECT_EQ(kinematic.out, expected);
    const auto result = run("play '" + scenario.string() + "' --trace trace.jsonl");
    ASSERT_EQ(result.exit, 0) << result.err;
    auto state = Json::parse(result.out, nullptr, false);
    auto expectedState = Json::parse(expected);
    ASSERT_FALSE(state.is_discarded()) << result.out;
    state.erase("frame");
    expectedState.erase("frame");
    EXPECT_EQ(test::withoutMisses(state), test::withoutMisses(expectedState)) << result.out;

    std::ifstream trace(folder / "trace.jsonl");
    std::string text;
    std::size_t count = 0;
    std::map<std::string, std::size_t> problems;  // each problem once, with its first line
    std::uint64_t lastFrame = 0;
    for (std::size_t number = 1; std::getline(trace, text); ++number, ++count) {
        const auto line = Json::parse(text, nullptr, false);
        auto problem = line.is_discarded() ? "not JSON" : traceLineProblem(line);
        if (problem.empty() && line["frame"].get<std::uint64_t>() < lastFrame)
            problem = "frames go back";
        if (problem.empty())
            lastFrame = line["frame"].get<std::uint64_t>();
        else if (problems.emplace(problem, number).second)
            ADD_FAILURE() << "trace line " << number << ": " << problem << "\n" << text;
    }
    EXPECT_GT(count, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PlayScenario, testing::ValuesIn(scenarioNames()),
                         [](const testing::TestParamInfo<std::string>& parameter) { return parameter.param; });

}  // namespace
}  // namespace somod
