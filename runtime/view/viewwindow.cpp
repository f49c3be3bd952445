#include "viewwindow.h"

#include <QAction>
#include <QEventLoop>
#include <QKeyEvent>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QViewport>

#include <utility>

#include "orbitcamera.h"
#include "qt3dmeshes.h"

namespace somod::view {
namespace {

constexpr int defaultSamples = 4;

}  // namespace

ViewWindow::ViewWindow()
{
    // Qt 6.4's RHI renderer gives captures upside down under Mesa; the OpenGL one does not.
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER"))
        qputenv("QT3D_RENDERER", "opengl");
    window_ = new Qt3DExtras::Qt3DWindow;
    // Qt3DWindow asks for 8 samples; software OpenGL (Mesa's llvmpipe) pays for each of them on
    // every pixel. SOMOD_VIEW_SAMPLES overrides (0: no multisampling).
    QSurfaceFormat format = window_->format();
    format.setSamples(qEnvironmentVariableIsSet("SOMOD_VIEW_SAMPLES") ? qEnvironmentVariableIntValue("SOMOD_VIEW_SAMPLES")
                                                                        : defaultSamples);
    window_->setFormat(format);

    root_ = new Qt3DCore::QEntity;
    overlay_ = new Qt3DRender::QLayer(root_);
    overlay_->setRecursive(true);
    camera_ = window_->camera();
    createFrameGraph();

    floor_ = makeLinesEntity(floorGrid(4000, 100), root_);
    axes_ = makeLinesEntity(axes(600), root_);
    // A light from the camera and one from above, so that no face is black.
    auto* lights = new Qt3DCore::QEntity(root_);
    headLight_ = new Qt3DRender::QDirectionalLight(lights);
    headLight_->setIntensity(0.8f);
    skyLight_ = new Qt3DRender::QDirectionalLight(lights);
    setLight(1, std::nullopt);
    skyLight_->setIntensity(0.45f);
    lights->addComponent(headLight_);
    lights->addComponent(skyLight_);
    window_->setRootEntity(root_);
}

void ViewWindow::createFrameGraph()
{
    // The window's surface and camera; the scene, then the overlay over it, and the capture
    // last (a capture reads the frame as the branch it ends leaves it).
    auto* surface = new Qt3DRender::QRenderSurfaceSelector;
    surface->setSurface(window_);
    auto* viewport = new Qt3DRender::QViewport(surface);
    auto* cameraSelector = new Qt3DRender::QCameraSelector(viewport);
    cameraSelector->setCamera(camera_);
    auto* clear = new Qt3DRender::QClearBuffers(cameraSelector);
    clear->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clear->setClearColor(QColor(236, 238, 242));
    auto* sceneFilter = new Qt3DRender::QLayerFilter(clear);
    sceneFilter->addLayer(overlay_);
    sceneFilter->setFilterMode(Qt3DRender::QLayerFilter::DiscardAnyMatchingLayers);
    auto* overlayFilter = new Qt3DRender::QLayerFilter(cameraSelector);
    overlayFilter->addLayer(overlay_);
    overlayFilter->setFilterMode(Qt3DRender::QLayerFilter::AcceptAnyMatchingLayers);
    overlayClear_ = new Qt3DRender::QClearBuffers(overlayFilter);
    overlayClear_->setBuffers(Qt3DRender::QClearBuffers::None);
    capture_ = new Qt3DRender::QRenderCapture(overlayClear_);
    window_->setActiveFrameGraph(surface);
}

void ViewWindow::setOverlayOverScene(bool over)
{
    overlayClear_->setBuffers(over ? Qt3DRender::QClearBuffers::DepthBuffer : Qt3DRender::QClearBuffers::None);
}

void ViewWindow::applyCamera(OrbitCamera& camera)
{
    camera.viewport = window_->size().isEmpty() ? QSizeF(800, 600) : QSizeF(window_->size());
    camera_->lens()->setPerspectiveProjection(camera.fieldOfView, float(camera.viewport.width() / camera.viewport.height()),
                                              camera.nearPlane(), camera.farPlane());
    camera_->setPosition(camera.eye());
    camera_->setViewCenter(camera.target);
    camera_->setUpVector(camera.up());
    stale_ = true;
    // The head light comes from over the viewer's shoulder.
    const QVector3D forward = (camera.target - camera.eye()).normalized();
    if (!headLightFixed_)
        headLight_->setWorldDirection((forward + QVector3D(0, -0.4f, 0)).normalized());
}

void ViewWindow::showFloor(bool on)
{
    floor_->setEnabled(on);
}

void ViewWindow::showAxes(bool on)
{
    axes_->setEnabled(on);
}

bool ViewWindow::floorShown() const
{
    return floor_->isEnabled();
}

bool ViewWindow::axesShown() const
{
    return axes_->isEnabled();
}

void ViewWindow::setLight(int id, const std::optional<Light>& light)
{
    auto* lamp = id == 0 ? headLight_ : skyLight_;
    lamp->setColor(light ? light->color : QColor(Qt::white));
    if (id == 0)
        headLightFixed_ = light.has_value();  // else applyCamera points it again
    if (light)
        lamp->setWorldDirection(light->direction.normalized());
    else if (id == 1)
        lamp->setWorldDirection({0.3f, -1, -0.2f});
    stale_ = true;
}

QImage ViewWindow::capture(int timeoutMs)
{
    // The frame under way when entities come or the camera moves may not show it yet: then
    // the second frame is the one that does.
    if (std::exchange(stale_, false))
        capture(timeoutMs);
    auto* reply = capture_->requestCapture();
    QEventLoop loop;
    QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    if (!reply->isComplete())
        loop.exec();
    QImage image = reply->isComplete() ? reply->image() : QImage();
    delete reply;
    return image;
}

QImage ViewWindow::paintedInto(QImage shot, const QRect& area)
{
    const QImage scene = capture();
    if (!scene.isNull()) {
        QPainter painter(&shot);
        painter.drawImage(area, scene);
    }
    return shot;
}

bool triggerShortcut(const QKeyEvent& key, const QList<QAction*>& actions)
{
    const QKeySequence sequence(key.keyCombination());
    for (auto* action : actions)
        if (action->isEnabled() && action->shortcuts().contains(sequence)) {
            action->trigger();
            return true;
        }
    return false;
}

}  // namespace somod::view
