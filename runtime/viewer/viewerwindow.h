#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QStringList>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cameradrag.h"
#include "orbitcamera.h"
#include "somod/common/diagnostic.h"

class QAction;
class QComboBox;
class QDockWidget;
class QEventLoop;
class QMenu;
class QLabel;
class QTimer;
class QTreeWidget;
class QVector3D;

namespace Qt3DCore {
class QEntity;
}
namespace somod::runtime {
class AgWorld;
struct AgView;
class ScenarioPlayer;
class Scene;
}  // namespace somod::runtime

namespace somod::view {
class PartGeometry;
class SceneDrawing;
class ViewWindow;
}  // namespace somod::view

namespace somod::viewer {

class DirectHand;
class InteractionPanel;
class PythonConsole;
class PythonSession;

// soview's window (docs/soview.md; thesis chapter 6, ACE's viewer): the simulation drawn in 3D,
// played at its frame rate times the chosen speed, with play, pause, one frame, the frame
// number, camera presets and a camera that follows an actor; a panel shows each request's
// state and the variables of every object, live. It steps the runtime's Scene through a
// ScenarioPlayer and draws what the Scene holds: it has no simulation of its own.
class ViewerWindow final : public QMainWindow {
    Q_OBJECT
public:
    explicit ViewerWindow(QWidget* parent = nullptr);
    ~ViewerWindow() override;

    // Opens a scenario or objects (viewersession.h); false with the diagnostics when it cannot.
    bool open(const std::vector<std::filesystem::path>& files, std::vector<Diagnostic>& diagnostics);

    void play();
    void pause();
    bool playing() const;
    // One frame: the scenario's next frame, and once it is finished the scene goes on alone
    // (object control keeps running).
    void stepFrame();
    // Plays until the scenario is finished or at `frames`, as `sotool play --frames` does, and draws the end.
    void playHeadless(std::int64_t frames);
    void setSpeed(double factor);
    double speed() const { return speed_; }
    // What the interaction window does (thesis figure 6.8): a request of an interaction by an
    // actor or by none, an actor added standing at a floor point (facing the chosen object), a
    // walk. Each goes into the scenario played, so that saving it replays to the same end. False,
    // with the reason on the status bar, when the scenario refuses it.
    bool startInteraction(std::size_t object, const QString& interaction, std::optional<std::size_t> actor);
    bool addActorAt(const QVector3D& floor);
    bool walkTo(std::size_t actor, const QVector3D& floor);
    // The scenario played so far (its requests with their frames, ending at this frame) as a file
    // that `sotool play` replays to the same end; false with the reason.
    bool saveScenario(const QString& path, QString& error);
    // The point of the floor (y = 0) under a pixel of the 3D view, if it looks at the floor there.
    std::optional<QVector3D> floorPoint(const QPointF& pixel) const;
    InteractionPanel& interactionPanel() const { return *interaction_; }
    // Direct interaction: the person's virtual hand (a direct user of the scene, added the
    // first time) on or off; null while off.
    void setDirectHand(bool on);
    DirectHand* directHand() const { return handOn_ ? hand_.get() : nullptr; }

    // -1: the free camera; else the actor the camera follows.
    void follow(int actor);
    void setStandardView(view::OrbitCamera::Standard standard);
    void frameAll();
    // The chosen object (the interaction window's) filling the view.
    void frameObject();

