#pragma once

#include <QMatrix4x4>
#include <QVector3D>
#include <memory>
#include <optional>
#include <vector>

#include "handclues.h"
#include "somod/runtime/directinteraction.h"

namespace somod::runtime {
class Scene;
}

namespace somod::viewer {

// The person's virtual hand in soview (thesis chapter 7; docs/soview.md, "Direct interaction"):
// a DirectUser of the scene whose hand the mouse moves in the plane facing the camera through
// the hand, the wheel pushes along the view and keys turn; the runtime's DirectInteraction
// shows its clues and triggers their behaviors.
class DirectHand {
public:
    // Adds the direct user ("you", standing on the floor under `eye`) to the scene, the hand at `at`.
    DirectHand(runtime::Scene& scene, const QVector3D& eye, const QVector3D& at);

    // The mouse's ray moves the hand to where it meets the plane through the hand normal to `forward`.
    void moveAlongRay(const QVector3D& origin, const QVector3D& direction, const QVector3D& forward);
    void moveTo(const QVector3D& position);
    void push(const QVector3D& forward, float mm);
    void turn(float yawDegrees, float pitchDegrees);
    QVector3D position() const { return position_; }
    // The drawn hand: at its position, turned, fingers along +x (shapes.h: handMesh).
    QMatrix4x4 frame() const;

    // Before a step (and after the hand moved): the hand to the direct user, the clues again,
    // and the behavior its clue triggers, if any.
    std::optional<std::uint32_t> update();
    std::vector<view::HandClueDrawing::Clue> clues() const;
    runtime::DirectInteraction& interaction() { return interaction_; }
    std::uint32_t user() const { return user_; }
    // The requests the hand started (not in a saved scenario, which has no direct users).
    std::size_t started() const { return started_; }

private:
    runtime::Scene& scene_;
    std::uint32_t user_;
    runtime::DirectInteraction interaction_;
    QVector3D position_;
    float yaw_ = 0, pitch_ = 0;
    std::size_t started_ = 0;
};

}  // namespace somod::viewer
