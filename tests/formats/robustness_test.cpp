// Bad input never crashes, hangs or allocates without bound: truncations, garbage, deep
// nesting, huge counts and absurd numbers (the fuzz targets explore further).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "somod/common/validator.h"
#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {
namespace {

const LegacyFormat legacy;

// Whatever a read gives, the rest of the pipeline must cope with it: validation runs, and a
// model that was read writes back to the same model.
void exercise(const std::string& bytes)
{
    const auto result = legacy.read(bytes, "fuzz.so");
    ASSERT_EQ(result.ok(), !hasErrors(result.diagnostics));
    if (!result.ok())
        return;
    (void)validate(*result.object, "fuzz.so");
    const auto written = legacy.write(*result.object, "fuzz.so");
    if (!written.ok())
        return;  // e.g. a name the reader took but the writer cannot write back; reported as an error
    const auto back = legacy.read(written.bytes, "fuzz.so");
    ASSERT_TRUE(back.ok()) << test::toStrings(back.diagnostics)[0] << "\n" << written.bytes;
    EXPECT_TRUE(*back.object == *result.object);
}

TEST(Robustness, EveryTruncationOfTheTemplatesIsAnErrorUntilTheFinalEnd)
{
    for (const auto& name : test::appendixObjects) {
        const auto text = test::readText(test::templatePath(name));
        const auto finalEnd = text.rfind("END # of file");
        ASSERT_NE(finalEnd, std::string::npos);
        for (std::size_t length = 0; length < text.size(); ++length) {
            const auto result = legacy.read(text.substr(0, length), name + ".so");
            if (length < finalEnd + 3)
                ASSERT_FALSE(result.ok()) << name << " cut after " << length << " bytes reads as valid";
            else
                ASSERT_TRUE(result.ok()) << name << " cut after " << length << " bytes";
        }
    }
}

// What the fuzz target once found stays found: each input in tests/fuzz/regressions/so
// broke the pipeline before its fix.
TEST(Robustness, FuzzFindingsGoThroughThePipeline)
{
    const auto folder = test::sourceDir() / "tests" / "fuzz" / "regressions" / "so";
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        SCOPED_TRACE(entry.path().string());
        exercise(test::readText(entry.path()));
        ++count;
    }
    EXPECT_GE(count, 2u);
}

TEST(Robustness, RandomBytesGiveErrorsNotCrashes)
{
    std::mt19937 random(20261212);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int round = 0; round < 300; ++round) {
        std::string bytes(static_cast<std::size_t>(byte(random) * 8), '\0');
        for (auto& c : bytes)
            c = static_cast<char>(byte(random));
        exercise(bytes);
    }
}

TEST(Robustness, MutatedTemplatesNeverBreakTheReaderOrTheRoundTrip)
{
    std::mt19937 random(42);
    const std::string alphabet = "\n\t #-.,:0123456789eEabEND_BEHAVIORPARTS";
    for (const auto& name : test::appendixObjects) {
        const auto text = test::readText(test::templatePath(name));
        for (int round = 0; round < 400; ++round) {
            auto mutated = text;
            const int edits = 1 + round % 4;
            for (int e = 0; e < edits; ++e) {
                const auto at = std::uniform_int_distribution<std::size_t>(0, mutated.size() - 1)(random);
                const char c = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(random)];
                switch (round % 3) {
                case 0: mutated[at] = c; break;
                case 1: mutated.insert(mutated.begin() + static_cast<std::ptrdiff_t>(at), c); break;
                default: mutated.erase(at, 1 + at % 7); break;
                }
            }
            exercise(mutated);
        }
    }
}

TEST(Robustness, TwentyThousandNestedIfBlocks)
{
    std::string text = "VARIABLES\na 1\nEND\nBEHAVIORS :\nBEHAVIOR deep\n";
    for (int i = 0; i < 20000; ++i)
        text += "If a a\n";
    text += "Pause\n";
    for (int i = 0; i < 20000; ++i)
        text += "EndIf\n";
    text += "END\nEND\n";
    const auto result = legacy.read(text, "deep.so");
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.object->behaviors[0].plan.size(), 40001u);
    EXPECT_EQ(validate(*result.object, "deep.so").size(), 0u);

    // Unclosed, they are reported, and the report stops at the error limit.
    const auto unclosed = text.substr(0, text.find("EndIf")) + "END\nEND\n";
    const auto open = legacy.read(unclosed, "deep.so");
    ASSERT_TRUE(open.ok());
    const auto diagnostics = validate(*open.object, "deep.so");
    EXPECT_EQ(diagnostics.size(), 201u);  // 200 errors and the note that says it stopped
    EXPECT_EQ(diagnostics.back().message, "too many errors (200); stopping here");
}

TEST(Robustness, AMillionBehaviors)
{
    std::string text = "BEHAVIORS :\n";
    text.reserve(30'000'000);
    for (int i = 0; i < 1'000'000; ++i) {
        text += "BEHAVIOR b";
        text += std::to_string(i);
        text += "\n  Pause\nEND\n";
    }
    text += "END\n";
    const auto result = legacy.read(text, "many.so");
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.object->behaviors.size(), 1'000'000u);
    EXPECT_TRUE(validate(*result.object, "many.so").empty());
}

TEST(Robustness, DeepCallChainsAndLongCyclesAreAnalysedWithoutRecursion)
{
    constexpr int count = 100'000;
    std::string text = "BEHAVIORS :\n";
    for (int i = 0; i < count; ++i)
        text += "BEHAVIOR b" + std::to_string(i) + "\n  DoBh b" + std::to_string((i + 1) % count) + "\nEND\n";
    text += "END\n";
    const auto result = legacy.read(text, "cycle.so");
    ASSERT_TRUE(result.ok());
    const auto diagnostics = validate(*result.object, "cycle.so");
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].toString(),
              "cycle.so:3:3: error: behaviors 'b0' -> 'b1' -> 'b2' -> 'b3' -> 'b4' -> 'b5' -> 'b6' -> 'b7' -> ... "
              "(99992 more) -> 'b0' call each other with no long instruction between the calls: they would loop "
              "forever within one frame");
}

TEST(Robustness, AbsurdNumbersAreRefusedPlainly)
{
    const auto result = legacy.read("VARIABLES\nhuge 1e999\ntiny -1e-999\nnan nan\nEND\nEND\n", "n.so");
    EXPECT_EQ(test::toStrings(result.diagnostics),
              (std::vector<std::string>{
                  "n.so:2:6: error: the number '1e999' for the value of variable 'huge' is out of range",
                  "n.so:3:6: error: the number '-1e-999' for the value of variable 'tiny' is out of range",
                  "n.so:4:5: error: expected a number for the value of variable 'nan', found 'nan'"}));
}

TEST(Robustness, AHugeLineIsOneError)
{
    const std::string text(10'000'000, 'a');
    const auto result = legacy.read(text, "line.so");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics.size(), 2u);  // not a section; no final END
}

}  // namespace
}  // namespace somod