    // Python (viewerpython.cpp; docs/soview.md, "Scripts and the Python console"): aglib's world
    // drawn and played instead of a scenario, a script run in it on the GUI thread with each of
    // its frames drawn, and the console's lines run in it. startPython makes the world (with the
    // script's arguments for cmdline()) and shows it.
    void startPython(std::filesystem::path script = {}, std::vector<std::string> args = {});
    // Runs the script given to startPython; its frames come at the play speed (paused, one a
    // Step) or, unpaced, as fast as they are drawn. It leaves the scene playing on. False when
    // the script raised (the traceback is in the console, its last line on the status bar).
    bool runScript();
    // Headless: the script unpaced, stopped at `frames` (its KeyboardInterrupt is no failure),
    // then the scene on until nothing walks or interacts or at `frames`. False when it raised.
    bool runScriptHeadless(std::int64_t frames);
    void setPaced(bool paced) { paced_ = paced; }
    // A console line, run as Python's interactive mode runs it; it is drawn as it plays.
    void runLine(const QString& line);
    runtime::AgWorld* world() const { return world_; }
    PythonConsole& console() const { return *console_; }
    // The scene shown: the scenario's, or the Python world's; null when nothing is open.
    const runtime::Scene* shownScene() const;

    const runtime::ScenarioPlayer& player() const { return *player_; }
    const view::SceneDrawing& drawing() const { return *drawing_; }
    const view::OrbitCamera& camera() const { return camera_; }
    // The next frame as drawn (the 3D view only), and the window with it painted in.
    QImage capture();
    QImage grabWithView();
    QWindow* renderWindow() const;
    // Resizes the window so that its 3D view is `size` (once shown; the screen permitting).
    void setViewSize(const QSize& size);
    Qt3DCore::QEntity* rootEntity() const;
    // What the frames stepped so far cost the CPU (bench_viewer): the runtime's part (the
    // scenario's requests and Scene::step) and the drawing's update from the Scene, in ns.
    qint64 simulationNanoseconds() const { return simulationNs_; }
    qint64 drawingUpdateNanoseconds() const { return drawingNs_; }
    std::int64_t framesStepped() const { return framesStepped_; }

signals:
    void frameShown(qint64 frame);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void createConsole(QMenu* file, QMenu* view);
    void showWorld();
    void leaveWorld();
    void stepWorld();
    void scriptFrame();
    void showWorldView();
    void wake();
    void reportScript(bool raised, bool stopped, const QString& error);
    void createToolBar();
    void createPanel();
    void showFrame();
    void updateCamera();
    void updatePanel();
    void updateThreads();
    void click(const QPointF& pixel);
    void showHands();
    bool handEvent(QEvent* event);
    void rebuildFollowList();

    std::unique_ptr<view::ViewWindow> view_;
    QWidget* container_ = nullptr;
    std::unique_ptr<view::PartGeometry> geometry_;
    std::unique_ptr<view::SceneDrawing> drawing_;
    std::unique_ptr<runtime::ScenarioPlayer> player_;
    view::OrbitCamera camera_;
    view::CameraDrag cameraDrag_;
    QTimer* timer_ = nullptr;
    double speed_ = 1;
    int followed_ = -1;
    QVector3D followOffset_;  // from the followed actor's head to the camera's target
    QAction* playAction_ = nullptr;
    QAction* stepAction_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QComboBox* followBox_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    QTreeWidget* requests_ = nullptr;
    QTreeWidget* variables_ = nullptr;
    QTreeWidget* threads_ = nullptr;
    InteractionPanel* interaction_ = nullptr;
    std::optional<std::size_t> shownObject_;  // whose variables the panel has open
    std::unique_ptr<DirectHand> hand_;
    bool handOn_ = false;
    qint64 simulationNs_ = 0;
    qint64 drawingNs_ = 0;
    std::int64_t framesStepped_ = 0;
    // Python.
    std::unique_ptr<PythonSession> python_;
    runtime::AgWorld* world_ = nullptr;  // the Python world shown, or null (a scenario, or nothing)
    PythonConsole* console_ = nullptr;
    QDockWidget* consoleDock_ = nullptr;
    QEventLoop* waiting_ = nullptr;  // while a script waits for its next frame
    bool frameDue_ = false;
    bool paced_ = true;
    bool headless_ = false;
    std::int64_t frameLimit_ = -1;
    std::unique_ptr<runtime::AgView> shownView_;  // the world's view settings last applied
};

}  // namespace somod::viewer
