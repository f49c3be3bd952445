// sotool as a user runs it: the real binary, its output and its exit code (SPEC.md section 7).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "runsotool.h"
#include "somod/common/version.h"

namespace somod {
namespace {

using test::Outcome;

class Sotool : public test::TestFolder {
protected:
    void SetUp() override
    {
        TestFolder::SetUp();
        for (const auto& name : test::appendixObjects)
            std::filesystem::copy_file(test::templatePath(name), folder / (name + ".so"));
    }

    Outcome run(const std::string& arguments) const { return test::runSotool(folder, arguments); }

    void write(const std::string& name, const std::string& text) const { std::ofstream(folder / name) << text; }

    // bob walks two metres to the door and through it: over a hundred frames.
    void writeDoorScenario() const
    {
        write("door.json", "{\"objects\": [{\"name\": \"door\", \"file\": \"autodoor.so\"}],\n"
                           " \"actors\": [{\"name\": \"bob\", \"position\": [-2000, 0, 300]}],\n"
                           " \"requests\": [{\"frame\": 0, \"actor\": \"bob\", \"object\": \"door\", "
                           "\"interaction\": \"enter\"}]}\n");
    }
};

const std::vector<std::string> commands = {"validate", "convert", "info", "interactions", "play", "script",
                                           "shell", "mesh-stats"};

TEST_F(Sotool, ValidateAcceptsTheTemplatesWithTheirWarnings)
{
    const auto result = run("validate autodoor.so desk.so");
    EXPECT_EQ(result.exit, 0);
    EXPECT_EQ(result.out.substr(0, result.out.find('\n')),
              "autodoor.so:5:17: warning: the geometry file 'autodoor_main.iv' of part 'all' does not exist; a "
              "placeholder box stands in for it");
    EXPECT_NE(result.out.find("desk.so:103:1: warning: position 'pos_desk' is not used by any behavior\n"),
              std::string::npos);
    EXPECT_EQ(result.err, "");
    EXPECT_EQ(run("validate --no-warnings lift.so").out, "");
}

TEST_F(Sotool, ValidateReportsErrorsWithExitCodeOne)
{
    auto text = test::readText(folder / "desk.so");
    text.replace(text.find("DoCmd         open_1"), 20, "DoCmd         open_4");
    write("broken.so", text);
    const auto result = run("validate --no-warnings broken.so lift.so");
    EXPECT_EQ(result.exit, 1);
    EXPECT_EQ(result.out, "broken.so:191:19: error: DoCmd names no command 'open_4'\n");

    write("truncated.so", "PARTS\ndesk desk.iv\n");
    const auto truncated = run("validate truncated.so");
    EXPECT_EQ(truncated.exit, 1);
    EXPECT_EQ(truncated.out, "truncated.so:2:1: error: section PARTS (line 1) has no END; the file may be truncated\n");
    const auto missing = run("validate nothing.so");
    EXPECT_EQ(missing.exit, 1);
    EXPECT_EQ(missing.out, "nothing.so:1:1: error: cannot open: No such file or directory\n");
}

TEST_F(Sotool, UnusableCallsExitWithTwo)
{
    for (const auto* arguments : {"", "validate", "validate --strict desk.so", "frobnicate", "convert desk.so",
                                  "convert desk.so desk.txt", "info", "info desk.so --xml", "interactions",
                                  "interactions desk.so --set", "interactions desk.so --set nothing=1",
                                  "interactions desk.so --set open_1=banana", "interactions desk.so --set =1"}) {
        const auto result = run(arguments);
        EXPECT_EQ(result.exit, 2) << arguments;
        EXPECT_EQ(result.err.substr(0, 8), "sotool: ") << arguments;
        EXPECT_NE(result.err.find(" --help lists "), std::string::npos) << arguments << "\n" << result.err;
        EXPECT_EQ(result.out, "") << arguments;
    }
    EXPECT_EQ(run("--help").exit, 0);
}

TEST_F(Sotool, PlayHelpListsItsOptions)
{
    const auto result = run("play --help");
    EXPECT_EQ(result.exit, 0);
    EXPECT_EQ(result.err, "");
    EXPECT_EQ(result.out.substr(0, 26), "sotool play SCENARIO.json ");
    for (const auto* option : {"\n  --trace FILE.jsonl ", "\n  --frames N ", "\n  --actor kinematic|articulated\n",
                               "\n  --trust ", "\n  -h, --help "})
        EXPECT_NE(result.out.find(option), std::string::npos) << option << "\n" << result.out;
    EXPECT_EQ(run("play -h").out, result.out);
}

TEST_F(Sotool, EveryCommandHasAHelp)
{
    for (const auto& command : commands) {
        const auto result = run(command + " --help");
        EXPECT_EQ(result.exit, 0) << command;
        EXPECT_EQ(result.err, "") << command;
        // How it is called, what it does, its arguments, its options, and its exit codes.
        EXPECT_EQ(result.out.substr(0, 8 + command.size()), "sotool " + command + " ") << result.out;
        for (const auto* part : {"\nArguments:\n", "\nOptions:\n", "\nExit codes: "})
            EXPECT_NE(result.out.find(part), std::string::npos) << command << " lacks " << part << "\n" << result.out;
        EXPECT_EQ(run(command + " -h").out, result.out) << command;
        EXPECT_EQ(run("help " + command).out, result.out) << command;
        // sotool --help lists it as its own help begins.
        const auto usage = result.out.substr(0, result.out.find('\n') + 1);
        EXPECT_NE(run("--help").out.find("\n  " + usage), std::string::npos) << command;
    }
    EXPECT_EQ(run("help").out, run("--help").out);
    EXPECT_EQ(run("help frobnicate").exit, 2);
}

TEST_F(Sotool, TraceAfterAnEqualsSignWritesTheTrace)
{
    writeDoorScenario();
    const auto result = run("play --trace=trace.jsonl --actor=kinematic door.json");
    ASSERT_EQ(result.exit, 0) << result.err;
    const auto trace = test::readText(folder / "trace.jsonl");
    ASSERT_FALSE(trace.empty());
    EXPECT_EQ(nlohmann::json::parse(trace.substr(0, trace.find('\n')))["event"], "request_start");
}

TEST_F(Sotool, FramesIsHonouredWithOrWithoutAnEqualsSign)
{
    writeDoorScenario();
    for (const auto* arguments : {"play --frames=5 door.json", "play door.json --frames 5"}) {
        const auto result = run(arguments);
        ASSERT_EQ(result.exit, 0) << arguments << "\n" << result.err;
        const auto state = nlohmann::json::parse(result.out);
        EXPECT_EQ(state["frame"], 5) << arguments;
        EXPECT_EQ(state["requests"][0]["status"], "running") << arguments;
    }
}

TEST_F(Sotool, FramesZeroIsRefusedWithAMessage)
{
    writeDoorScenario();
    for (const auto* arguments :
         {"play --frames=0 door.json", "play --frames 0 door.json", "play --frames=x door.json"}) {
        const auto result = run(arguments);
        EXPECT_EQ(result.exit, 2) << arguments;
        EXPECT_EQ(result.out, "") << arguments;
        EXPECT_EQ(result.err, "sotool: play: --frames needs a positive whole number\n"
                              "(sotool play --help lists its arguments and options)\n")
            << arguments;
    }
}

TEST_F(Sotool, AnUnknownOptionIsNamedWithTheCommandsHelp)
{
    for (const auto& command : commands) {
        // After a script's file the words are the script's own (cmdline()), options too.
        const auto result = run(command + (command == "script" ? " --bogus desk.so" : " desk.so --bogus"));
        EXPECT_EQ(result.exit, 2) << command;
        EXPECT_EQ(result.out, "") << command;
        EXPECT_EQ(result.err, "sotool: " + command + ": unknown option '--bogus'\n(sotool " + command +
                                  " --help lists its arguments and options)\n");
    }
    const auto result = run("--bogus");
    EXPECT_EQ(result.exit, 2);
    EXPECT_EQ(result.err, "sotool: unknown option '--bogus'\n(sotool --help lists the commands)\n");
}

TEST_F(Sotool, VersionIsTheProjectsAndHelpOffersIt)
{
    const auto result = run("--version");
    EXPECT_EQ(result.exit, 0);
    EXPECT_EQ(result.out, "sotool " + std::string(somod::version) + "\n");
    EXPECT_EQ(result.err, "");
    EXPECT_NE(run("--help").out.find("\n  sotool --version\n"), std::string::npos);
}

TEST_F(Sotool, ConvertGoesToJsonAndBackWithoutLoss)
{
    ASSERT_EQ(run("convert lift.so lift.json").exit, 0);
    ASSERT_EQ(run("convert lift.json lift2.so").exit, 0);
    ASSERT_EQ(run("convert lift2.so lift2.json").exit, 0);
    EXPECT_EQ(test::readText(folder / "lift2.json"), test::readText(folder / "lift.json"));
    EXPECT_EQ(test::readText(folder / "lift2.so"), test::readText(test::sourceDir() / "tests/golden/lift.so"));
    const auto result = run("convert missing.so out.json");
    EXPECT_EQ(result.exit, 1);
    EXPECT_EQ(result.err, "missing.so:1:1: error: cannot open: No such file or directory\n");
    EXPECT_FALSE(std::filesystem::exists(folder / "out.json"));
}

TEST_F(Sotool, InfoCountsAndNamesTheFeatures)
{
    const auto result = run("info autodoor.so");
    EXPECT_EQ(result.exit, 0);
    EXPECT_EQ(result.out, "autodoor.so: smart object\n"
                          "parts (3): all, part1, part2\n"
                          "actions (2): trans1 (matrix), trans2 (matrix)\n"
                          "commands (2): opendoor (2 lines), closedoor (2 lines)\n"
                          "positions (5): pos_in (4 slots), pos_out (4 slots), pos_in_2 (4 slots), pos_out_2 (4 "
                          "slots), pos\n"
                          "gestures (0)\n"
                          "variables (6): state_open = 0, state_passing = 0, tmp = 0, true = 1, false = 0, one = 1\n"
                          "behaviors (5): open (private), close (private), go_1_2 (private), go_2_1 (private), enter\n"
                          "state machines (0)\n"
                          "validation: 0 errors, 3 warnings (sotool validate lists them)\n");

    const auto json = nlohmann::json::parse(run("info desk.so --json").out);
    EXPECT_EQ(json["name"], "desk_with_drawers");
    EXPECT_EQ(json["counts"]["parts"], 7);
    EXPECT_EQ(json["counts"]["gestures"], 6);
    EXPECT_EQ(json["counts"]["behaviors"], 10);
    EXPECT_EQ(json["behaviors"][4]["name"], "open_1");
    EXPECT_EQ(json["behaviors"][4]["type"], "user selectable");
    EXPECT_EQ(json["validation"]["errors"], 0);
}

TEST_F(Sotool, InteractionsFollowTheState)
{
    EXPECT_EQ(run("interactions desk.so").out, "move_lamp\nopen_book\nopen_1\nopen_2\nopen_3\n");
    const auto opened = run("interactions desk.so --set open_1=1 --set lampmoved=true");
    EXPECT_EQ(opened.exit, 0);
    EXPECT_EQ(opened.out, "move_lamp_back\nopen_book\nclose_1\nopen_2\nopen_3\n");
    EXPECT_EQ(run("interactions desk.so --set=open_1=1 --set=lampmoved=true").out, opened.out);
    EXPECT_EQ(run("interactions autodoor.so").out, "enter\n");
    const auto all = run("interactions desk.so --all --set open_1=1");
    EXPECT_NE(all.out.find("open_1\tunavailable (CheckVar open_1 false fails: open_1 is 1, false is 0)\n"),
              std::string::npos)
        << all.out;
    const auto json = nlohmann::json::parse(run("interactions lift.so --json --set floor=2").out);
    const auto available = json["available"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(available.begin(), available.end(), "moveto"), available.end());
    EXPECT_EQ(std::find(available.begin(), available.end(), "moveto_2"), available.end());
    EXPECT_EQ(json["unavailable"][2]["name"], "moveto_2");
    EXPECT_EQ(json["unavailable"][2]["reason"], "CheckVar floor one fails: floor is 2, one is 1");
}

TEST_F(Sotool, InteractionsGiveEveryOpeningCheckVarThatFails)
{
    write("two.so", "VARIABLES\nlit 0\nplugged 0\nyes 1\nEND\nBEHAVIORS :\n"
                    "BEHAVIOR use\n  CheckVar lit yes\n  CheckVar plugged yes\n  SetVar lit yes\nEND\nEND\n");
    EXPECT_EQ(run("interactions two.so --all").out,
              "use\tunavailable (CheckVar lit yes fails: lit is 0, yes is 1; "
              "CheckVar plugged yes fails: plugged is 0, yes is 1)\n");
    // One holds, the other does not: still unavailable, for the one.
    EXPECT_EQ(run("interactions two.so --all --set lit=1").out,
              "use\tunavailable (CheckVar plugged yes fails: plugged is 0, yes is 1)\n");
    const auto json = nlohmann::json::parse(run("interactions two.so --json --set plugged=1").out);
    EXPECT_EQ(json["unavailable"][0]["reason"], "CheckVar lit yes fails: lit is 0, yes is 1");
    EXPECT_EQ(run("interactions two.so --set lit=1 --set plugged=yes").out, "use\n");
}

TEST_F(Sotool, InteractionsRefuseAnInvalidObject)
{
    write("bad.so", "BEHAVIORS :\nBEHAVIOR b\n  CheckVar a b\nEND\nEND\n");
    const auto result = run("interactions bad.so");
    EXPECT_EQ(result.exit, 1);
    EXPECT_EQ(result.err, "bad.so:3:12: error: CheckVar names no variable 'a'\n"
                          "bad.so:3:14: error: CheckVar names no variable 'b'\n");
    EXPECT_EQ(result.out, "");
}

}  // namespace
}  // namespace somod
