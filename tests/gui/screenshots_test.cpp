// Pictures of somod to look at: the main window and each feature editor showing a feature of
// the desk (thesis appendix 10.1), saved in the build's screenshots folder. Each also checks
// that the editor shows the feature chosen.
#include <QApplication>
#include <QComboBox>
#include <QImage>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include "designer.h"
#include "descriptioneditor.h"
#include "editors/behavioreditor.h"
#include "editors/instructionform.h"
#include "guitest.h"
#include "mainwindow.h"

using namespace somod;
using namespace somod::editor;
using somod::guitest::Designer;
using somod::guitest::sourcePath;

namespace {

int rowNamed(MainWindow* window, FeatureKind kind, const QString& name)
{
    const auto* model = window->featureList(kind)->model();
    for (int row = 0; row < model->rowCount(); ++row)
        if (model->index(row, 0).data().toString() == name)
            return row;
    return -1;
}

// A picture of `widget` once the window has done what it had to (showing rebuilt forms).
QString shoot(QWidget* widget, const QString& name)
{
    QTest::qWait(50);
    return somod::guitest::screenshot(widget, name);
}

bool saved(const QString& path)
{
    const QImage image(path);
    return !image.isNull() && image.width() > 200 && image.height() > 200;
}

}  // namespace

class ScreenshotsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(folder_.isValid());
        window_ = std::make_unique<MainWindow>(folder_.path() + "/recovery");
        window_->resize(1400, 860);
        window_->show();
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        designer_ = std::make_unique<Designer>(window_.get());
    }
    void cleanupTestCase()
    {
        designer_.reset();
        window_.reset();
    }

    void eachEditorShowingADeskFeature_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<QString>("feature");
        QTest::addColumn<QString>("nameField");
        QTest::newRow("part") << int(FeatureKind::Part) << "drawer1" << "partName";
        QTest::newRow("action-matrix") << int(FeatureKind::Action) << "translate" << "actionName";
        QTest::newRow("action-rotation") << int(FeatureKind::Action) << "open_book" << "actionName";
        QTest::newRow("command") << int(FeatureKind::Command) << "open_3" << "commandName";
        QTest::newRow("position") << int(FeatureKind::Position) << "pos1" << "positionName";
        QTest::newRow("gesture") << int(FeatureKind::Gesture) << "gest1" << "gestureName";
        QTest::newRow("variable") << int(FeatureKind::Variable) << "open_1" << "variableName";
        QTest::newRow("behavior") << int(FeatureKind::Behavior) << "open_1" << "";
    }

    void eachEditorShowingADeskFeature()
    {
        QFETCH(int, kind);
        QFETCH(QString, feature);
        QFETCH(QString, nameField);
        const auto featureKind = static_cast<FeatureKind>(kind);
        const int row = rowNamed(window_.get(), featureKind, feature);
        QVERIFY(row >= 0);
        QVERIFY(designer_->selectFeature(featureKind, row));
        if (featureKind == FeatureKind::Behavior) {
            QVERIFY(designer_->selectInstruction(3));  // UserDoGest gest1 LeftHand
            auto* editor = qobject_cast<BehaviorEditor*>(window_->editor(featureKind));
            QCOMPARE(editor->form()->instructionButton()->text(), QString("UserDoGest"));
        } else {
            QCOMPARE(designer_->field<QLineEdit>(nameField)->text(), feature);
        }
        if (featureKind == FeatureKind::Gesture)
            QVERIFY(designer_->click("matrixRawToggle"));  // the hand matrix as the file has it
        const QString name = QString("editor-%1").arg(QTest::currentDataTag());
        QVERIFY(saved(shoot(window_->editor(featureKind), name)));
        QVERIFY(saved(shoot(window_.get(), "mainwindow-" + name)));
    }

    // The desk has no state machine: the drawer's, as a designer would draw it.
    void theStateMachineEditor()
    {
        QVERIFY(designer_->add(FeatureKind::StateMachine, "drawer1_states"));
        QVERIFY(designer_->click("stateAdd"));
        QVERIFY(designer_->type("stateName0", "closed"));
        QTest::keyClick(designer_->field("stateName0"), Qt::Key_Return);
        QVERIFY(designer_->click("stateAdd"));
        QVERIFY(designer_->type("stateName1", "opened"));
        QTest::keyClick(designer_->field("stateName1"), Qt::Key_Return);
        QVERIFY(designer_->choose("stateEntry1", "open_1"));
        QVERIFY(designer_->click("transitionAdd"));
        QVERIFY(designer_->choose("transitionFrom0", "closed"));
        QVERIFY(designer_->choose("transitionTo0", "opened"));
        QVERIFY(designer_->choose("transitionInteraction0", "open_1"));
        QVERIFY(designer_->click("transitionAdd"));
        QVERIFY(designer_->choose("transitionFrom1", "opened"));
        QVERIFY(designer_->choose("transitionTo1", "closed"));
        QVERIFY(designer_->choose("transitionInteraction1", "close_1"));
        const auto& machine = window_->document()->object().stateMachines.back();
        QCOMPARE(machine.initialState, std::string("closed"));
        QCOMPARE(machine.transitions.size(), std::size_t{2});
        QCOMPARE(machine.transitions[1].interaction, std::string("close_1"));
        QVERIFY(saved(shoot(window_->editor(FeatureKind::StateMachine), "editor-statemachine")));
        QVERIFY(saved(shoot(window_.get(), "mainwindow-editor-statemachine")));
    }

    void theDescriptionEditor()
    {
        QVERIFY(designer_->showDescription());
        QCOMPARE(window_->descriptionEditor()->nameEdit()->text(), QString("desk_with_drawers"));
        QVERIFY(saved(shoot(window_->descriptionEditor(), "editor-description")));
        QVERIFY(saved(shoot(window_.get(), "mainwindow-description")));
    }

private:
    QTemporaryDir folder_;
    std::unique_ptr<MainWindow> window_;
    std::unique_ptr<Designer> designer_;
};

int main(int argc, char** argv)
{
    return somod::guitest::runTest<ScreenshotsTest>(argc, argv, "screenshots");
}

#include "screenshots_test.moc"
