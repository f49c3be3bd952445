#include "scenedrawing.h"

#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>

#include "shading.h"
#include "somod/runtime/scene.h"
#include "viewmath.h"

namespace somod::view {

SceneDrawing::SceneDrawing(Qt3DCore::QEntity* root, PartGeometry& geometry, bool drawObjects)
    : root_(root), geometry_(geometry), drawObjects_(drawObjects),
      shading_{makeShadedEffect(40, QColor(40, 40, 40), root), makeShadedEffect(40, QColor(40, 40, 40), root, true),
               new Qt3DCore::QBuffer(root)}
{
    const QMatrix4x4 identity;
    shading_.identityPlacement->setData(
        QByteArray(reinterpret_cast<const char*>(identity.constData()), 16 * sizeof(float)));
    hands_ = std::make_unique<HandClueDrawing>(root_, shading_.effect, shading_.identityPlacement);
}

SceneDrawing::~SceneDrawing() = default;

void SceneDrawing::clear()
{
    objects_.clear();
    rest_.clear();
    actors_.clear();
    warnings_.clear();
    hands_->showClues({});
    hands_->showHand(false);
}

void SceneDrawing::rebuild(const runtime::Scene& scene)
{
    clear();
    update(scene);
}

void SceneDrawing::addInstance(const runtime::Scene& scene, std::size_t i)
{
    const auto& instance = scene.instance(std::uint32_t(i));
    const auto& model = instance.definition().model();
    auto drawn = std::make_unique<ObjectScene>(root_, geometry_, false);
    drawn->rebuild(model, QString::fromStdString(instance.definition().fileName()));
    for (const auto& warning : drawn->warnings())
        warnings_ << QString("%1: %2").arg(QString::fromStdString(instance.name()), warning);
    objects_.push_back(std::move(drawn));
    rest_.push_back(partWorlds(model));
}

void SceneDrawing::update(const runtime::Scene& scene)
{
    if (objects_.size() > scene.instanceCount()) {  // not this scene's instances: another scene's drawing
        objects_.resize(scene.instanceCount());
        rest_.resize(scene.instanceCount());
    }
    while (drawObjects_ && objects_.size() < scene.instanceCount())
        addInstance(scene, objects_.size());
    for (std::size_t i = 0; i < objects_.size(); ++i)
        objects_[i]->placeParts(partWorldsNow(scene, i, rest_[i]));
    if (actors_.size() > scene.userCount())
        actors_.resize(scene.userCount());  // not this scene's users: another scene's drawing
    while (actors_.size() < scene.userCount())
        actors_.push_back(
            std::make_unique<ActorFigure>(scene.user(std::uint32_t(actors_.size())), root_, shading_));
    for (std::size_t u = 0; u < actors_.size(); ++u)
        actors_[u]->update(scene.user(std::uint32_t(u)), scene);
}

std::vector<QMatrix4x4> SceneDrawing::partWorldsNow(const runtime::Scene& scene, std::size_t instance,
                                                   const std::vector<QMatrix4x4>& rest)
{
    std::vector<QMatrix4x4> worlds;
    worlds.reserve(rest.size());
    for (std::size_t p = 0; p < rest.size(); ++p)
        worlds.push_back(toQtMatrix(scene.partFrame(std::uint32_t(instance), std::uint32_t(p)).matrix()) * rest[p]);
    return worlds;
}

Bounds SceneDrawing::bounds() const
{
    Bounds b;
    for (const auto& object : objects_)
        b.add(object->bounds());
    for (const auto& actor : actors_)
        b.add(actor->bounds());
    return b;
}

std::optional<std::size_t> SceneDrawing::pickInstance(const QVector3D& origin, const QVector3D& direction) const
{
    std::optional<std::size_t> best;
    float nearest = 0;
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        const auto hit = objects_[i]->hit(origin, direction);
        if (hit && (!best || hit->second < nearest)) {
            best = i;
            nearest = hit->second;
        }
    }
    return best;
}

}  // namespace somod::view
