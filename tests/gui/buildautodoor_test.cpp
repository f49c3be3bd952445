// A designer builds the automatic door of thesis appendix 10.2 in an empty somod, through
// the window only: the type list, Add and Rename, each feature's editor, the behavior
// editor's catalog menus and choosers; the saved files are the template's, byte for byte.
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <array>

#include "designer.h"
#include "editors/behavioreditor.h"
#include "editors/planmodel.h"
#include "guitest.h"
#include "mainwindow.h"

using namespace somod;
using namespace somod::editor;
using somod::guitest::Designer;
using somod::guitest::sourcePath;

namespace {

struct Slot {
    const char* x;
    const char* z;
};

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

class BuildAutodoorTest : public somod::guitest::DesignerTest {
    Q_OBJECT

private slots:
    void buildsTheAutodoorFromAnEmptyDocument()
    {
        QVERIFY(window()->document()->object() == SmartObject{});
        makeParts();
        QVERIFY(!QTest::currentTestFailed());
        makeActions();
        QVERIFY(!QTest::currentTestFailed());
        makeCommands();
        QVERIFY(!QTest::currentTestFailed());
        makePositions();
        QVERIFY(!QTest::currentTestFailed());
        makeVariables();
        QVERIFY(!QTest::currentTestFailed());
        makeBehaviors();
        QVERIFY(!QTest::currentTestFailed());
        somod::guitest::screenshot(window(), "buildautodoor-built");

        // The object is valid as built: nothing in the diagnostics but the missing geometry.
        for (const auto& diagnostic : window()->document()->diagnostics())
            QVERIFY2(diagnostic.severity != Severity::Error || diagnostic.message.find(".iv") != std::string::npos,
                     diagnostic.message.c_str());

        const QString so = folder() + "/autodoor.so";
        const QString json = folder() + "/autodoor.json";
        QVERIFY(d().saveAs(so));
        QCOMPARE(window()->document()->fileName(), so);
        QVERIFY(!window()->document()->isModified());
        QCOMPARE(contents(so), contents(sourcePath("tests/golden/autodoor.so")));
        QVERIFY(d().saveAs(json));
        QCOMPARE(contents(json), contents(sourcePath("tests/golden/autodoor.json")));
    }

private:
    void makeParts()
    {
        const std::pair<const char*, const char*> parts[] = {
            {"all", "autodoor_main.iv"}, {"part1", "autodoor_p1.iv"}, {"part2", "autodoor_p2.iv"}};
        for (const auto& [name, file] : parts) {
            QVERIFY(d().add(FeatureKind::Part, name));
            QVERIFY(d().type("partFile", file));
        }
        QCOMPARE(object().parts.size(), std::size_t{3});
        QCOMPARE(object().parts[2].file, std::string("autodoor_p2.iv"));
        // The hierarchy: part2 hung from all by mistake, then put back at the root; the
        // chooser offers the other parts, not part2 itself.
        auto* parent = d().field<QComboBox>("partParent");
        QVERIFY(parent);
        QCOMPARE(parent->findText("part2"), -1);
        QVERIFY(d().choose("partParent", "all"));
        QCOMPARE(object().parts[2].parent, std::string("all"));
        QVERIFY(d().choose("partParent", "(root)"));
        QCOMPARE(object().parts[2].parent, std::string());
    }

    // The doors slide along -z, each by its own width: matrix actions, typed as positions.
    void makeActions()
    {
        QVERIFY(d().add(FeatureKind::Action, "trans1"));
        QCOMPARE(d().field<QComboBox>("actionType")->currentText(), QString("Matrix"));
        QVERIFY(d().type("matrixPositionZ", "-826.997253"));
        QVERIFY(d().add(FeatureKind::Action, "trans2"));
        QVERIFY(d().type("matrixPositionZ", "-1651.752319"));
        QCOMPARE(object().actions[0].matrix.at(3, 2), -826.997253);
        QCOMPARE(object().actions[1].matrix.at(3, 2), -1651.752319);
    }

    void commandLine(const char* action, const char* part, const char* ini, const char* end, const char* inc)
    {
        QVERIFY(d().choose("commandAction", action));
        QVERIFY(d().choose("commandPart", part));
        QVERIFY(d().type("commandIni", ini));
        QVERIFY(d().type("commandEnd", end));
        QVERIFY(d().type("commandInc", inc));
    }

