#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "somod/common/numbers.h"
#include "somod/formats/jsonformat.h"
#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod::test {
namespace {

std::filesystem::path goldenJson(const std::string& name)
{
    return sourceDir() / "tests" / "golden" / (name + ".json");
}

ReadResult readJson(std::string_view text)
{
    return JsonFormat().read(text, "t.json");
}

std::vector<std::string> diagnosticsOf(std::string_view text)
{
    return toStrings(readJson(text).diagnostics);
}

std::string writeJson(const SmartObject& object)
{
    auto result = JsonFormat().write(object, "t.json");
    EXPECT_TRUE(result.diagnostics.empty()) << ::testing::PrintToString(toStrings(result.diagnostics));
    return result.bytes;
}

SmartObject readJsonObject(std::string_view text)
{
    auto result = readJson(text);
    EXPECT_TRUE(result.ok()) << ::testing::PrintToString(toStrings(result.diagnostics));
    return result.ok() ? std::move(*result.object) : SmartObject{};
}

// The text that starts at `where` (line and column in code points), up to the line's end.
std::string lineFrom(std::string_view text, SourceLocation where)
{
    std::size_t offset = 0;
    for (std::uint32_t line = 1; line < where.line && offset < text.size(); ++line)
        offset = text.find('\n', offset) + 1;
    for (std::uint32_t column = 1; column < where.column && offset < text.size(); ++column)
        do
            ++offset;
        while (offset < text.size() && (static_cast<unsigned char>(text[offset]) & 0xC0) == 0x80);
    return std::string(text.substr(offset, text.find('\n', offset) - offset));
}

// Says whether the value written at `where` is the string `value`.
::testing::AssertionResult startsWithString(std::string_view text, SourceLocation where, const std::string& value)
{
    const auto found = lineFrom(text, where);
    if (where.known() && found.rfind("\"" + value + "\"", 0) == 0)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << where.line << ":" << where.column << " holds " << found
                                         << ", not \"" << value << "\"";
}

constexpr std::string_view head = R"({"format": "somod", "version": 1, )";

// ---------------------------------------------------------------- golden files and round trips

TEST(JsonFormat, TemplatesWriteTheGoldenFiles)
{
    for (const auto& name : appendixObjects) {
        SCOPED_TRACE(name);
        const auto json = writeJson(readObject(templatePath(name)));
        EXPECT_EQ(json, readText(goldenJson(name)));
        ASSERT_FALSE(json.empty());
        EXPECT_EQ(json.back(), '\n');
    }
}

TEST(JsonFormat, JsonReadGivesTheLegacyModel)
{
    for (const auto& name : appendixObjects) {
        SCOPED_TRACE(name);
        const auto legacy = readObject(templatePath(name));
        const auto result = readJson(writeJson(legacy));
        EXPECT_TRUE(result.diagnostics.empty()) << ::testing::PrintToString(toStrings(result.diagnostics));
        ASSERT_TRUE(result.ok());
        EXPECT_TRUE(*result.object == legacy);
        EXPECT_FALSE(result.object->behaviors.empty());
    }
}

TEST(JsonFormat, WriteReadWriteGivesTheSameBytes)
{
    for (const auto& name : appendixObjects) {
        SCOPED_TRACE(name);
        const auto golden = readText(goldenJson(name));
        const auto once = writeJson(readJsonObject(golden));
        EXPECT_EQ(once, golden);
        EXPECT_EQ(writeJson(readJsonObject(once)), golden);
    }
}

TEST(JsonFormat, SoToJsonToSoToJsonGivesTheSameJson)
{
    for (const auto& name : appendixObjects) {
        SCOPED_TRACE(name);
        const auto json = writeJson(readObject(templatePath(name)));
        const auto so = LegacyFormat().write(readJsonObject(json), name + ".so");
        ASSERT_TRUE(so.ok()) << ::testing::PrintToString(toStrings(so.diagnostics));
        const auto again = LegacyFormat().read(so.bytes, name + ".so");
        ASSERT_TRUE(again.ok()) << ::testing::PrintToString(toStrings(again.diagnostics));
        EXPECT_EQ(writeJson(*again.object), json);
    }
}

// ---------------------------------------------------------------- locations

TEST(JsonFormat, LocationsInTheGoldenDeskAreExact)
{
    const auto text = readText(goldenJson("desk"));
    const auto desk = readJsonObject(text);
    ASSERT_EQ(desk.behaviors.size(), 10u);
    const auto& close3 = desk.behaviors[9];
    ASSERT_EQ(close3.name, "close_3");
    EXPECT_EQ(close3.location.line, 159u);
    EXPECT_EQ(close3.location.column, 15u);
    const auto& gesture = close3.plan[3];  // ["UserDoGest", "gest3close", "RightHand"]
    ASSERT_EQ(gesture.name, "UserDoGest");
    EXPECT_EQ(gesture.location.line, 164u);
    EXPECT_EQ(gesture.location.column, 10u);
    ASSERT_EQ(gesture.args.size(), 2u);
    EXPECT_EQ(gesture.args[0].location.line, 164u);
    EXPECT_EQ(gesture.args[0].location.column, 24u);
    EXPECT_EQ(gesture.args[1].location.column, 38u);

    const auto& command = desk.commands[5];  // close_3 open_door door 1 0 0.05
    EXPECT_EQ(command.location.line, 29u);
    EXPECT_EQ(command.location.column, 14u);
    EXPECT_EQ(command.actionLocation.column, 35u);
    EXPECT_EQ(command.partLocation.column, 56u);
    EXPECT_EQ(command.incLocation.column, 91u);
    EXPECT_EQ(desk.description.intentLocation.line, 6u);
    EXPECT_EQ(desk.description.intentLocation.column, 15u);
    EXPECT_EQ(desk.actions[0].dataLocation.line, 18u);  // the '[' of the matrix
    EXPECT_EQ(desk.actions[0].dataLocation.column, 55u);
    EXPECT_EQ(desk.gestures[1].handShapeLocation.line, 43u);
    EXPECT_EQ(desk.gestures[1].handShapeLocation.column, 37u);
    EXPECT_EQ(desk.gestures[1].algorithmLocation.column, 64u);
    EXPECT_EQ(desk.gestures[1].partLocation.column, 88u);
}

TEST(JsonFormat, EveryLocationPointsAtItsValue)
{
    for (const auto& name : appendixObjects) {
        SCOPED_TRACE(name);
        const auto text = readText(goldenJson(name));
        const auto object = readJsonObject(text);
        for (const auto& part : object.parts) {
            EXPECT_TRUE(startsWithString(text, part.location, part.name));
            EXPECT_TRUE(startsWithString(text, part.fileLocation, part.file));
            if (!part.matrix.isIdentity()) {
                EXPECT_EQ(lineFrom(text, part.matrixLocation).substr(0, 2), "[[");
            }
        }
        for (const auto& action : object.actions)
            EXPECT_TRUE(startsWithString(text, action.location, action.name));
        for (const auto& command : object.commands) {
            EXPECT_TRUE(startsWithString(text, command.location, command.name));
            EXPECT_TRUE(startsWithString(text, command.actionLocation, command.action));
            EXPECT_TRUE(startsWithString(text, command.partLocation, command.part));
            EXPECT_EQ(lineFrom(text, command.incLocation).rfind(formatShortestNumber(command.inc), 0), 0u);
        }
        for (const auto& position : object.positions)
            EXPECT_TRUE(startsWithString(text, position.location, position.name));
        for (const auto& gesture : object.gestures) {
            EXPECT_TRUE(startsWithString(text, gesture.location, gesture.name));
            EXPECT_TRUE(startsWithString(text, gesture.handShapeLocation, gesture.handShape));
            EXPECT_TRUE(startsWithString(text, gesture.algorithmLocation, gesture.algorithm));
        }
        for (const auto& variable : object.variables)
            EXPECT_TRUE(startsWithString(text, variable.location, variable.name));
        for (const auto& behavior : object.behaviors) {
            EXPECT_TRUE(startsWithString(text, behavior.location, behavior.name));
            for (const auto& instruction : behavior.plan) {
                EXPECT_TRUE(startsWithString(text, instruction.location, instruction.name));
                for (const auto& arg : instruction.args) {
                    const auto parsed = parseNumber(arg.text);
                    if (parsed.ok() && lineFrom(text, arg.location).front() != '"')
                        EXPECT_EQ(lineFrom(text, arg.location).rfind(formatShortestNumber(parsed.value), 0), 0u);
                    else
                        EXPECT_TRUE(startsWithString(text, arg.location, arg.text));
                }
            }
        }
    }
}

TEST(JsonFormat, ColumnsCountCodePointsAndTabsAsOne)
{
    const auto object = readJsonObject("{\"format\": \"somod\", \"version\": 1,\n"
                                       "\"variables\": [{\"name\": \"\xC3\xA9t\xC3\xA9\", \"value\": 1},\t{\"name\": \"x\",\n"
                                       "\"value\": 2}],\n"
                                       "\"behaviors\": [{\"name\": \"b\", \"plan\": [[\"IncVar\", \"x\",\n"
                                       "3], [\n"
                                       "\"Else\"]]}]}\n");
    ASSERT_EQ(object.variables.size(), 2u);
    const auto at = [](SourceLocation l) { return std::to_string(l.line) + ":" + std::to_string(l.column); };
    EXPECT_EQ(at(object.variables[0].location), "2:24");
    EXPECT_EQ(at(object.variables[1].location), "2:53");  // after 'été' and a tab
    ASSERT_EQ(object.behaviors.size(), 1u);
    const auto& plan = object.behaviors[0].plan;
    ASSERT_EQ(plan.size(), 2u);
    EXPECT_EQ(at(object.behaviors[0].location), "4:24");
    EXPECT_EQ(at(plan[0].location), "4:39");
    EXPECT_EQ(at(plan[0].args[0].location), "4:49");
    EXPECT_EQ(at(plan[0].args[1].location), "5:1");  // a number at the start of a line
    EXPECT_EQ(plan[0].args[1].text, "3.00");
    EXPECT_EQ(at(plan[1].location), "6:1");
}

TEST(JsonFormat, DiagnosticsPointAtTrueNullAndBraces)
{
    EXPECT_EQ(diagnosticsOf("{\"format\": \"somod\", \"version\": 1, \"behaviors\": [{\"name\": \"\xC3\xA9\", \"plan\": [\n"
                            "  [\"IncVar\", \"\xC3\xA9\", true], [\"IncVar\", \"v\", null],\n"
                            "{\"x\": 1}]}]}"),
              (std::vector<std::string>{
                  "t.json:2:19: error: IncVar: parameter value must be a string or a number, found true",
                  "t.json:2:42: error: IncVar: parameter value must be a string or a number, found null",
                  "t.json:3:1: error: instruction 3 of behavior '\xC3\xA9' must be an array [\"Name\", arguments...], "
                  "found an object",
              }));
}

// ---------------------------------------------------------------- malformed input

struct Malformed {
    const char* what;
    std::string input;
    std::vector<std::string> expected;
};

TEST(JsonFormat, MalformedInputGivesExactDiagnostics)
{
    const std::string h(head);
    const std::vector<Malformed> cases = {
        {"empty file", "", {"t.json:1:1: error: the file is empty; a somod JSON file holds one object: {\"format\": \"somod\", \"version\": 1, ...}"}},
        {"only spaces", " \n  ", {"t.json:1:1: error: the file is empty; a somod JSON file holds one object: {\"format\": \"somod\", \"version\": 1, ...}"}},
        {"top level not an object", "[1, 2]", {"t.json:1:1: error: the file holds an array, not an object; a somod JSON file holds one object: {\"format\": \"somod\", \"version\": 1, ...}"}},
        {"syntax error", R"({"format": "somod", "version": 1 x})", {"t.json:1:34: error: invalid JSON: expected ',' or '}' after an object member, found 'x'"}},
        {"missing comma on a later line", h + "\n  \"parts\": [\n    {\"name\": \"a\", \"file\": \"a.iv\"}\n    {\"name\": \"b\"}]}",
         {"t.json:4:5: error: invalid JSON: expected ',' or ']' after an array element, found '{'"}},
        {"truncated file", h + R"("parts": [{"name": "desk", )", {"t.json:1:61: error: invalid JSON: expected a key in double quotes after ',', found the end of the file; the file may be truncated"}},
        {"truncated string", h + R"("parts": [{"name": "des)", {"t.json:1:54: error: invalid JSON: the string that starts here has no closing quote; the file may be truncated"}},
        {"truncated after a newline", h + "\"parts\": [\n\n", {"t.json:1:45: error: invalid JSON: expected a value or ']', found the end of the file; the file may be truncated"}},
        {"trailing comma", h + R"("parts": [],})", {"t.json:1:47: error: invalid JSON: expected a key in double quotes after ',', found '}'; JSON allows no ',' before '}'"}},
        {"trailing comma after a number", R"({"format": "somod", "version": 1,})", {"t.json:1:34: error: invalid JSON: expected a key in double quotes after ',', found '}'; JSON allows no ',' before '}'"}},
        {"trailing comma in a vector", h + R"("positions": [{"name": "p", "point": [1, 2,], "direction": [1, 0, 0]}]})", {"t.json:1:78: error: invalid JSON: expected a value after ',', found ']'; JSON allows no ',' before ']'"}},
        {"unquoted key", R"({format: "somod"})", {"t.json:1:2: error: invalid JSON: expected a key in double quotes or '}', found 'format'"}},
        {"line break in a string", h + "\"description\": {\"name\": \"two\nlines\"}}", {"t.json:1:63: error: invalid JSON: a string holds the control character U+000A (LF) as it is; write it as \\u000A or \\n"}},
        {"unknown escape", h + R"("description": {"name": "a\qb"}})", {"t.json:1:61: error: invalid JSON: unknown escape '\\q' in a string; JSON knows \\\" \\\\ \\/ \\b \\f \\n \\r \\t and \\uXXXX"}},
        {"text after the end", R"({"format": "somod", "version": 1} x)", {"t.json:1:35: error: invalid JSON: found 'x' after the end of the top-level value; nothing may follow it"}},
        {"NUL byte after the end", std::string(R"({"format": "somod", "version": 1})") + '\0' + "{}", {"t.json:1:34: error: invalid JSON: found a NUL byte (0x00) after the end of the top-level value; nothing may follow it"}},
        {"invalid UTF-8 in a string", h + "\"parts\": [{\"name\": \"d\xFFsk\", \"file\": \"a.iv\"}]}", {"t.json:1:56: error: invalid UTF-8 (byte 0xFF) in a string; a JSON file must be UTF-8 text"}},
        {"truncated UTF-8 sequence", h + "\"parts\": [{\"name\": \"d\xC3\", \"file\": \"a.iv\"}]}", {"t.json:1:56: error: invalid UTF-8 (byte 0xC3) in a string; a JSON file must be UTF-8 text"}},
        {"invalid UTF-8 outside strings", "\xEF\xBB\xBF{\xFE}", {"t.json:1:2: error: invalid UTF-8 (byte 0xFE); a JSON file must be UTF-8 text"}},
        {"wrong format tag", R"({"format": "tiled", "version": 1})", {"t.json:1:12: error: this is not a somod file: its format is 'tiled', not 'somod'"}},
        {"no format tag", R"({"version": 1, "parts": []})", {"t.json:1:1: error: this is not a somod file: it has no \"format\": \"somod\""}},
        {"newer version", R"({"format": "somod", "version": 2, "parts": 7})", {"t.json:1:32: error: made by a newer somod (format version 2); this one reads version 1"}},
        {"fractional version", R"({"format": "somod", "version": 1.5})", {"t.json:1:32: error: 'version' must be a whole number, found the number 1.5"}},
        {"no version", R"({"format": "somod"})", {"t.json:1:1: error: the file has no 'version'; a somod file says \"version\": 1"}},
        {"missing name", h + R"("parts": [{"file": "a.iv"}]})", {"t.json:1:45: error: part 1 lacks name, which is required"}},
        {"missing gesture members", h + R"("gestures": [{"name": "g", "part": "p"}]})", {"t.json:1:48: error: gesture 'g' lacks hand_shape, algorithm, follow, take, put, parameter, hand_matrix and modeled_for, which are required"}},
        {"wrong type", h + R"("parts": [{"name": "desk", "file": "a.iv", "mass": "heavy"}]})", {"t.json:1:86: error: the mass of part 'desk' must be a number, found a string"}},
        {"boolean for a name", h + R"("variables": [{"name": true, "value": 1}]})", {"t.json:1:58: error: the name of variable 1 must be a string, found true"}},
        {"string for a flag", h + R"("gestures": [{"name": "g", "hand_shape": "s", "algorithm": "a", "follow": "yes", "take": false, "put": false, "parameter": 0, "hand_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "modeled_for": "middle"}]})",
         {"t.json:1:109: error: the follow of gesture 'g' must be true or false, found a string",
          "t.json:1:234: error: the modeled_for of gesture 'g' must be \"left\" or \"right\", found 'middle'"}},
        {"short vector", h + R"("positions": [{"name": "p", "point": [1, 2], "direction": [1, 0, "0"]}]})",
         {"t.json:1:72: error: the point of position 'p' must be 3 numbers [x, y, z]; it has 2",
          "t.json:1:100: error: number 3 of the direction of position 'p' must be a number, found a string"}},
        {"short matrix row", h + R"("actions": [{"name": "a", "type": "matrix", "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0]]}]})", {"t.json:1:120: error: row 4 of the matrix of action 'a' must be 4 numbers; it has 3"}},
        {"unknown action type", h + R"("actions": [{"name": "a", "type": "spin"}]})", {"t.json:1:69: error: the type of action 'a' must be \"matrix\" or \"rotation\", found 'spin'"}},
        {"unknown key", h + R"("parts": [{"name": "desk", "file": "a.iv", "colour": "red"}]})", {"t.json:1:78: error: unknown key 'colour' in part 'desk'; expected name, file, parent, matrix, mass or center_of_mass"}},
        {"misspelt key", h + R"("parts": [{"name": "desk", "file": "a.iv", "centre_of_mass": [0, 0, 0]}]})", {"t.json:1:78: error: unknown key 'centre_of_mass' in part 'desk'; did you mean center_of_mass?"}},
        {"key of the other action type", h + R"("actions": [{"name": "a", "type": "matrix", "angle": 1, "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})", {"t.json:1:79: error: unknown key 'angle' in matrix action 'a'; expected name, type or matrix"}},
        {"duplicate key", h + R"("parts": [], "parts": []})", {"t.json:1:48: error: duplicate key 'parts'; this object already has it at line 1, column 35"}},
        {"number where a name is expected", h + R"("behaviors": [{"name": "b", "plan": [["SetVar", "a", 1]]}]})", {"t.json:1:88: error: SetVar: parameter var2 names a variable; found the number 1"}},
        {"empty instruction", h + R"("behaviors": [{"name": "b", "plan": [[]]}]})", {"t.json:1:72: error: instruction 1 of behavior 'b' is empty; an instruction is [\"Name\", arguments...]"}},
        {"huge number", h + R"("variables": [{"name": "v", "value": 1e999}]})", {"t.json:1:72: error: the number 1e999 is out of range; a number must be finite"}},
        {"tiny number", h + R"("variables": [{"name": "v", "value": -1e-999}]})", {"t.json:1:72: error: the value of variable 'v' is out of range (-1e-999)"}},
        {"NaN", h + R"("variables": [{"name": "v", "value": NaN}]})", {"t.json:1:72: error: invalid JSON: expected a value for 'value', found 'NaN'"}},
        {"too deep nesting", h + R"("x": )" + std::string(70, '[') + std::string(70, ']') + "}", {"t.json:1:103: error: the JSON is nested more than 64 levels deep; a somod file needs about 6"}},
    };
    ASSERT_GE(cases.size(), 15u);
    for (const auto& c : cases) {
        SCOPED_TRACE(c.what);
        const auto result = readJson(c.input);
        EXPECT_FALSE(result.ok());
        EXPECT_EQ(toStrings(result.diagnostics), c.expected);
    }
}

