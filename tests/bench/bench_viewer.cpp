// soview's speed (issue 14, docs/soview.md): the thesis' ACE ran a lab of about 90 smart objects
// at 25 Hz. A lab of 30 desks, 30 computers and 30 chairs with 10 articulated actors interacting,
// in soview's own window at 1280x720 under whatever OpenGL the machine has (Mesa's llvmpipe under
// Xvfb): the frame (simulation and drawing), the simulation part, and the same window with an
// empty scene measured in the same run; and opening the computer scenario to its first frame.
// The peers are the budgets, and the empty scene.
#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QRenderSettings>
#include <cstdio>
#include <fstream>
#include <optional>

#include "benchreport.h"
#include "framecounter.h"
#include "scenedrawing.h"
#include "somod/runtime/scenario.h"
#include "viewerwindow.h"

using namespace somod;

namespace {

const std::filesystem::path source = SOMOD_SOURCE_DIR;

// The lab: 30 stations of a desk, a computer and a chair, 6 by 5, 5 m by 4 m apart; 10 actors,
// each at a station of its own, opening and closing the desk's drawers and ejecting, taking,
// putting back and pushing in the computer's floppy, one request after the other, for longer
// than a run measures.
runtime::Scenario lab()
{
    runtime::Scenario s;
    s.frames = 100000;
    for (int station = 0; station < 30; ++station) {
        const double x = (station % 6 - 2.5) * 5000, z = (station / 6 - 2) * 4000.0;
        const std::string n = std::to_string(station);
        s.objects.push_back({"desk" + n, source / "templates/desk/desk.so", runtime::Vector(x, 0, z), 0, {}});
        s.objects.push_back({"computer" + n, source / "templates/computer/computer.so",
                             runtime::Vector(x + 2200, 0, z), 0, {}});
        s.objects.push_back({"chair" + n, source / "templates/chair/chair.so", runtime::Vector(x + 1000, 0, z + 1600),
                             180, {}});
    }
    const char* desk[] = {"open_1", "close_1", "open_2", "close_2", "open_3", "close_3"};
    const char* computer[] = {"eject_floppy", "take_floppy", "put_floppy", "push_floppy"};
    for (std::size_t a = 0; a < 10; ++a) {
        const std::size_t station = a * 3;  // stations 0, 3, ... 27
        const auto& at = s.objects[station * 3].position;
        s.actors.push_back({"actor" + std::to_string(a), at + runtime::Vector(500, 0, 1800), 180, 1200, {}});
        for (int round = 0; round < 4; ++round) {
            for (const char* name : desk)
                s.requests.push_back({0, a, station * 3, name, std::nullopt,
                                      s.requests.empty() || s.requests.back().actor != a
                                          ? std::nullopt
                                          : std::optional<std::size_t>(s.requests.size() - 1),
                                      {}, {}});
            for (const char* name : computer)
                s.requests.push_back({0, a, station * 3 + 1, name, std::nullopt, s.requests.size() - 1, {}, {}});
        }
    }
    return s;
}

// A scenario written where soview can open it.
std::filesystem::path write(const runtime::Scenario& scenario, const QTemporaryDir& dir, const char* name)
{
    const std::filesystem::path file = dir.filePath(name).toStdString();
    std::ofstream(file) << runtime::writeScenario(scenario, file.parent_path());
    return file;
}

struct FrameCost {
    std::optional<double> frameMs;       // a drawn frame, with a simulation step in it
    std::optional<double> simulationMs;  // the runtime's part of a frame
    std::optional<double> updateMs;      // the drawing's update from the Scene
};

// soview plays one simulation step per drawn frame (Qt3D draws continuously; its frame action
// steps the scene) for `seconds`.
FrameCost play(viewer::ViewerWindow& window, double seconds)
{
    auto* qt3d = static_cast<Qt3DExtras::Qt3DWindow*>(window.renderWindow());
    qt3d->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);
    window.capture();  // the scene is up
    const auto simulation0 = window.simulationNanoseconds();
    const auto update0 = window.drawingUpdateNanoseconds();
    const auto stepped0 = window.framesStepped();
    const auto count = bench::countFrames(window.rootEntity(), seconds, [&] { window.stepFrame(); });
    const int frames = count.frames;
    const double elapsed = count.milliseconds;
    FrameCost cost;
    const auto stepped = window.framesStepped() - stepped0;
    if (frames > 0)
        cost.frameMs = elapsed / frames;
    if (stepped > 0) {
        cost.simulationMs = double(window.simulationNanoseconds() - simulation0) / 1e6 / double(stepped);
        cost.updateMs = double(window.drawingUpdateNanoseconds() - update0) / 1e6 / double(stepped);
    }
    std::printf("%d frames drawn, %lld stepped in %.1f s\n", frames, static_cast<long long>(stepped), elapsed / 1000);
    return cost;
}

}  // namespace