    // Each command moves both doors: two lines with one name (Duplicate keeps the name).
    void makeCommands()
    {
        QVERIFY(d().add(FeatureKind::Command, "opendoor"));
        commandLine("trans1", "part1", "0", "1", "0.05");
        QVERIFY(d().duplicate());
        commandLine("trans2", "part2", "0", "1", "0.05");
        QVERIFY(d().add(FeatureKind::Command, "closedoor"));
        commandLine("trans1", "part1", "1", "0", "0.05");
        QVERIFY(d().duplicate());
        commandLine("trans2", "part2", "1", "0", "0.05");
        QCOMPARE(object().commands.size(), std::size_t{4});
        QCOMPARE(object().commands[3].name, std::string("closedoor"));
        QCOMPARE(object().commands[3].part, std::string("part2"));
        QCOMPARE(object().commands[3].ini, 1.0);
    }

    void place(const Slot& slot)
    {
        QVERIFY(d().type("positionX", slot.x));
        QVERIFY(d().type("positionZ", slot.z));
    }

    // Four slots per position, so that four users can go through at once; the first of each
    // name is added and renamed, the others are duplicates moved elsewhere.
    void addSlots(const char* name, const char* direction, const std::array<Slot, 4>& places)
    {
        QVERIFY(d().add(FeatureKind::Position, name));
        QVERIFY(d().type("positionDirectionX", direction));
        place(places[0]);
        for (std::size_t i = 1; i < places.size(); ++i) {
            QVERIFY(d().duplicate());
            place(places[i]);
        }
    }

    void makePositions()
    {
        addSlots("pos_in", "1", {{{"-645", "150"}, {"-645", "600"}, {"-960", "260"}, {"-940", "730"}}});
        addSlots("pos_out", "1", {{{"450", "150"}, {"450", "600"}, {"670", "260"}, {"720", "730"}}});
        addSlots("pos_in_2", "-1", {{{"450", "150"}, {"450", "600"}, {"660", "270"}, {"720", "740"}}});
        addSlots("pos_out_2", "-1", {{{"-645", "150"}, {"-645", "600"}, {"-970", "270"}, {"-930", "720"}}});
        // Where UserGetClosest puts the slot it finds.
        QVERIFY(d().add(FeatureKind::Position, "pos"));
        QCOMPARE(object().positions.size(), std::size_t{17});
        QCOMPARE(object().positions[10].point, (Vec3{660, 0, 270}));
        QCOMPARE(object().positions[10].direction, (Vec3{-1, 0, 0}));
        QCOMPARE(d().field<QLabel>("positionSlots")->text(), QString("the only position with this name"));
    }

    void makeVariables()
    {
        const std::pair<const char*, const char*> variables[] = {
            {"state_open", "0"}, {"state_passing", "0"}, {"tmp", "0"}, {"true", "1"}, {"one", "1"}, {"false", "0"}};
        for (const auto& [name, value] : variables) {
            QVERIFY(d().add(FeatureKind::Variable, name));
            QVERIFY(d().type("variableValue", value));
        }
        // false goes before one, where the thesis has it.
        QVERIFY(d().moveUp());
        QCOMPARE(object().variables[4].name, std::string("false"));
        QCOMPARE(object().variables[5].name, std::string("one"));
        QCOMPARE(object().variables[5].value, 1.0);
    }

    void makeBehaviors()
    {
        makeOpen();
        QVERIFY(!QTest::currentTestFailed());
        makeClose();
        QVERIFY(!QTest::currentTestFailed());
        makeGoes();
        QVERIFY(!QTest::currentTestFailed());
        makeEnter();
    }

    const Behavior& behavior(std::size_t index) const { return object().behaviors[index]; }

    // open: Private; IncVar state_passing 1; CheckVar state_open false; SetVar state_open true;
    // DoCmd opendoor. Each instruction comes from the catalog menu with its parameters
    // filled in; the designer picks the ones that differ.
    void makeOpen()
    {
        QVERIFY(d().add(FeatureKind::Behavior, "open"));
        QVERIFY(d().choose("behaviorType", "Private"));
        QVERIFY(d().addInstruction("Variables", "IncVar"));
        QVERIFY(d().choose("param0", "state_passing"));
        QCOMPARE(behavior(0).plan[1].args[1].text, std::string("1.00"));  // the default amount
        QVERIFY(d().addInstruction("Variables", "CheckVar"));
        QVERIFY(d().choose("param1", "false"));
        QVERIFY(d().addInstruction("Variables", "SetVar"));
        QVERIFY(d().choose("param1", "true"));
        QVERIFY(d().addInstruction("Object", "DoCmd"));
        QCOMPARE(d().field<QComboBox>("param0")->currentText(), QString("opendoor"));
        QCOMPARE(behavior(0).plan.size(), std::size_t{5});
    }

