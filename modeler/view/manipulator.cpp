#include "manipulator.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>
#include <QtMath>

#include "picking.h"
#include "qt3dmeshes.h"
#include "shapes.h"

namespace somod::view {
namespace {

const QColor axisColors[3] = {QColor(230, 50, 50), QColor(50, 190, 50), QColor(60, 100, 240)};
const QVector3D axisVectors[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
constexpr float unit = 100;       // the handles are built this long and scaled
constexpr float grabPixels = 9;   // how near the mouse must be to a handle
constexpr float ringSamples = 48;

Qt3DCore::QEntity* handleEntity(Qt3DCore::QEntity* parent, const RenderMesh& mesh)
{
    auto* entity = new Qt3DCore::QEntity(parent);
    entity->addComponent(makeRenderer(mesh, entity));
    auto* material = new Qt3DExtras::QPhongMaterial(entity);
    material->setDiffuse(mesh.color);
    material->setAmbient(mesh.color.darker(160));
    entity->addComponent(material);
    return entity;
}

}  // namespace

Manipulator::Manipulator(Qt3DCore::QEntity* parent, Qt3DRender::QLayer* layer)
{
    root_ = new Qt3DCore::QEntity(parent);
    transform_ = new Qt3DCore::QTransform(root_);
    root_->addComponent(transform_);
    root_->addComponent(layer);
    translateHandles_ = new Qt3DCore::QEntity(root_);
    rotateHandles_ = new Qt3DCore::QEntity(root_);
    for (int a = 0; a < 3; ++a) {
        const QVector3D v = axisVectors[a] * unit;
        MeshBuilder arrow;
        arrow.cylinder({0, 0, 0}, v * 0.78f, unit * 0.025f, unit * 0.025f, 10);
        arrow.cylinder(v * 0.78f, v, unit * 0.08f, 0, 16);
        auto* handle = handleEntity(translateHandles_, arrow.build(axisColors[a]));
        handle->addComponent(layer);
        MeshBuilder ring;
        ring.torus({0, 0, 0}, axisVectors[a], unit * 0.8f, unit * 0.02f, 64);
        handle = handleEntity(rotateHandles_, ring.build(axisColors[a]));
        handle->addComponent(layer);
    }
    hide();
}

void Manipulator::setMode(Mode mode)
{
    mode_ = mode;
    translateHandles_->setEnabled(visible_ && mode_ == Mode::Translate);
    rotateHandles_->setEnabled(visible_ && mode_ == Mode::Rotate);
}

float Manipulator::handleLength(const OrbitCamera& camera) const
{
    // About a sixth of the view's height, wherever the camera is.
    const float depth = std::max(1.f, (center_ - camera.eye()).length());
    return depth * std::tan(qDegreesToRadians(camera.fieldOfView) / 2) * 0.35f;
}

void Manipulator::show(const QVector3D& center, const OrbitCamera& camera)
{
    center_ = center;
    visible_ = true;
    size_ = handleLength(camera);
    QMatrix4x4 m;
    m.translate(center);
    m.scale(size_ / unit);
    transform_->setMatrix(m);
    setMode(mode_);
}

void Manipulator::hide()
{
    visible_ = false;
    dragAxis_.reset();
    setMode(mode_);
}

QPointF Manipulator::handlePoint(const OrbitCamera& camera, int axis) const
{
    if (mode_ == Mode::Translate)
        return camera.project(center_ + axisVectors[axis] * size_ * 0.9f).toPointF();
    // A point of the ring that faces the camera.
    const QVector3D toEye = (camera.eye() - center_).normalized();
    QVector3D along = toEye - axisVectors[axis] * QVector3D::dotProduct(toEye, axisVectors[axis]);
    if (along.lengthSquared() < 1e-6f)
        along = QVector3D::crossProduct(axisVectors[axis], QVector3D(0, 1, 0.3f)).normalized();
    // A quarter turn from the point nearest the eye, so it does not hide behind the centre.
    const QVector3D side = QVector3D::crossProduct(axisVectors[axis], along.normalized());
    return camera.project(center_ + side.normalized() * size_ * 0.8f).toPointF();
}

std::optional<int> Manipulator::handleAt(const OrbitCamera& camera, const QPointF& pixel) const
{
    if (!visible_)
        return std::nullopt;
    std::optional<int> best;
    float nearest = grabPixels;
    const QPointF c = camera.project(center_).toPointF();
    for (int a = 0; a < 3; ++a) {
        float d = 1e9f;
        if (mode_ == Mode::Translate) {
            d = distanceToSegment(pixel, c, camera.project(center_ + axisVectors[a] * size_).toPointF());
        } else {
            const QVector3D u = axisVectors[(a + 1) % 3], v = axisVectors[(a + 2) % 3];
            QPointF previous;
            for (int i = 0; i <= int(ringSamples); ++i) {
                const float t = 2 * float(M_PI) * float(i) / ringSamples;
                const QPointF p =
                    camera.project(center_ + (u * std::cos(t) + v * std::sin(t)) * size_ * 0.8f).toPointF();
                if (i > 0)
                    d = std::min(d, distanceToSegment(pixel, previous, p));
                previous = p;
            }
        }
        if (d < nearest) {
            nearest = d;
            best = a;
        }
    }
    return best;
}

void Manipulator::beginDrag(int axis, const OrbitCamera&, const QPointF& pixel)
{
    dragAxis_ = axis;
    dragStart_ = dragLast_ = pixel;
    turned_ = 0;
}

double Manipulator::snapped(double value, double step) const
{
    return snap && step > 0 ? std::round(value / step) * step : value;
}

Displacement Manipulator::drag(const OrbitCamera& camera, const QPointF& pixel)
{
    Displacement d;
    if (!dragAxis_)
        return d;
    const int a = *dragAxis_;
    d.axis = toVec3(axisVectors[a]);
    d.center = toVec3(center_);
    const QPointF c = camera.project(center_).toPointF();
    if (mode_ == Mode::Translate) {
        d.type = Displacement::Type::Translate;
        // The mouse's travel along the handle as the screen shows it.
        const QPointF end = camera.project(center_ + axisVectors[a] * size_).toPointF();
        const QPointF screenAxis = end - c;
        const double length2 = QPointF::dotProduct(screenAxis, screenAxis);
        if (length2 < 1)
            return d;  // the axis points at the eye
        d.amount = snapped(QPointF::dotProduct(pixel - dragStart_, screenAxis) / length2 * double(size_),
                           translateStep);
        return d;
    }
    d.type = Displacement::Type::Rotate;
    const auto angleOf = [&](const QPointF& p) { return std::atan2(-(p.y() - c.y()), p.x() - c.x()); };
    double step = qRadiansToDegrees(angleOf(pixel) - angleOf(dragLast_));
    while (step > 180)
        step -= 360;
    while (step < -180)
        step += 360;
    turned_ += step;
    dragLast_ = pixel;
    double turn = turned_;
    // Counter-clockwise on the screen turns positively about an axis towards the eye.
    if (QVector3D::dotProduct(axisVectors[a], camera.eye() - center_) < 0)
        turn = -turn;
    d.amount = snapped(turn, rotateStep);
    return d;
}

}  // namespace somod::view
