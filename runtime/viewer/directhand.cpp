#include "directhand.h"

#include <cmath>

#include "somod/runtime/directuser.h"
#include "somod/runtime/scene.h"
#include "viewmath.h"

namespace somod::viewer {

DirectHand::DirectHand(runtime::Scene& scene, const QVector3D& eye, const QVector3D& at)
    : scene_(scene),
      user_(scene.addUser(std::make_unique<runtime::DirectUser>(
          "you", runtime::Vector(eye.x(), 0, eye.z()),
          std::atan2(double(at.x() - eye.x()), double(at.z() - eye.z()))))),
      interaction_(scene, user_),
      position_(at)
{
}

void DirectHand::moveAlongRay(const QVector3D& origin, const QVector3D& direction, const QVector3D& forward)
{
    const float facing = QVector3D::dotProduct(direction, forward);
    if (std::abs(facing) < 1e-4f)
        return;
    const float t = QVector3D::dotProduct(position_ - origin, forward) / facing;
    if (t > 0)
        position_ = origin + direction * t;
}

void DirectHand::moveTo(const QVector3D& position)
{
    position_ = position;
}

void DirectHand::push(const QVector3D& forward, float mm)
{
    position_ += forward.normalized() * mm;
}

void DirectHand::turn(float yawDegrees, float pitchDegrees)
{
    yaw_ += yawDegrees;
    pitch_ = std::clamp(pitch_ + pitchDegrees, -90.f, 90.f);
}

QMatrix4x4 DirectHand::frame() const
{
    QMatrix4x4 m;
    m.translate(position_);
    m.rotate(yaw_, 0, 1, 0);
    m.rotate(pitch_, 0, 0, 1);
    return m;
}

std::optional<std::uint32_t> DirectHand::update()
{
    auto& user = dynamic_cast<runtime::DirectUser&>(scene_.user(user_));
    user.setHand(runtime::Vector(position_.x(), position_.y(), position_.z()));
    const auto started = interaction_.update();
    if (started)
        ++started_;
    return started;
}

std::vector<view::HandClueDrawing::Clue> DirectHand::clues() const
{
    std::vector<view::HandClueDrawing::Clue> drawn;
    for (const auto& clue : interaction_.clues()) {
        const auto& gesture = scene_.gesture(clue.instance, clue.gesture.gesture);
        // The hand the gesture was modeled for, as somod draws it: its frame is that hand's.
        drawn.push_back({view::toQtMatrix(clue.frame.matrix()), gesture.handShape, gesture.modeledFor == Hand::Right,
                         clue.current});
    }
    return drawn;
}

}  // namespace somod::viewer
