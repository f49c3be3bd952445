#include <gtest/gtest.h>

#include <set>
#include <string>

#include "somod/common/catalog.h"

namespace somod {
namespace {

// Every instruction of thesis appendix 10.1, in its order.
const std::vector<std::string> appendixInstructions = {
    "UserAddProp", "UserDelProp", "UserNumProp", "UserGoTo",  "UserGetClosest", "UserDoGest",
    "UserAttachTo", "UserDetach", "WaitVar",     "DoCmd",     "SetPos",         "SetVar",
    "InitVar",     "CheckVar",    "AddVar",      "IncVar",    "WaitUserProp",   "Private",
    "ObjectControl", "UseIndex",  "DoBh",        "If",        "ElseIf",         "Else",
    "EndIf",       "Pause",       "VrClue",      "PythonFunc"};

TEST(Catalog, HoldsEveryAppendixInstructionInOrder)
{
    const auto instructions = Catalog::instance().instructions();
    ASSERT_EQ(instructions.size(), appendixInstructions.size());
    for (std::size_t i = 0; i < instructions.size(); ++i) {
        EXPECT_EQ(instructions[i].name, appendixInstructions[i]);
        EXPECT_EQ(static_cast<std::size_t>(instructions[i].op), i);
        EXPECT_FALSE(instructions[i].help.empty()) << instructions[i].name;
    }
}

TEST(Catalog, LongInstructionsAreThoseOfThesisSection53)
{
    std::set<std::string> longOnes;
    for (const auto& spec : Catalog::instance().instructions())
        if (spec.isLong)
            longOnes.insert(std::string(spec.name));
    EXPECT_EQ(longOnes, (std::set<std::string>{"UserGoTo", "UserDoGest", "WaitVar", "DoCmd", "WaitUserProp", "Pause"}));
}

TEST(Catalog, UserInstructionsAreThoseNamedUser)
{
    for (const auto& spec : Catalog::instance().instructions())
        EXPECT_EQ(spec.user, spec.name.starts_with("User")) << spec.name;
}

TEST(Catalog, UseIndexAffectsTheInstructionsItsHelpNames)
{
    std::set<std::string> indexed;
    for (const auto& spec : Catalog::instance().instructions())
        if (spec.indexed)
            indexed.insert(std::string(spec.name));
    EXPECT_EQ(indexed, (std::set<std::string>{"UserGoTo", "UserGetClosest", "UserDoGest", "WaitVar", "UserAttachTo",
                                              "DoCmd", "SetPos", "SetVar", "CheckVar", "AddVar", "DoBh", "If",
                                              "ElseIf"}));
}

TEST(Catalog, ParameterKindsFollowTheAppendix)
{
    const auto& catalog = Catalog::instance();
    const auto& closest = catalog.spec(Op::UserGetClosest);
    ASSERT_EQ(closest.params.size(), 3u);
    EXPECT_EQ(closest.params[0].kind, ParamKind::Position);
    EXPECT_TRUE(closest.params[0].returnValue);
    EXPECT_EQ(closest.params[1].kind, ParamKind::Variable);
    EXPECT_TRUE(closest.params[1].returnValue);
    EXPECT_EQ(closest.params[2].kind, ParamKind::PositionList);
    EXPECT_TRUE(closest.lastTakesRestOfLine());

    const auto& gesture = catalog.spec(Op::UserDoGest);
    EXPECT_EQ(gesture.minArity(), 1u);
    EXPECT_EQ(gesture.maxArity(), 2u);
    EXPECT_EQ(gesture.params[1].kind, ParamKind::Hand);

    EXPECT_EQ(catalog.spec(Op::IncVar).params[1].kind, ParamKind::Value);
    EXPECT_EQ(catalog.spec(Op::SetVar).params[1].kind, ParamKind::Variable);
    EXPECT_EQ(catalog.spec(Op::DoCmd).params[0].kind, ParamKind::Command);
    EXPECT_EQ(catalog.spec(Op::DoBh).params[0].kind, ParamKind::Behavior);
    EXPECT_EQ(catalog.spec(Op::UserAttachTo).params[0].kind, ParamKind::Part);
    EXPECT_EQ(catalog.spec(Op::VrClue).params[0].kind, ParamKind::Gesture);
    EXPECT_EQ(catalog.spec(Op::PythonFunc).params[0].kind, ParamKind::Text);
    EXPECT_EQ(catalog.spec(Op::Else).maxArity(), 0u);
}

TEST(Catalog, EachParameterKindNamesItsFeatureKind)
{
    const std::pair<ParamKind, std::optional<FeatureKind>> expected[] = {
        {ParamKind::Variable, FeatureKind::Variable}, {ParamKind::Value, std::nullopt},
        {ParamKind::Position, FeatureKind::Position}, {ParamKind::PositionList, FeatureKind::Position},
        {ParamKind::Gesture, FeatureKind::Gesture},   {ParamKind::Hand, std::nullopt},
        {ParamKind::Part, FeatureKind::Part},         {ParamKind::Command, FeatureKind::Command},
        {ParamKind::Behavior, FeatureKind::Behavior}, {ParamKind::Text, std::nullopt},
    };
    for (const auto& [param, feature] : expected)
        EXPECT_EQ(namedFeature(param), feature) << toString(param);
    // A kind's name for people is not its word in instructions.def.
    EXPECT_EQ(toString(ParamKind::Value), "number");
    EXPECT_EQ(toString(ParamKind::PositionList), "position list");
    // Actions and state machines are never named by a plan.
    for (const auto& spec : Catalog::instance().instructions())
        for (const auto& param : spec.params)
            EXPECT_TRUE(namedFeature(param.kind) != FeatureKind::Action &&
                        namedFeature(param.kind) != FeatureKind::StateMachine)
                << spec.name;
}

TEST(Catalog, FindsByExactNameAndSuggestsByCase)
{
    const auto& catalog = Catalog::instance();
    ASSERT_NE(catalog.find("DoCmd"), nullptr);
    EXPECT_EQ(catalog.find("DoCmd")->op, Op::DoCmd);
    EXPECT_EQ(catalog.find("docmd"), nullptr);
    ASSERT_NE(catalog.findIgnoringCase("UserGoto"), nullptr);
    EXPECT_EQ(catalog.findIgnoringCase("UserGoto")->name, "UserGoTo");
    EXPECT_EQ(catalog.find("Jump"), nullptr);
}

}  // namespace
}  // namespace somod
