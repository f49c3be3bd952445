// The main window as a designer uses it: opening, lists by feature type, add, duplicate,
// rename, delete, reorder, undo and redo, saving, and recovering work after a crash.
#include <QAction>
#include <QFile>
#include <QInputDialog>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

#include "diagnosticspanel.h"
#include "edits.h"
#include "editors/behavioreditor.h"
#include "guitest.h"
#include "mainwindow.h"
#include "recovery.h"
#include "somod/common/references.h"

using namespace somod;
using namespace somod::editor;
using somod::guitest::sourcePath;

class MainWindowTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        QVERIFY(folder_.isValid());
        window_ = std::make_unique<MainWindow>(folder_.path() + "/recovery");
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }
    void cleanup() { window_.reset(); }

    void opensATemplateAndListsItsFeaturesByType()
    {
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        QCOMPARE(window_->featureList(FeatureKind::Part)->model()->rowCount(), 7);
        QCOMPARE(window_->featureList(FeatureKind::Behavior)->model()->rowCount(), 10);
        QCOMPARE(window_->featureList(FeatureKind::Gesture)->model()->index(3, 0).data().toString(),
                 QString("gest3close"));
        // Choosing a type in the left list shows its features.
        window_->kindList()->setCurrentRow(static_cast<int>(FeatureKind::Gesture) + 1);
        QVERIFY(window_->currentKind() == FeatureKind::Gesture);
        QCOMPARE(window_->currentIndex(), 0);
        // Live validation: the desk's geometry files are all there; pos_desk is unused.
        auto* panel = window_->diagnosticsPanel();
        QCOMPARE(panel->topLevelItemCount(), 1);
        QCOMPARE(panel->topLevelItem(0)->text(0), QString("position 'pos_desk'"));
        somod::guitest::screenshot(window_.get(), "mainwindow-desk");
    }

    // The desk with two faults: a second behavior named open_2, and a DoCmd that names no command.
    void activatingADiagnosticSelectsItsElement()
    {
        QFile desk(sourcePath("templates/desk/desk.so"));
        QVERIFY(desk.open(QIODevice::ReadOnly));
        auto text = desk.readAll();
        QVERIFY(text.contains("BEHAVIOR close_3") && text.contains("DoCmd         open_1"));
        text.replace("BEHAVIOR close_3", "BEHAVIOR open_2").replace("DoCmd         open_1", "DoCmd         open_4");
        const auto path = folder_.path() + "/desk.so";
        QFile broken(path);
        QVERIFY(broken.open(QIODevice::WriteOnly) && broken.write(text) == text.size());
        broken.close();
        QVERIFY(window_->openFile(path));
        const auto& behaviors = window_->document()->object().behaviors;
        QCOMPARE(behaviors[6].name, std::string("open_2"));
        QCOMPARE(behaviors[9].name, std::string("open_2"));
        QCOMPARE(behaviors[4].name, std::string("open_1"));
        QCOMPARE(behaviors[4].plan[5].name, std::string("DoCmd"));

        auto* panel = window_->diagnosticsPanel();
        const auto row = [panel](const QString& start) -> QTreeWidgetItem* {
            for (int i = 0; i < panel->topLevelItemCount(); ++i)
                if (panel->topLevelItem(i)->text(1).startsWith(start))
                    return panel->topLevelItem(i);
            return nullptr;
        };
        // A click makes the row current, Return activates it.
        const auto activate = [panel](QTreeWidgetItem* item) {
            panel->scrollToItem(item);
            QTest::mouseClick(panel->viewport(), Qt::LeftButton, Qt::NoModifier, panel->visualItemRect(item).center());
            QCOMPARE(panel->currentItem(), item);
            QTest::keyClick(panel, Qt::Key_Return);
        };
        auto* duplicate = row("duplicate behavior name");
        QVERIFY(duplicate);
        // The message names the element it cites instead of its line in the file.
        QCOMPARE(duplicate->text(1), QString("duplicate behavior name 'open_2'; the first is behavior 'open_2'"));
        QCOMPARE(duplicate->text(0), QString("behavior 'open_2'"));
        window_->select(FeatureKind::Part, 0);
        activate(duplicate);
        QVERIFY(window_->currentKind() == FeatureKind::Behavior);
        QCOMPARE(window_->currentIndex(), 9);  // the second open_2, not the first

        auto* reference = row("DoCmd names no command");
        QVERIFY(reference);
        QCOMPARE(reference->text(0), QString("behavior 'open_1', instruction 6"));
        activate(reference);
        QVERIFY(window_->currentKind() == FeatureKind::Behavior);
        QCOMPARE(window_->currentIndex(), 4);
        auto* plan = qobject_cast<BehaviorEditor*>(window_->editor(FeatureKind::Behavior))->planView();
        QCOMPARE(plan->currentIndex().row(), 5);
    }

    void addsDuplicatesMovesAndDeletesWithUndo()
    {
        QVERIFY(window_->openFile(sourcePath("templates/autodoor/autodoor.so")));
        auto* document = window_->document();
        window_->select(FeatureKind::Variable, 5);  // one
        window_->addAction()->trigger();
        QCOMPARE(document->object().variables.size(), std::size_t{7});
        QCOMPARE(document->object().variables[6].name, std::string("variable"));
        QCOMPARE(window_->currentIndex(), 6);  // the new one is selected
        window_->duplicateAction()->trigger();
        QCOMPARE(document->object().variables[7].name, std::string("variable_copy"));
        window_->moveUpAction()->trigger();
        QCOMPARE(document->object().variables[6].name, std::string("variable_copy"));
        QCOMPARE(window_->currentIndex(), 6);
        window_->deleteAction()->trigger();  // not used anywhere: no question
        QCOMPARE(document->object().variables.size(), std::size_t{7});
        QVERIFY(document->isModified());
        // Everything undoes back to the file as it was read.
        while (document->undoStack()->canUndo())
            document->undoStack()->undo();
        QVERIFY(!document->isModified());
        QCOMPARE(document->object().variables.size(), std::size_t{6});
        document->undoStack()->redo();
        QCOMPARE(document->object().variables.size(), std::size_t{7});
    }

    void renamingAVariableUpdatesEveryPlan()
    {
        QVERIFY(window_->openFile(sourcePath("templates/autodoor/autodoor.so")));
        window_->select(FeatureKind::Variable, 1);  // state_passing
        somod::guitest::whenDialogOpens([](QWidget* dialog) {
            auto* input = qobject_cast<QInputDialog*>(dialog);
            QVERIFY(input);
            input->setTextValue("passing");
            input->accept();
        });
        window_->renameAction()->trigger();
        const auto& object = window_->document()->object();
        QCOMPARE(object.variables[1].name, std::string("passing"));
        QVERIFY(usages(object, FeatureKind::Variable, "state_passing").empty());
        QCOMPARE(usages(object, FeatureKind::Variable, "passing").size(), std::size_t{3});
        window_->document()->undoStack()->undo();
        QCOMPARE(window_->document()->object().variables[1].name, std::string("state_passing"));
    }

    void deletingAReferencedFeatureAsksAndSaysWhere()
    {
        QVERIFY(window_->openFile(sourcePath("templates/autodoor/autodoor.so")));
        window_->select(FeatureKind::Command, 0);  // opendoor, run by behavior open
        // The command has two lines: deleting one leaves the other, and the plan still valid,
        // so nothing is asked.
        window_->deleteAction()->trigger();
        QCOMPARE(window_->document()->object().commands.size(), std::size_t{3});
        QString question;
        window_->select(FeatureKind::Command, 0);  // the second opendoor line
        somod::guitest::whenDialogOpens([&question](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            QVERIFY(box);
            question = box->text();
            box->button(QMessageBox::No)->click();
        });
        window_->deleteAction()->trigger();
        QVERIFY(question.contains("used in 1 place"));
        QVERIFY(question.contains("behavior 'open', instruction 5: DoCmd opendoor"));
        QCOMPARE(window_->document()->object().commands.size(), std::size_t{3});  // kept
    }

    void savesInBothFormatsAndTheTemplatesComeBackTheSame()
    {
        for (const QString name : {"autodoor", "desk", "lift"}) {
            QVERIFY(window_->openFile(sourcePath("templates/%1/%1.so").arg(name)));
            const auto so = folder_.path() + "/" + name + ".so";
            const auto json = folder_.path() + "/" + name + ".json";
            QVERIFY(window_->saveFile(so));
            QVERIFY(window_->saveFile(json));
            QVERIFY(!window_->document()->isModified());
            QCOMPARE(window_->document()->fileName(), json);
            QFile savedSo(so), goldenSo(sourcePath("tests/golden/%1.so").arg(name));
            QVERIFY(savedSo.open(QIODevice::ReadOnly) && goldenSo.open(QIODevice::ReadOnly));
            QCOMPARE(savedSo.readAll(), goldenSo.readAll());
            QFile savedJson(json), goldenJson(sourcePath("tests/golden/%1.json").arg(name));
            QVERIFY(savedJson.open(QIODevice::ReadOnly) && goldenJson.open(QIODevice::ReadOnly));
            QCOMPARE(savedJson.readAll(), goldenJson.readAll());
        }
    }

    void aBrokenFileIsRefusedWithItsDiagnostics()
    {
        const auto path = folder_.path() + "/broken.so";
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("PARTS\ndesk desk.iv\n");
        file.close();
        QString details;
        somod::guitest::whenDialogOpens([&details](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            QVERIFY(box);
            details = box->informativeText();
            box->accept();
        });
        QVERIFY(!window_->openFile(path));
        QCOMPARE(details, QString("broken.so:2:1: error: section PARTS (line 1) has no END; the file may be truncated")
                              .replace("broken.so", path));
    }

    void recoversTheWorkOfAKilledSession()
    {
        const auto recovery = folder_.path() + "/crash";
        QProcess crasher;
        crasher.start(SOMOD_CRASHER, {recovery, sourcePath("templates/autodoor/autodoor.so")});
        QVERIFY(crasher.waitForFinished(20000));
        QCOMPARE(crasher.exitCode(), 9);  // it did die mid-edit
        MainWindow next(recovery);
        QCOMPARE(next.recovery()->pendingCount(), 1);
        QVERIFY(next.recoverUnsavedWork(false));
        const auto& object = next.document()->object();
        QCOMPARE(object.variables[0].name, std::string("door_is_open"));
        QCOMPARE(object.variables.size(), std::size_t{7});
        QCOMPARE(object.behaviors[0].plan[2].args[0].text, std::string("door_is_open"));  // the plans follow
        QVERIFY(next.document()->isModified());
        QCOMPARE(next.document()->fileName(), sourcePath("templates/autodoor/autodoor.so"));
        QCOMPARE(next.recovery()->pendingCount(), 0);
    }

private:
    QTemporaryDir folder_;
    std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName("somod-tests");
    QApplication::setApplicationName("somod-gui-tests");
    QSettings().clear();
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "mainwindow_test.moc"