TEST(JsonFormat, TruncatedGoldenFileIsReportedAtItsEnd)
{
    const auto golden = readText(goldenJson("desk"));
    const auto cut = golden.find("[\"UserDoGest\", \"gest3close\"");
    ASSERT_NE(cut, std::string::npos);
    EXPECT_EQ(diagnosticsOf(std::string_view(golden).substr(0, cut + 5)),
              (std::vector<std::string>{"t.json:164:10: error: invalid JSON: the string that starts here has no closing "
                                        "quote; the file may be truncated"}));
    EXPECT_EQ(diagnosticsOf(std::string_view(golden).substr(0, cut + 13)),
              (std::vector<std::string>{"t.json:164:22: error: invalid JSON: expected ',' or ']' after an array "
                                        "element, found the end of the file; the file may be truncated"}));
    EXPECT_EQ(diagnosticsOf(std::string_view(golden).substr(0, cut + 15)),
              (std::vector<std::string>{"t.json:164:23: error: invalid JSON: expected a value after ',', found the "
                                        "end of the file; the file may be truncated"}));
}

// ---------------------------------------------------------------- what the format holds

TEST(JsonFormat, UnknownTopLevelMemberIsKeptAndWrittenBack)
{
    const auto result = readJson("{\"format\": \"somod\", \"version\": 1,\n  \"x_future\": {\"a\": [1, 2.50, \"\\u00e9\"], \"b\": null}\n}\n");
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(toStrings(result.diagnostics),
              (std::vector<std::string>{"t.json:2:3: warning: unknown member 'x_future' is kept as it is, but somod does not use it"}));
    ASSERT_EQ(result.object->unknownSections.size(), 1u);
    const auto& kept = result.object->unknownSections[0];
    EXPECT_EQ(kept.format, "json");
    EXPECT_EQ(kept.name, "x_future");
    EXPECT_EQ(kept.text, "{\"a\":[1,2.50,\"\xC3\xA9\"],\"b\":null}");
    EXPECT_EQ(writeJson(*result.object),
              "{\n  \"format\": \"somod\",\n  \"version\": 1,\n  \"x_future\": {\"a\":[1,2.50,\"\xC3\xA9\"],\"b\":null}\n}\n");
}

