// Every kind of edit a designer makes in somod's editors undoes back to the file as it was
// saved and redoes back to the edited file, byte for byte, in both formats: for each template,
// one edit of each field of each feature editor, the behavior editor's plan edits, the
// description, and the main window's list edits.
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "designer.h"
#include "editors/planedits.h"
#include "guitest.h"
#include "mainwindow.h"

using namespace somod;
using namespace somod::editor;
using somod::guitest::Designer;
using somod::guitest::sourcePath;

namespace {

// The object as both formats write it.
struct Saved {
    QByteArray so;
    QByteArray json;
    friend bool operator==(const Saved&, const Saved&) = default;
};

QString name(const std::string& text)
{
    return QString::fromStdString(text);
}

// The first name in `names` other than `other`.
template <typename Features>
QString another(const Features& features, const std::string& other)
{
    for (const auto& feature : features)
        if (feature.name != other)
            return name(feature.name);
    return {};
}

// Double-clicks a cell of a table, types `text` into the cell's editor and presses Return.
bool typeInCell(QTableWidget* table, int row, int column, const QString& text)
{
    if (!table || !table->item(row, column))
        return false;
    const QPoint at = table->visualItemRect(table->item(row, column)).center();
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, at);
    auto* edit = qobject_cast<QLineEdit*>(QApplication::focusWidget());
    if (!edit || !table->isAncestorOf(edit))
        return false;
    QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
    // The table takes the text when it closes the editor, from the event loop (and the
    // description editor then shows it in new items).
    return QTest::qWaitFor([&] { return table->item(row, column) && table->item(row, column)->text() == text; });
}

}  // namespace

class UndoRedoTest : public somod::guitest::DesignerTest {
    Q_OBJECT

private slots:
    void everyEditUndoesAndRedoesToTheSameBytes_data()
    {
        QTest::addColumn<QString>("object");
        for (const char* name : {"autodoor", "desk", "lift"})
            QTest::newRow(name) << QString(name);
    }

    void everyEditUndoesAndRedoesToTheSameBytes()
    {
        QFETCH(QString, object);
        QVERIFY(window()->openFile(sourcePath("templates/%1/%1.so").arg(object)));
        const Saved original = save("original");

        const std::pair<const char*, void (UndoRedoTest::*)()> edits[] = {
            {"parts", &UndoRedoTest::editPart},
            {"actions", &UndoRedoTest::editActions},
            {"commands", &UndoRedoTest::editCommand},
            {"positions", &UndoRedoTest::editPosition},
            {"gestures", &UndoRedoTest::editGesture},
            {"variables", &UndoRedoTest::editVariable},
            {"behaviors", &UndoRedoTest::editBehaviors},
            {"state machines", &UndoRedoTest::editStateMachine},
            {"description", &UndoRedoTest::editDescription},
            {"lists", &UndoRedoTest::editLists},
        };
        for (const auto& [what, edit] : edits) {
            const int steps = stack()->index();
            (this->*edit)();
            QVERIFY2(!QTest::currentTestFailed(), what);
            QVERIFY2(stack()->index() > steps, what);  // it did make undo steps
        }
        const Saved edited = save("edited");
        QVERIFY(edited.so != original.so && edited.json != original.json);

        int undone = 0;
        while (d().undo())
            ++undone;
        QCOMPARE(undone, stack()->count());
        QCOMPARE(stack()->index(), 0);
        const Saved back = save("undone");
        QCOMPARE(back.so, original.so);
        QCOMPARE(back.json, original.json);

        int redone = 0;
        while (d().redo())
            ++redone;
        QCOMPARE(redone, undone);
        const Saved again = save("redone");
        QCOMPARE(again.so, edited.so);
        QCOMPARE(again.json, edited.json);
    }

private:
    QUndoStack* stack() { return window()->document()->undoStack(); }

