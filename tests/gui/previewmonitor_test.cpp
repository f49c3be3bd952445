// The preview's live monitor in the main window (issue 15, docs/modeler.md "Live monitor"), as a
// designer uses it: a breakpoint set with a click in the plan's margin on the desk's DoCmd, the
// preview pausing there with the thread's arrow on it, an edit while paused, Step to the end, and
// what the runtime reports (a gesture out of reach) in the diagnostics panel, linked to its
// instruction.
#include <QComboBox>
#include <QDir>
#include <QListView>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

#include "diagnosticspanel.h"
#include "editors/behavioreditor.h"
#include "editors/planmodel.h"
#include "guitest.h"
#include "mainwindow.h"
#include "objectview.h"
#include "planmonitor.h"
#include "previewpanel.h"
#include "previewtimeline.h"
#include "somod/runtime/actor/articulatedactor.h"
#include "undocommands.h"

using namespace somod;
using namespace somod::editor;

namespace {

constexpr int open1 = 4;   // the desk's behavior open_1
constexpr int doGest = 3;  // its UserDoGest gest1 LeftHand
constexpr int doCmd = 5;   // its DoCmd open_1

QVector3D leftWrist(const runtime::Scene& scene)
{
    const auto& actor = dynamic_cast<const runtime::ArticulatedActor&>(scene.user(0));
    const Eigen::Vector3d at = actor.handFrame(0).translation();
    return {float(at.x()), float(at.y()), float(at.z())};
}

}  // namespace

class PreviewMonitorTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        QVERIFY(folder_.isValid());
        window_ = std::make_unique<MainWindow>(folder_.path() + "/recovery");
        window_->resize(1600, 1000);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QVERIFY(window_->openFile(guitest::sourcePath("templates/desk/desk.so")));
        const auto& behavior = window_->document()->object().behaviors[open1];
        QCOMPARE(behavior.name, std::string("open_1"));
        QCOMPARE(behavior.plan[doCmd].name, std::string("DoCmd"));
        QCOMPARE(behavior.plan[doGest].name, std::string("UserDoGest"));
    }
    void cleanup() { window_.reset(); }

    void aBreakpointOnDoCmdPausesThePreviewThere();
    void whatTheRuntimeReportsIsInTheDiagnosticsLinkedToItsInstruction();

private:
    BehaviorEditor* behaviors() const { return qobject_cast<BehaviorEditor*>(window_->editor(FeatureKind::Behavior)); }
    // A click in the plan's margin on `row`.
    void clickMargin(int row)
    {
        auto* view = behaviors()->planView();
        const QRect rect = view->visualRect(view->model()->index(row, 0));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, QPoint(PlanDelegate::gutterWidth(view) / 2, rect.center().y()));
    }
    void askOpen1()
    {
        auto* panel = window_->preview();
        auto* interactions = panel->findChild<QComboBox*>("previewInteractions");
        interactions->setCurrentIndex(interactions->findText("open_1"));
        QTest::mouseClick(panel->findChild<QPushButton*>("previewAsk"), Qt::LeftButton);
        QCOMPARE(panel->session().requests().size(), std::size_t(1));
    }

    // The window with the 3D view's frame painted in.
    void shoot(const QString& name)
    {
        QDir().mkpath(SOMOD_SCREENSHOTS);
        QVERIFY(window_->objectView()->grabWithView(window_.get()).save(QString(SOMOD_SCREENSHOTS) + "/" + name + ".png"));
    }

    QTemporaryDir folder_;
    std::unique_ptr<MainWindow> window_;
};