TEST(JsonFormat, ValueArgumentsAreNumbersAndNamesAreStrings)
{
    const auto object = readJsonObject(std::string(head) +
                                       R"("behaviors": [{"name": "b", "plan": [["IncVar", "v", 1], ["InitVar", "v", "-2.5"],)"
                                       R"( ["Custom", 7, "x"], ["UserGetClosest", "p", "i", "a,b"]]}]})");
    const auto& plan = object.behaviors.at(0).plan;
    ASSERT_EQ(plan.size(), 4u);
    EXPECT_EQ(plan[0].args.at(1).text, "1.00");   // as the legacy reader keeps it
    EXPECT_EQ(plan[1].args.at(1).text, "-2.50");  // a string in a value slot is canonicalised too
    EXPECT_EQ(plan[2].args.at(0).text, "7.00");   // not in the catalog
    EXPECT_EQ(plan[3].args.at(2).text, "a,b");
    const auto json = writeJson(object);
    EXPECT_NE(json.find(R"(["IncVar", "v", 1],)"), std::string::npos) << json;
    EXPECT_NE(json.find(R"(["InitVar", "v", -2.5],)"), std::string::npos) << json;
    EXPECT_NE(json.find(R"(["Custom", "7.00", "x"],)"), std::string::npos) << json;
}