    // Saves in both formats (as a measure, not as the user would: no dialogs).
    Saved save(const QString& stage)
    {
        Saved saved;
        for (const QString extension : {"so", "json"}) {
            const QString path = folder() + "/" + stage + "." + extension;
            std::vector<Diagnostic> diagnostics;
            if (!window()->document()->save(path, diagnostics))
                qWarning("%s was not saved", qPrintable(path));
            QFile file(path);
            if (file.open(QIODevice::ReadOnly))
                (extension == "so" ? saved.so : saved.json) = file.readAll();
        }
        return saved;
    }

    // The second part: its file, its parent, its placement (typed, as angles, and raw) and
    // its mass and centre of mass.
    void editPart()
    {
        QVERIFY(d().selectFeature(FeatureKind::Part, 1));
        const Part& part = object().parts[1];
        QVERIFY(d().type("partFile", "changed/part.iv"));
        QVERIFY(d().choose("partParent", another(object().parts, part.name)));
        QVERIFY(d().type("matrixPositionX", "12.5"));
        QVERIFY(d().type("matrixEulerY", "30"));
        QVERIFY(d().click("matrixRawToggle"));
        QVERIFY(typeInCell(d().field<QTableWidget>("matrixRaw"), 3, 1, "-40.25"));
        QCOMPARE(object().parts[1].matrix.at(3, 1), -40.25);
        QVERIFY(d().setChecked("partHasMass", true));
        QVERIFY(d().type("partMass", "2.5"));
        QVERIFY(d().setChecked("partHasCenterOfMass", true));
        QVERIFY(d().type("partCenterOfMassY", "40"));
        QCOMPARE(object().parts[1].mass, std::optional<double>(2.5));
        QCOMPARE((*object().parts[1].centerOfMass)[1], 40.0);
    }

    // A matrix action moved and turned about an axis; a rotation action's centre, axis and
    // angle (the autodoor and the lift have none: the last action becomes one).
    void editActions()
    {
        QVERIFY(d().selectFeature(FeatureKind::Action, 0));
        QCOMPARE(object().actions[0].type, ActionType::Matrix);
        QVERIFY(d().type("matrixPositionY", "100"));
        QVERIFY(d().choose("matrixRotationMode", "Axis and angle"));
        QVERIFY(d().type("matrixAngle", "45"));
        QVERIFY(d().type("matrixAxisX", "1"));
        int rotation = -1;
        for (std::size_t i = 0; i < object().actions.size(); ++i)
            if (object().actions[i].type == ActionType::Rotation && rotation < 0)
                rotation = static_cast<int>(i);
        if (rotation < 0) {
            rotation = static_cast<int>(object().actions.size()) - 1;
            QVERIFY(d().selectFeature(FeatureKind::Action, rotation));
            QVERIFY(d().choose("actionType", "Rotation"));
        } else {
            QVERIFY(d().selectFeature(FeatureKind::Action, rotation));
        }
        QVERIFY(d().type("actionCenterX", "-120.5"));
        QVERIFY(d().type("actionAxisZ", "0.5"));
        QVERIFY(d().type("actionAngle", "90"));
        const Action& action = object().actions[static_cast<std::size_t>(rotation)];
        QCOMPARE(action.type, ActionType::Rotation);
        QCOMPARE(action.center[0], -120.5);
        QVERIFY(std::abs(action.angle - 1.5707963267948966) < 1e-12);
    }

    void editCommand()
    {
        QVERIFY(d().selectFeature(FeatureKind::Command, 0));
        const CommandLine line = object().commands[0];
        QVERIFY(d().choose("commandAction", another(object().actions, line.action)));
        QVERIFY(d().choose("commandPart", another(object().parts, line.part)));
        QVERIFY(d().type("commandIni", "0.25"));
        QVERIFY(d().type("commandEnd", "0.75"));
        QVERIFY(d().type("commandInc", "0.125"));
        QCOMPARE(object().commands[0].inc, 0.125);
        QVERIFY(object().commands[0].action != line.action);
    }

