#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "actorfigure.h"
#include "handclues.h"
#include "objectscene.h"
#include "partgeometry.h"
#include "qt3dforward.h"

namespace somod::runtime {
class Scene;
}

namespace somod::view {

// A simulation drawn (docs/view.md, "Drawing a simulation"): each instance of the runtime's
// Scene with its parts where the runtime has them (its placement times the parts' displacements),
// and each user as an ActorFigure. It reads the Scene and keeps no state of the simulation:
// update() after each step shows that step.
class SceneDrawing {
public:
    // `drawObjects` false: the actors only (somod's preview, whose view draws the object itself).
    SceneDrawing(Qt3DCore::QEntity* root, PartGeometry& geometry, bool drawObjects = true);
    ~SceneDrawing();
    SceneDrawing(const SceneDrawing&) = delete;
    SceneDrawing& operator=(const SceneDrawing&) = delete;

    // Everything again; parts' geometry files are relative to their definition's file.
    void rebuild(const runtime::Scene& scene);
    // Parts and actors to where they are now; instances and actors added since the last call
    // (a script's sonew and vhnew) are drawn too.
    void update(const runtime::Scene& scene);
    // Nothing drawn.
    void clear();
    // Where an instance's parts are drawn now: the runtime's part frames times their matrices at
    // rest (`rest`, partWorlds of its object).
    static std::vector<QMatrix4x4> partWorldsNow(const runtime::Scene& scene, std::size_t instance,
                                                 const std::vector<QMatrix4x4>& rest);

    std::size_t objectCount() const { return objects_.size(); }
    const ObjectScene& object(std::size_t instance) const { return *objects_[instance]; }
    std::size_t actorCount() const { return actors_.size(); }
    const ActorFigure& actor(std::size_t user) const { return *actors_[user]; }
    ActorFigure& actor(std::size_t user) { return *actors_[user]; }
    // Around everything drawn.
    Bounds bounds() const;
    // The instance whose part is nearest along a ray, if any.
    std::optional<std::size_t> pickInstance(const QVector3D& origin, const QVector3D& direction) const;
    // The hands of direct interaction, drawn with the same effect.
    HandClueDrawing& hands() { return *hands_; }
    const HandClueDrawing& hands() const { return *hands_; }
    // Parts shown as placeholders, and why, named by instance.
    const QStringList& warnings() const { return warnings_; }

private:
    void addInstance(const runtime::Scene& scene, std::size_t instance);

    Qt3DCore::QEntity* root_;
    PartGeometry& geometry_;
    bool drawObjects_;
    ActorShading shading_;
    std::vector<std::unique_ptr<ObjectScene>> objects_;
    std::vector<std::vector<QMatrix4x4>> rest_;  // by instance, each part's matrix at rest
    std::vector<std::unique_ptr<ActorFigure>> actors_;
    std::unique_ptr<HandClueDrawing> hands_;
    QStringList warnings_;
};

}  // namespace somod::view