// A model with everything the desk lacks: optional members, empty lists, state machines,
// unknown sections, text that needs escapes.
SmartObject everything()
{
    SmartObject o;
    o.description.name = "lamp \"deluxe\"";
    o.description.intent = "line one\nline two";
    o.description.texts.push_back({"purpose", "light\tand\\shade \x01\x7F \xC3\xA9", {}});
    Part base{"base", "base.iv", 2.5, Vec3{0, 10.5, -0.0}, "", {}, {}, {}, {}, {}};
    Part arm{"arm", "arm.iv", std::nullopt, std::nullopt, "base", {}, {}, {}, {}, {}};
    arm.matrix.at(3, 1) = 100;
    o.parts = {base, arm};
    Action turn;
    turn.name = "turn";
    turn.type = ActionType::Rotation;
    turn.center = {1, 2, 3};
    turn.axis = {0, 0, 1};
    turn.angle = 1e-7;
    o.actions = {turn};
    Gesture wave;
    wave.name = "wave";
    wave.handShape = "Open";
    wave.algorithm = "ActionDefault";
    wave.take = true;
    wave.parameter = 1e20;
    wave.modeledFor = Hand::Right;
    o.gestures = {wave};
    o.behaviors = {{"idle", {}, {}}, {"run", {{"PythonFunc", {{"f(\"x\")", {}}}, {}}}, {}}};
    o.stateMachines.push_back({"door", "closed", {{"closed", "close", 0, -12.5, {}}, {"open", "", 100, 0, {}}},
                               {{"closed", "open", "push", {}}}, {}});
    o.stateMachines.push_back({"empty", "", {}, {}, {}});
    o.unknownSections.push_back({"so", "COLORS", "red 1\r\n\tblue 2", {}});
    return o;
}