void PreviewMonitorTest::aBreakpointOnDoCmdPausesThePreviewThere()
{
    window_->select(FeatureKind::Behavior, open1);
    auto* editor = behaviors();
    QVERIFY(editor && editor->isVisible());
    auto* monitor = window_->preview()->monitor();
    const int selected = editor->currentInstruction();
    clickMargin(doCmd);
    QVERIFY(monitor->hasBreakpoint(open1, doCmd));
    QVERIFY(editor->planModel()->index(doCmd, 0).data(PlanModel::BreakpointRole).toBool());
    QCOMPARE(editor->currentInstruction(), selected);  // a click in the margin selects nothing
    clickMargin(doGest);
    clickMargin(doGest);  // on and off again
    QVERIFY(!monitor->hasBreakpoint(open1, doGest));

    // Ask for open_1 by test1 and play: the preview pauses the frame the thread reaches DoCmd.
    auto* panel = window_->preview();
    askOpen1();
    QTest::mouseClick(panel->findChild<QPushButton*>("previewPlay"), Qt::LeftButton);
    QVERIFY(panel->playing());
    QTRY_VERIFY_WITH_TIMEOUT(!panel->playing(), 30000);
    QVERIFY2(panel->status().contains("breakpoint on open_1, instruction 6 (DoCmd)"), qPrintable(panel->status()));
    const auto& executed = panel->session().record().lastExecuted();
    QVERIFY(std::any_of(executed.begin(), executed.end(), [](const PreviewRecord::Executed& e) {
        return e.behavior == open1 && e.instruction == doCmd;
    }));
    const auto paused = panel->session().frame();
    // The thread's arrow is on DoCmd, waiting for its command; the editor shows that instruction.
    const QStringList here = editor->planModel()->index(doCmd, 0).data(PlanModel::ThreadsRole).toStringList();
    QCOMPARE(here, QStringList{"test1: open_1 (waits for a command)"});
    QVERIFY(editor->planModel()->index(doGest, 0).data(PlanModel::ThreadsRole).toStringList().isEmpty());
    QCOMPARE(editor->currentInstruction(), doCmd);
    // The timeline under the view follows: test1's request and its pos1, to this frame.
    auto* timeline = window_->findChild<PreviewTimeline*>("previewTimeline");
    QVERIFY(timeline && timeline->isVisible());
    QVERIFY2(timeline->rowLabels().contains("test1: open_1"), qPrintable(timeline->rowLabels().join(", ")));
    QVERIFY(timeline->rowLabels().contains("slot pos1"));
    QCOMPARE(panel->session().record().end(), paused);
    shoot("preview-breakpoint");

    // While paused, the gesture's hand 80 mm up: played again to the same frame, the hand follows.
    const auto& scene = [&]() -> const runtime::Scene& { return panel->session().player()->scene(); };
    const QVector3D before = leftWrist(scene());
    auto gest1 = window_->document()->object().gestures[0];
    QCOMPARE(gest1.name, std::string("gest1"));
    gest1.handMatrix.at(3, 1) += 80;
    window_->document()->undoStack()->push(new ChangeFeature<FeatureKind::Gesture>(window_->document(), 0, gest1, "up"));
    QCOMPARE(panel->session().frame(), paused);
    QVERIFY(!panel->playing());
    const QVector3D after = leftWrist(scene());
    QVERIFY2(after.y() - before.y() > 40, qPrintable(QString("the hand rose %1 mm").arg(after.y() - before.y())));

    // Step: DoCmd is open_1's last instruction, so on to the end of the request.
    QTest::mouseClick(panel->findChild<QPushButton*>("previewStep"), Qt::LeftButton);
    QVERIFY(panel->session().frame() > paused);
    QVERIFY(panel->session().player()->finished());
    QCOMPARE(runtime::toString(scene().requestState(0).status), std::string_view("done"));
    QVERIFY(monitor->threads().empty());
    QVERIFY(editor->planModel()->index(doCmd, 0).data(PlanModel::ThreadsRole).toStringList().isEmpty());
    // Next frame is one frame.
    const auto end = panel->session().frame();
    QTest::mouseClick(panel->findChild<QPushButton*>("previewNextFrame"), Qt::LeftButton);
    QCOMPARE(panel->session().frame(), end + 1);
}

void PreviewMonitorTest::whatTheRuntimeReportsIsInTheDiagnosticsLinkedToItsInstruction()
{
    auto* panel = window_->preview();
    auto* diagnostics = window_->diagnosticsPanel();
    const int validatorRows = diagnostics->topLevelItemCount();  // pos_desk is unused: a warning
    // gest1's hand 3 m up: out of the test actor's reach.
    auto gest1 = window_->document()->object().gestures[0];
    gest1.handMatrix.at(3, 1) += 3000;
    window_->document()->undoStack()->push(new ChangeFeature<FeatureKind::Gesture>(window_->document(), 0, gest1, "up"));
    askOpen1();
    for (int i = 0; i < 1500 && !panel->session().player()->finished(); ++i)
        panel->step();
    const auto& scene = panel->session().player()->scene();
    QCOMPARE(runtime::toString(scene.requestState(0).status), std::string_view("failed"));
    QVERIFY(scene.requestState(0).reason.find("out of reach") != std::string::npos);

    // The reach's error and the failure, after the validator's rows, each about UserDoGest.
    QCOMPARE(diagnostics->topLevelItemCount(), validatorRows + 2);
    QTreeWidgetItem* reach = diagnostics->topLevelItem(validatorRows);
    QTreeWidgetItem* failed = diagnostics->topLevelItem(validatorRows + 1);
    QVERIFY2(reach->text(1).contains("test1: open_1: gesture 'gest1' (LeftHand) out of reach by"), qPrintable(reach->text(1)));
    QVERIFY2(failed->text(1).contains("test1: open_1: failed: gesture 'gest1' out of reach by"), qPrintable(failed->text(1)));
    QVERIFY2(reach->text(0).contains("open_1") && reach->text(0).contains("4"), qPrintable(reach->text(0)));
    // Activating the report selects the instruction in the behavior editor.
    diagnostics->setCurrentItem(failed);
    emit diagnostics->itemActivated(failed, 0);
    QVERIFY(window_->currentKind() == FeatureKind::Behavior);
    QCOMPARE(window_->currentIndex(), open1);
    QCOMPARE(behaviors()->currentInstruction(), doGest);
    shoot("preview-report");

    // Undo: the gesture in reach again, the preview played again, the reports gone.
    window_->document()->undoStack()->undo();
    QCOMPARE(runtime::toString(panel->session().player()->scene().requestState(0).status), std::string_view("done"));
    QCOMPARE(diagnostics->topLevelItemCount(), validatorRows);
}

QTEST_MAIN(PreviewMonitorTest)
#include "previewmonitor_test.moc"