    void editPosition()
    {
        QVERIFY(d().selectFeature(FeatureKind::Position, 0));
        QVERIFY(d().type("positionX", "-321.5"));
        QVERIFY(d().type("positionY", "10"));
        QVERIFY(d().type("positionDirectionZ", "2"));
        QVERIFY(d().click("positionNormalize"));
        const auto& direction = object().positions[0].direction;
        QVERIFY(std::abs(direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2] - 1) <
                1e-12);
    }

    // Every field of a gesture (the autodoor has none: one is added first).
    void editGesture()
    {
        if (object().gestures.empty())
            QVERIFY(d().add(FeatureKind::Gesture, "push"));
        else
            QVERIFY(d().selectFeature(FeatureKind::Gesture, 0));
        const Gesture gesture = object().gestures[static_cast<std::size_t>(window()->currentIndex())];
        QVERIFY(d().choose("gestureHandShape", gesture.handShape == "Point" ? "Flat" : "Point"));
        QVERIFY(d().choose("gestureModeledFor", gesture.modeledFor == Hand::Left ? "Right hand" : "Left hand"));
        QVERIFY(d().choose("gestureAlgorithm", gesture.algorithm == "Reach" ? "Keyframe" : "Reach"));
        QVERIFY(d().choose("gesturePart", another(object().parts, gesture.part)));
        QVERIFY(d().setChecked("gestureFollow", !gesture.follow));
        QVERIFY(d().setChecked("gestureTake", !gesture.take));
        QVERIFY(d().setChecked("gesturePut", !gesture.put));
        QVERIFY(d().type("gestureParameter", "0.5"));
        QVERIFY(d().type("matrixPositionZ", "250"));
        QVERIFY(d().type("matrixEulerX", "-15"));
        const Gesture& changed = object().gestures[static_cast<std::size_t>(window()->currentIndex())];
        QCOMPARE(changed.parameter, 0.5);
        QCOMPARE(changed.put, !gesture.put);
        QCOMPARE(changed.handMatrix.at(3, 2), 250.0);
    }

    void editVariable()
    {
        QVERIFY(d().selectFeature(FeatureKind::Variable, 0));
        QVERIFY(d().type("variableValue", "7.5"));
        QCOMPARE(object().variables[0].value, 7.5);
    }

    // The type, and each plan edit: add, change the instruction, change a parameter, move,
    // delete, cut, copy and paste into another behavior.
    void editBehaviors()
    {
        QVERIFY(d().selectFeature(FeatureKind::Behavior, 0));
        const Behavior before = object().behaviors[0];
        QVERIFY(d().choose("behaviorType", "Object control"));
        QCOMPARE(object().behaviors[0].plan[0].name, std::string("ObjectControl"));
        const int last = static_cast<int>(object().behaviors[0].plan.size()) - 1;
        QVERIFY(d().selectInstruction(last));
        QVERIFY(d().addInstruction("Variables", "SetVar"));
        QVERIFY(d().choose("param1", another(object().variables, object().variables[0].name)));
        QVERIFY(d().changeInstruction("Variables", "CheckVar"));
        QCOMPARE(object().behaviors[0].plan[static_cast<std::size_t>(last + 1)].name, std::string("CheckVar"));
        QVERIFY(d().selectInstruction(1));
        QVERIFY(d().click("moveInstructionDown"));
        QVERIFY(d().selectInstruction(3));
        QVERIFY(d().click("deleteInstruction"));
        QVERIFY(d().selectInstruction(1));
        QVERIFY(d().click("cutInstructions"));
        QVERIFY(d().selectInstruction(1));
        QVERIFY(d().selectInstruction(2, Qt::ShiftModifier));
        QVERIFY(d().click("copyInstructions"));
        QVERIFY(d().selectFeature(FeatureKind::Behavior, 1));
        const auto size = object().behaviors[1].plan.size();
        QVERIFY(d().selectInstruction(0));
        QVERIFY(d().click("pasteInstructions"));
        QCOMPARE(object().behaviors[1].plan.size(), size + 2);
        QCOMPARE(planText({object().behaviors[1].plan[1], object().behaviors[1].plan[2]}),
                 planText({object().behaviors[0].plan[1], object().behaviors[0].plan[2]}));
        QVERIFY(object().behaviors[0] != before);
    }

    // No template has a state machine: one is added, with states, a transition, an initial
    // state, a renamed state and an entry behavior.
    void editStateMachine()
    {
        QVERIFY(d().add(FeatureKind::StateMachine, "door_states"));
        QVERIFY(d().click("stateAdd"));
        QVERIFY(d().click("stateAdd"));
        QVERIFY(d().type("stateName1", "opened"));
        QTest::keyClick(d().field("stateName1"), Qt::Key_Return);
        QVERIFY(d().type("stateX1", "320"));
        QVERIFY(d().choose("stateEntry1", name(object().behaviors[0].name)));
        QVERIFY(d().click("transitionAdd"));
        QVERIFY(d().choose("stateMachineInitial", "opened"));
        const StateMachine& machine = object().stateMachines.back();
        QCOMPARE(machine.states.size(), std::size_t{2});
        QCOMPARE(machine.states[1].name, std::string("opened"));
        QCOMPARE(machine.transitions.size(), std::size_t{1});
        QCOMPARE(machine.initialState, std::string("opened"));
    }

    void editDescription()
    {
        QVERIFY(d().showDescription());
        QVERIFY(d().type("descriptionName", "a changed name"));
        QVERIFY(d().type("descriptionIntent", "To be opened by anyone."));
        QVERIFY(d().click("descriptionAddText"));
        QVERIFY(typeInCell(d().field<QTableWidget>("descriptionTexts"), 0, 1, "Opens when touched."));
        const Description& description = object().description;
        QCOMPARE(description.name, std::string("a changed name"));
        QCOMPARE(description.intent, std::string("To be opened by anyone."));
        QCOMPARE(description.texts.back().text, std::string("Opens when touched."));
    }

    // The main window's edits: renames (with the references), add, duplicate, delete, move.
    void editLists()
    {
        QVERIFY(d().selectFeature(FeatureKind::Variable, 0));
        QVERIFY(d().rename("renamed_variable"));
        QVERIFY(d().selectFeature(FeatureKind::Behavior, 1));
        QVERIFY(d().rename("renamed_behavior"));
        QVERIFY(d().add(FeatureKind::Variable, "added"));
        const auto positions = object().positions.size();
        QVERIFY(d().selectFeature(FeatureKind::Position, 1));
        QVERIFY(d().duplicate());
        QVERIFY(d().duplicate());
        QVERIFY(d().remove());  // another slot keeps the name: nothing to ask
        QCOMPARE(object().positions.size(), positions + 1);
        QVERIFY(d().selectFeature(FeatureKind::Behavior, 0));
        const std::string first = object().behaviors[0].name;
        QVERIFY(d().moveDown());
        QVERIFY(d().moveDown());
        QCOMPARE(object().behaviors[2].name, first);
        QCOMPARE(window()->currentIndex(), 2);
        QVERIFY(window()->moveUpAction()->isEnabled());
        QVERIFY(d().selectFeature(FeatureKind::Behavior, 0));  // which updates them
        QVERIFY(d().selectFeature(FeatureKind::Behavior, 2));
        QVERIFY(d().moveUp());
        QCOMPARE(object().behaviors[1].name, first);
        QCOMPARE(window()->currentIndex(), 1);
    }
};

int main(int argc, char** argv)
{
    return somod::guitest::runTest<UndoRedoTest>(argc, argv, "undoredo");
}

#include "undoredo_test.moc"