TEST(JsonFormat, CanonicalLayoutOfEveryMember)
{
    const auto json = writeJson(everything());
    EXPECT_EQ(json, R"json({
  "format": "somod",
  "version": 1,
  "description": {
    "name": "lamp \"deluxe\"",
    "intent": "line one\nline two",
    "texts": [
      {"type": "purpose", "text": "light\tand\\shade \u0001\u007f )json" "\xC3\xA9" R"json("}
    ]
  },
  "parts": [
    {"name": "base", "file": "base.iv", "mass": 2.5, "center_of_mass": [0, 10.5, -0]},
    {"name": "arm", "file": "arm.iv", "parent": "base", "matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 100, 0, 1]]}
  ],
  "actions": [
    {"name": "turn", "type": "rotation", "center": [1, 2, 3], "axis": [0, 0, 1], "angle": 1e-07}
  ],
  "gestures": [
    {"name": "wave", "hand_shape": "Open", "algorithm": "ActionDefault", "follow": false, "take": true, "put": false, "parameter": 1e+20, "hand_matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "modeled_for": "right"}
  ],
  "behaviors": [
    {
      "name": "idle"
    },
    {
      "name": "run",
      "plan": [
        ["PythonFunc", "f(\"x\")"]
      ]
    }
  ],
  "state_machines": [
    {
      "name": "door",
      "initial": "closed",
      "states": [
        {"name": "closed", "x": 0, "y": -12.5, "entry": "close"},
        {"name": "open", "x": 100, "y": 0}
      ],
      "transitions": [
        {"from": "closed", "to": "open", "interaction": "push"}
      ]
    },
    {
      "name": "empty"
    }
  ],
  "unknown_sections": [
    {"name": "COLORS", "text": "red 1\r\n\tblue 2"}
  ]
}
)json");
    const auto back = readJsonObject(json);
    EXPECT_TRUE(back == everything());
    EXPECT_TRUE(std::signbit(back.parts.at(0).centerOfMass->at(2)));
    EXPECT_EQ(writeJson(back), json);
}

TEST(JsonFormat, WriterRefusesWhatJsonCannotHold)
{
    SmartObject object;
    object.parts.push_back({"d\xFFsk", "a.iv", std::nan(""), std::nullopt, "", {}, {3, 5}, {}, {}, {}});
    object.unknownSections.push_back({"json", "parts", "1", {7, 3}});
    object.unknownSections.push_back({"json", "later", "{\"a\": }", {8, 3}});
    object.unknownSections.push_back({"gltf", "node", "{}", {9, 1}});
    const auto result = JsonFormat().write(object, "t.json");
    EXPECT_FALSE(result.ok());
    EXPECT_TRUE(result.bytes.empty());
    EXPECT_EQ(toStrings(result.diagnostics),
              (std::vector<std::string>{
                  "t.json:3:5: error: cannot write the name of part 'd\\xFFsk' to a JSON file: it is not UTF-8 text (byte 0xFF at position 2)",
                  "t.json:3:5: error: cannot write the mass of part 'd\\xFFsk' to a JSON file: it is not a finite number (nan)",
                  "t.json:7:3: error: cannot write the unknown member 'parts' to a JSON file: the file already has a member of that name",
                  "t.json:8:3: error: cannot write the unknown member 'later' to a JSON file: its text is not one JSON value (invalid JSON: expected a value for 'a', found '}', at line 1, column 7 of the text)",
                  "t.json:9:1: warning: the JSON format cannot hold the unknown gltf section 'node'; it is left out",
              }));
}

// ---------------------------------------------------------------- robustness

TEST(JsonFormat, EveryPrefixOfTheGoldenDeskIsAnError)
{
    const auto golden = readText(goldenJson("desk"));
    const auto end = golden.find_last_of('}');
    for (std::size_t size = 0; size < end + 1; ++size) {
        const auto result = readJson(std::string_view(golden).substr(0, size));
        ASSERT_FALSE(result.ok()) << size;
        ASSERT_EQ(result.diagnostics.size(), 1u) << size;
    }
    EXPECT_TRUE(readJson(std::string_view(golden).substr(0, end + 1)).ok());
}

TEST(JsonFormat, MutatedFilesNeverCrash)
{
    const auto golden = readText(goldenJson("lift"));
    std::mt19937 random(20010621);
    std::uniform_int_distribution<std::size_t> where(0, golden.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    std::size_t refused = 0;
    for (int round = 0; round < 2000; ++round) {
        auto bytes = golden;
        for (int k = 0; k < 1 + round % 4; ++k)
            bytes[where(random)] = static_cast<char>(byte(random));
        const auto result = readJson(bytes);
        EXPECT_EQ(result.ok(), !hasErrors(result.diagnostics));
        if (!result.ok())
            ++refused;
    }
    EXPECT_GT(refused, 1000u);
}

TEST(JsonFormat, DeepNestingAndLongLinesAreHandled)
{
    const std::string deep = std::string(head) + "\"x\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
    EXPECT_EQ(diagnosticsOf(deep), (std::vector<std::string>{"t.json:1:103: error: the JSON is nested more than 64 levels deep; a somod file needs about 6"}));

    std::string wide(head);
    wide += "\"variables\": [";
    for (int i = 0; i < 50000; ++i)
        wide += (i > 0 ? ", " : "") + std::string("{\"name\": \"v") + std::to_string(i) + "\", \"value\": " + std::to_string(i) + "}";
    wide += "]}";
    const auto object = readJsonObject(wide);
    ASSERT_EQ(object.variables.size(), 50000u);
    EXPECT_EQ(object.variables.back().value, 49999.0);
    EXPECT_EQ(object.variables.back().location.line, 1u);
    EXPECT_EQ(object.variables.back().location.column, wide.rfind("\"v49999\"") + 1);
}

}  // namespace
}  // namespace somod::test
