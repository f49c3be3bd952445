// PythonFunc as users meet it (docs/aglib.md, "PythonFunc"): `sotool play --trust` and `sotool
// script --trust` run the desk's PythonFuncs; without --trust each is skipped and reported.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "runsotool.h"

namespace somod {
namespace {

using Json = nlohmann::json;

const auto scenarios = test::sourceDir() / "tests" / "scenarios";

class PythonFuncs : public test::TestFolder {
protected:
    test::Outcome sotool(const std::string& arguments) const { return test::runSotool(folder, arguments); }
};

std::string quoted(const std::filesystem::path& file)
{
    return "'" + file.string() + "'";
}

const std::string skipped = "sotool: desk: PythonFunc '1 / 0' skipped: the file is not trusted\n"
                            "sotool: desk: PythonFunc 'while True: pass' skipped: the file is not trusted\n"
                            "sotool: desk: PythonFunc 'print(voname(sogetcur()), 'open_1 is', "
                            "sogetvar(sogetcur(), -1, 'open_1'))' skipped: the file is not trusted\n";

TEST_F(PythonFuncs, UntrustedInPlayAreSkippedAndReported)
{
    const auto result = sotool("play --actor kinematic " + quoted(scenarios / "python_desk.json"));
    EXPECT_EQ(result.exit, 0);
    EXPECT_EQ(result.err, skipped);
    EXPECT_EQ(result.out, test::readText(scenarios / "python_desk.expected.json"));
}

// Trusted: the call that raises and the one that never ends fail their requests with why, the
// rest goes on, and what a PythonFunc prints goes to standard error (standard output is the state's).
TEST_F(PythonFuncs, TrustedInPlayRunFailOrAreStoppedByTheBudget)
{
    const auto result = sotool("play --actor kinematic --trust " + quoted(scenarios / "python_desk.json"));
    EXPECT_EQ(result.exit, 0);
    EXPECT_EQ(result.err, "desk open_1 is 1.0\n");
    const auto state = Json::parse(result.out);
    const auto& requests = state["requests"];
    ASSERT_EQ(requests.size(), 4u);
    EXPECT_EQ(requests[0]["status"], "failed");
    EXPECT_EQ(requests[0]["reason"], "ZeroDivisionError: division by zero");
    EXPECT_EQ(requests[1]["status"], "failed");
    EXPECT_EQ(requests[1]["reason"], "PythonFunc ran over its 100 ms budget");
    EXPECT_EQ(requests[2]["status"], "done");
    EXPECT_EQ(requests[3]["status"], "done");
    EXPECT_EQ(state["objects"]["desk"]["variables"]["open_3"], 0.0);  // neither went past its PythonFunc
}

TEST_F(PythonFuncs, TrustedInAScriptRunInItsWorld)
{
    const auto script = quoted(scenarios / "python_desk.py");
    const auto trusted = sotool("script --trust " + script);
    EXPECT_EQ(trusted.exit, 0);
    EXPECT_EQ(trusted.out, "desk open_1 is 1.0\nsogetcur 1\n");
    EXPECT_EQ(trusted.err, "");
    const auto untrusted = sotool("script " + script);
    EXPECT_EQ(untrusted.exit, 0);
    EXPECT_EQ(untrusted.out, "sogetcur -1\n");
    EXPECT_EQ(untrusted.err, "sotool: desk: PythonFunc 'print(voname(sogetcur()), 'open_1 is', "
                             "sogetvar(sogetcur(), -1, 'open_1'))' skipped: the file is not trusted\n");
}

}  // namespace
}  // namespace somod