int main(int argc, char** argv)
{
    const bool quick = bench::takeQuickFlag(argc, argv);
    QApplication app(argc, argv);
    QTemporaryDir dir;
    const double seconds = quick ? 4 : 15;

    // Opening the computer scenario to its first drawn frame, as soview does.
    std::optional<double> openMs;
    {
        viewer::ViewerWindow window;
        window.resize(1900, 800);
        window.show();
        QElapsedTimer timer;
        timer.start();
        std::vector<Diagnostic> diagnostics;
        if (window.open({source / "tests/scenarios/computer_floppy.json"}, diagnostics) && !window.capture().isNull())
            openMs = double(timer.nsecsElapsed()) / 1e6;
    }

    // The empty scene, then the lab, in one window at 1280x720.
    viewer::ViewerWindow window;
    window.resize(1900, 800);
    window.show();
    std::vector<Diagnostic> diagnostics;
    runtime::Scenario empty;
    empty.frames = 100000;
    if (!window.open({write(empty, dir, "empty.json")}, diagnostics)) {
        std::fprintf(stderr, "cannot open the empty scene\n");
        return 1;
    }
    window.setViewSize({1280, 720});
    const QSize size = window.renderWindow()->size();
    std::printf("render window %dx%d\n", size.width(), size.height());
    const auto emptyCost = play(window, seconds);

    if (!window.open({write(lab(), dir, "lab.json")}, diagnostics)) {
        for (const auto& d : diagnostics)
            std::fprintf(stderr, "%s\n", d.toString().c_str());
        return 1;
    }
    window.setStandardView(view::OrbitCamera::Standard::Iso);
    window.frameAll();
    std::size_t pieces = 0, vertices = 0;
    for (std::size_t a = 0; a < window.drawing().actorCount(); ++a)
        for (const auto& piece : window.drawing().actor(a).pieces()) {
            ++pieces;
            vertices += piece.mesh->vertexCount();
        }
    std::printf("lab: %zu objects, %zu actors (%zu pieces, %zu vertices), %zu requests\n",
                window.drawing().objectCount(), window.drawing().actorCount(), pieces, vertices,
                window.player().scenario().requests.size());
    const auto labCost = play(window, seconds);
    std::size_t running = 0;
    for (std::uint32_t r = 0; r < window.player().scene().requestCount(); ++r)
        running += window.player().scene().requestState(r).status == runtime::RequestStatus::Running;
    std::printf("at the end: frame %lld, %zu requests running\n",
                static_cast<long long>(window.player().scene().frame()), running);

    const std::string machine = "1280x720, Mesa";
    return bench::printReport(
        "bench_viewer",
        {{"lab frame, 90 objects and 10 actors, simulation and drawing, " + machine, labCost.frameMs, 40,
          "budget (issue 14)", "ms", 1.0},
         {"lab frame's simulation (requests and Scene::step)", labCost.simulationMs, 2, "budget (issue 14)", "ms", 1.0},
         {"lab frame's drawing update from the Scene (CPU)", labCost.updateMs, labCost.frameMs, "the lab's frame",
          "ms", std::nullopt},
         {"lab frame against the empty scene's, " + machine, labCost.frameMs, emptyCost.frameMs,
          "empty scene, same window", "ms", std::nullopt},
         {"open the computer scenario to its first frame", openMs, 1000, "budget (issue 14)", "ms", 1.0}});
}
