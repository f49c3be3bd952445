// Every diagnostic of the validator says which element it is about (kind, index,
// instruction, argument), and one that cites another place says which element that is and
// where its text cites it: the modeler names elements from these, never from the English.
#include <gtest/gtest.h>

#include <algorithm>

#include "somod/common/references.h"
#include "somod/common/validator.h"
#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {

void PrintTo(const Subject& s, std::ostream* out)
{
    *out << toString(s.kind) << ' ' << s.index << " instruction " << s.instruction << " argument " << s.argument;
}

namespace {

int behaviorIndex(const SmartObject& object, const std::string& name)
{
    const auto& behaviors = object.behaviors;
    const auto it = std::find_if(behaviors.begin(), behaviors.end(), [&](const Behavior& b) { return b.name == name; });
    EXPECT_NE(it, behaviors.end()) << name;
    return static_cast<int>(it - behaviors.begin());
}

// The one diagnostic whose message starts with `start`.
const Diagnostic& find(const std::vector<Diagnostic>& diagnostics, const std::string& start)
{
    const auto it = std::find_if(diagnostics.begin(), diagnostics.end(),
                                 [&](const Diagnostic& d) { return d.message.starts_with(start); });
    if (it == diagnostics.end())
        throw std::runtime_error("no diagnostic starts with " + start + ": " +
                                 testing::PrintToString(test::toStrings(diagnostics)));
    return *it;
}

std::string cited(const Diagnostic& d)
{
    return d.message.substr(d.citation.offset, d.citation.length);
}

SmartObject deskWith(const std::string& from, const std::string& to)
{
    auto text = test::readText(test::templatePath("desk"));
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    auto result = LegacyFormat().read(text, "desk.so");
    EXPECT_TRUE(result.ok());
    return result.ok() ? std::move(*result.object) : SmartObject{};
}

std::vector<Diagnostic> validateFixture(const std::string& name, SmartObject& object)
{
    object = test::readObject(test::sourceDir() / "tests" / "invalid" / name);
    return validate(object, name);
}

TEST(DiagnosticSubject, ADuplicateNameIsAboutTheSecondAndCitesTheFirst)
{
    const auto object = deskWith("BEHAVIOR close_3", "BEHAVIOR open_2");
    const auto diagnostics = validate(object, "desk.so");
    const auto& d = find(diagnostics, "duplicate behavior name 'open_2'");
    EXPECT_EQ(d.toString(), "desk.so:230:10: error: duplicate behavior name 'open_2'; the first is on line 203");
    const int first = behaviorIndex(object, "open_2");
    EXPECT_EQ(d.subject, (Subject{FeatureKind::Behavior, static_cast<int>(object.behaviors.size()) - 1}));
    EXPECT_EQ(d.related, (Subject{FeatureKind::Behavior, first}));
    EXPECT_EQ(cited(d), "on line 203");
}

TEST(DiagnosticSubject, ABadReferenceInAPlanIsAboutItsArgument)
{
    const auto object = deskWith("DoCmd         open_1", "DoCmd         open_4");
    const auto diagnostics = validate(object, "desk.so");
    const auto& d = find(diagnostics, "DoCmd names no command 'open_4'");
    EXPECT_EQ(d.toString(), "desk.so:191:19: error: DoCmd names no command 'open_4'");
    const int behavior = behaviorIndex(object, "open_1");
    const auto& plan = object.behaviors[static_cast<std::size_t>(behavior)].plan;
    const auto instruction =
        std::find_if(plan.begin(), plan.end(), [](const Instruction& i) { return i.name == "DoCmd"; });
    ASSERT_NE(instruction, plan.end());
    EXPECT_EQ(d.subject, (Subject{FeatureKind::Behavior, behavior, static_cast<int>(instruction - plan.begin()), 0}));
    EXPECT_FALSE(d.related.known());
    EXPECT_EQ(d.citation.length, 0u);
    // The command it no longer runs is warned about as itself.
    const auto& unused = find(diagnostics, "command 'open_1' is never run");
    EXPECT_EQ(unused.subject.kind, FeatureKind::Command);
    EXPECT_EQ(object.commands[static_cast<std::size_t>(unused.subject.index)].name, "open_1");
    EXPECT_EQ(unused.subject.instruction, -1);
}

TEST(DiagnosticSubject, ASecondElseCitesItsIf)
{
    SmartObject object;
    const auto diagnostics = validateFixture("24-second-else.so", object);
    const auto& d = find(diagnostics, "a second Else");
    EXPECT_EQ(d.subject, (Subject{FeatureKind::Behavior, 0, 6}));
    EXPECT_EQ(d.related, (Subject{FeatureKind::Behavior, 0, 0}));
    EXPECT_EQ(object.behaviors[0].plan[0].name, "If");
    EXPECT_EQ(cited(d), "line 33");
}

TEST(DiagnosticSubject, ACallThatLeadsToAUserCitesTheUserInstructionInAnotherBehavior)
{
    SmartObject object;
    const auto diagnostics = validateFixture("31-objectcontrol-leads-to-user.so", object);
    const auto& d = find(diagnostics, "object control behavior 'open_1' calls 'step'");
    const int caller = behaviorIndex(object, "open_1");
    const int walk = behaviorIndex(object, "walk");
    const auto& plan = object.behaviors[static_cast<std::size_t>(caller)].plan;
    EXPECT_EQ(d.subject, (Subject{FeatureKind::Behavior, caller, static_cast<int>(plan.size()) - 1}));
    EXPECT_EQ(plan.back().name, "DoBh");
    EXPECT_EQ(d.related, (Subject{FeatureKind::Behavior, walk, 1}));
    EXPECT_EQ(object.behaviors[static_cast<std::size_t>(walk)].plan[1].name, "UserGoTo");
    EXPECT_EQ(cited(d), "line 52");
}

// Each fixture's diagnostics name an element that exists; a citation cites a line of an
// element that exists.
TEST(DiagnosticSubject, EveryDiagnosticOfTheInvalidFixturesNamesAnExistingElement)
{
    const auto exists = [](const SmartObject& object, const Subject& s) {
        if (!s.known() || static_cast<std::size_t>(s.index) >= featureCount(object, s.kind))
            return false;
        if (s.instruction < 0)
            return s.argument < 0;
        const auto& plan = object.behaviors[static_cast<std::size_t>(s.index)].plan;
        return s.kind == FeatureKind::Behavior && static_cast<std::size_t>(s.instruction) < plan.size() &&
               s.argument < static_cast<int>(plan[static_cast<std::size_t>(s.instruction)].args.size());
    };
    std::size_t files = 0, citations = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / "tests" / "invalid")) {
        if (entry.path().extension() != ".so")
            continue;
        ++files;
        SmartObject object;
        const auto name = entry.path().filename().string();
        for (const auto& d : validateFixture(name, object)) {
            EXPECT_TRUE(exists(object, d.subject)) << d.toString() << ": " << testing::PrintToString(d.subject);
            if (d.citation.length == 0) {
                EXPECT_FALSE(d.related.known()) << d.toString();
                continue;
            }
            ++citations;
            EXPECT_TRUE(exists(object, d.related)) << d.toString();
            EXPECT_TRUE(cited(d).starts_with("line ") || cited(d).starts_with("on line ")) << d.toString();
        }
    }
    EXPECT_GE(files, 60u);
    EXPECT_GE(citations, 12u);  // duplicates, markers, blocks, UseIndex, calls
}

}  // namespace
}  // namespace somod
