#pragma once

#include <QColor>
#include <QImage>
#include <QList>
#include <QRect>
#include <QVector3D>
#include <array>
#include <optional>

class QAction;
class QKeyEvent;
class QWindow;
namespace Qt3DCore {
class QEntity;
}
namespace Qt3DExtras {
class Qt3DWindow;
}
namespace Qt3DRender {
class QCamera;
class QClearBuffers;
class QDirectionalLight;
class QLayer;
class QRenderCapture;
}  // namespace Qt3DRender

namespace somod::view {

class OrbitCamera;

// The Qt3D window that somod's 3D view and soview draw in (docs/view.md, "Frame graph"): the
// window with the samples software OpenGL can afford, its frame graph (one pass that clears
// and draws the scene, a second for the overlay layer, the capture last), the floor grid and
// axes, a light from over the viewer's shoulder and one from above, and the capture that
// tests and screenshots read. The window itself belongs to whoever embeds it
// (QWidget::createWindowContainer takes it).
class ViewWindow {
public:
    ViewWindow();
    ViewWindow(const ViewWindow&) = delete;
    ViewWindow& operator=(const ViewWindow&) = delete;

    Qt3DExtras::Qt3DWindow* window() const { return window_; }
    // Everything drawn hangs under the root; entities in the overlay layer are drawn after the
    // scene (the manipulator's handles).
    Qt3DCore::QEntity* root() const { return root_; }
    Qt3DRender::QLayer* overlay() const { return overlay_; }
    // Whether the overlay pass clears the depth first, so that it shows over everything (a
    // full-screen clear costs much under software OpenGL: only when there is an overlay).
    void setOverlayOverScene(bool over);

    // Sets Qt3D's camera and the head light from `camera`, whose viewport becomes the window's.
    void applyCamera(OrbitCamera& camera);
    // The floor grid and the axes shown or not (aglib's viewfloor and viewaxis).
    void showFloor(bool on);
    void showAxes(bool on);
    bool floorShown() const;
    bool axesShown() const;
    // Light 0 (the head light) or 1 (the one from above) given a direction and a colour, fixed
    // from then on (aglib's setlight); none: as it was made (the head light follows the camera).
    struct Light {
        QVector3D direction;
        QColor color;
    };
    void setLight(int id, const std::optional<Light>& light);
    // The next frame as rendered; null after `timeoutMs`. A frame asked for just after the scene
    // or the camera changed (markChanged) waits one more frame, so that it shows the change.
    QImage capture(int timeoutMs = 5000);
    void markChanged() { stale_ = true; }
    // `shot` (a widget grab, which leaves the Qt3D window out) with the next frame painted in
    // at `area`, where the window sits in it.
    QImage paintedInto(QImage shot, const QRect& area);

private:
    void createFrameGraph();

    Qt3DExtras::Qt3DWindow* window_ = nullptr;
    Qt3DCore::QEntity* root_ = nullptr;
    Qt3DRender::QCamera* camera_ = nullptr;
    Qt3DRender::QDirectionalLight* headLight_ = nullptr;
    Qt3DRender::QDirectionalLight* skyLight_ = nullptr;
    bool headLightFixed_ = false;
    Qt3DCore::QEntity* floor_ = nullptr;
    Qt3DCore::QEntity* axes_ = nullptr;
    Qt3DRender::QLayer* overlay_ = nullptr;
    Qt3DRender::QClearBuffers* overlayClear_ = nullptr;
    Qt3DRender::QRenderCapture* capture_ = nullptr;
    bool stale_ = true;
};

// The Qt3D window is not a widget: its key presses reach the shortcuts of `actions` through
// this, from the event filter of whoever embeds it. True when one was triggered.
bool triggerShortcut(const QKeyEvent& key, const QList<QAction*>& actions);

}  // namespace somod::view
