// The 3D view's speed (issue 6): opening the desk with its geometry up to the first frame
// drawn, and the time of a frame at 1280x720 with 100 desks in the scene, under whatever
// OpenGL the machine has (Mesa's llvmpipe under Xvfb). The peers are the budgets.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <QWindow>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QRenderSettings>
#include <algorithm>
#include <cstdio>
#include <optional>

#include "benchreport.h"
#include "framecounter.h"
#include "document.h"
#include "objectview.h"

using namespace somod;

namespace {

// Milliseconds per frame: the view renders continuously (every frame draws everything anew)
// for `seconds`, and Qt3D's frame action counts the frames; none when no frame was drawn.
std::optional<double> frameTime(view::ObjectView& view, double seconds)
{
    view.frameAll();
    view.capture();  // the scene is up
    const auto count = bench::countFrames(view.rootEntity(), seconds);
    return count.frames > 0 ? std::optional(count.milliseconds / count.frames) : std::nullopt;
}

// Milliseconds from asking for a frame to having it read back, the slowest path a test takes;
// none when a frame could not be read back.
std::optional<double> captureTime(view::ObjectView& view, int frames)
{
    view.capture();
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < frames; ++i)
        if (view.capture().isNull())
            return std::nullopt;
    return double(timer.nsecsElapsed()) / 1e6 / frames;
}

// The render window at exactly width x height.
void sizeRenderWindow(view::ObjectView& view, int width, int height)
{
    for (int attempt = 0; attempt < 3; ++attempt) {
        const QSize now = view.renderWindow()->size();
        view.resize(view.size() + QSize(width - now.width(), height - now.height()));
        QApplication::processEvents();
    }
}

}  // namespace

int main(int argc, char** argv)
{
    QElapsedTimer sinceStart;
    sinceStart.start();
    const bool quick = bench::takeQuickFlag(argc, argv);
    QApplication app(argc, argv);
    const QString desk = QString(SOMOD_SOURCE_DIR) + "/templates/desk/desk.so";

    // Opening: the view up, the desk read with its geometry, the first frame captured.
    view::ObjectView view;
    view.resize(1280, 800);
    view.show();
    QElapsedTimer opening;
    opening.start();
    std::vector<Diagnostic> diagnostics;
    auto document = editor::Document::open(desk, diagnostics);
    if (!document) {
        std::fprintf(stderr, "cannot open %s\n", qPrintable(desk));
        return 1;
    }
    view.setDocument(document.get());
    if (view.capture().isNull()) {
        std::fprintf(stderr, "no frame was drawn\n");
        return 1;
    }
    const double openMs = double(opening.nsecsElapsed()) / 1e6;
    const double startMs = double(sinceStart.nsecsElapsed()) / 1e6;
    std::size_t triangles = 0;
    for (const auto& item : view.scene().items())
        for (const auto& mesh : item.shape->meshes)
            triangles += mesh->triangles.size() / 3;
    std::printf("desk: %zu parts, %zu triangles with the glyphs, %s\n", document->object().parts.size(), triangles,
                view.scene().warnings().isEmpty() ? "all with their geometry"
                                                  : qPrintable(view.scene().warnings().join("; ")));

    sizeRenderWindow(view, 1280, 720);
    const QSize size = view.renderWindow()->size();
    std::printf("render window %dx%d\n", size.width(), size.height());
    auto* window = static_cast<Qt3DExtras::Qt3DWindow*>(view.renderWindow());
    window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);
    const double seconds = quick ? 4 : 15;
    const auto oneDesk = frameTime(view, seconds);
    const auto oneCapture = captureTime(view, quick ? 10 : 30);

    // 100 desks, 10 by 10, 2.5 m apart.
    std::vector<QMatrix4x4> placements;
    for (int row = 0; row < 10; ++row)
        for (int column = 0; column < 10; ++column) {
            QMatrix4x4 m;
            m.translate(float(column - 5) * 2500.f, 0, float(row - 5) * 2500.f);
            placements.push_back(m);
        }
    view.scene().rebuild(document->object(), document->fileName(), placements);
    const auto hundredDesks = frameTime(view, seconds);

    const std::string machine = "1280x720, Mesa";
    return bench::printReport("bench_view",
                       {{"open desk with geometry to first frame", openMs, 1000, "budget (issue 6)", "ms", 1.0},
                        {"process start to first desk frame", startMs, 1000, "budget (issue 6)", "ms", std::nullopt},
                        {"frame, 1 desk, " + machine, oneDesk, 20, "budget (issue 6)", "ms", std::nullopt},
                        {"frame read back, 1 desk, " + machine, oneCapture, 20, "budget (issue 6)", "ms", std::nullopt},
                        {"frame, 100 desks, " + machine, hundredDesks, 20, "budget (issue 6)", "ms", 1.0}});
}