    // close starts as a copy of open, changed instruction by instruction.
    void makeClose()
    {
        QVERIFY(d().duplicate());
        QCOMPARE(behavior(1).name, std::string("open_copy"));
        QVERIFY(d().rename("close"));
        QVERIFY(d().selectInstruction(1));
        QVERIFY(d().type("param1", "-1"));
        QVERIFY(d().selectInstruction(2));
        QVERIFY(d().choose("param1", "true"));
        // A SetVar added by mistake becomes a CheckVar in the form; its variables stay.
        QVERIFY(d().addInstruction("Variables", "SetVar"));
        QVERIFY(d().complete("param0", "pass", "state_passing"));
        QVERIFY(d().choose("param1", "false"));
        QVERIFY(d().changeInstruction("Variables", "CheckVar"));
        QCOMPARE(behavior(1).plan[3].name, std::string("CheckVar"));
        QCOMPARE(behavior(1).plan[3].args[0].text, std::string("state_passing"));
        QVERIFY(d().selectInstruction(4));
        QVERIFY(d().choose("param1", "false"));
        QVERIFY(d().selectInstruction(5));
        QVERIFY(d().choose("param0", "closedoor"));
    }

    // go_1_2 and go_2_1 take a user through the door one way or the other.
    void makeGoes()
    {
        const std::pair<const char*, const char*> goes[] = {{"go_1_2", ""}, {"go_2_1", "_2"}};
        for (const auto& [name, suffix] : goes) {
            QVERIFY(d().add(FeatureKind::Behavior, name));
            QVERIFY(d().choose("behaviorType", "Private"));
            QVERIFY(d().addInstruction("User", "UserGoTo"));
            QVERIFY(d().choose("param0", QString("pos_in") + suffix));
            QVERIFY(d().addInstruction("Flow", "DoBh"));
            QVERIFY(d().choose("param0", "open"));
            QVERIFY(d().addInstruction("User", "UserGoTo"));
            QVERIFY(d().choose("param0", QString("pos_out") + suffix));
            QVERIFY(d().addInstruction("Flow", "DoBh"));
            QVERIFY(d().choose("param0", "close"));
        }
        QCOMPARE(behavior(3).plan[3].args[0].text, std::string("pos_out_2"));
    }

    // enter, user selectable: the closest entrance decides the way through, If/Else/EndIf.
    void makeEnter()
    {
        QVERIFY(d().add(FeatureKind::Behavior, "enter"));
        QCOMPARE(d().field<QComboBox>("behaviorType")->currentText(), QString("User selectable"));
        QVERIFY(d().addInstruction("User", "UserGetClosest"));
        QVERIFY(d().choose("param0", "pos"));
        QVERIFY(d().complete("param1", "tm", "tmp"));
        // The list of positions: the default first name, and another one from the completion.
        QCOMPARE(d().field<QLineEdit>("param2")->text(), QString("pos_in"));
        QVERIFY(d().complete("param2", "pos_in,in_2", "pos_in_2"));
        QCOMPARE(QString::fromStdString(behavior(4).plan[0].args[2].text), QString("pos_in,pos_in_2"));
        QVERIFY(d().addInstruction("Flow", "If"));  // comes with its EndIf
        QCOMPARE(behavior(4).plan.size(), std::size_t{3});
        QVERIFY(d().choose("param0", "tmp"));
        QVERIFY(d().choose("param1", "one"));
        QVERIFY(d().addInstruction("Flow", "DoBh"));
        QVERIFY(d().choose("param0", "go_1_2"));
        QVERIFY(d().addInstruction("Flow", "Else"));
        QVERIFY(d().addInstruction("Flow", "DoBh"));
        QVERIFY(d().choose("param0", "go_2_1"));
        QCOMPARE(behavior(4).plan.back().name, std::string("EndIf"));
        // The plan shows the blocks indented.
        auto* editor = qobject_cast<BehaviorEditor*>(window()->editor(FeatureKind::Behavior));
        QCOMPARE(editor->planModel()->index(2).data(PlanModel::DepthRole).toInt(), 1);
        QCOMPARE(editor->planModel()->index(3).data(PlanModel::DepthRole).toInt(), 0);
    }
};

int main(int argc, char** argv)
{
    return somod::guitest::runTest<BuildAutodoorTest>(argc, argv, "buildautodoor");
}

#include "buildautodoor_test.moc"
