#include "objectscene.h"

#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGeometryRenderer>

#include "picking.h"
#include "qt3dmeshes.h"
#include "shading.h"
#include "shapes.h"
#include "viewmath.h"

namespace somod::view {
namespace {

const QColor positionColor(40, 150, 70);
const QColor leftHandColor(225, 170, 140);
const QColor rightHandColor(200, 150, 200);
const QColor seatColor(110, 140, 205);

}  // namespace

ObjectScene::ObjectScene(Qt3DCore::QEntity* root, PartGeometry& geometry, bool handles)
    : root_(root), handles_(handles), geometry_(geometry)
{
    arrow_ = makeShape(arrowMesh(400, positionColor));
    effect_ = makeShadedEffect(40, QColor(40, 40, 40), root_);
    instanceBuffer_ = new Qt3DCore::QBuffer(root_);
    setPlacements({{}});
}

void ObjectScene::setPlacements(const std::vector<QMatrix4x4>& placements)
{
    placements_ = placements.empty() ? std::vector<QMatrix4x4>{{}} : placements;
    // Every copy relative to the first, which is where the entities' transforms put it.
    const QMatrix4x4 first = placements_.front().inverted();
    QByteArray data(qsizetype(placements_.size() * 16 * sizeof(float)), Qt::Uninitialized);
    auto* out = reinterpret_cast<float*>(data.data());
    relative_.clear();
    for (const auto& placement : placements_) {
        relative_.push_back(placement * first);
        std::copy_n(relative_.back().constData(), 16, out);
        out += 16;
    }
    instanceBuffer_->setData(data);
}

ObjectScene::~ObjectScene() = default;

Qt3DRender::QGeometryRenderer* ObjectScene::rendererOf(const SharedMesh& mesh)
{
    auto& entry = renderers_[mesh.get()];
    if (!entry.second) {
        entry.first = mesh;
        entry.second = makeRenderer(*mesh, root_);
        addInstancePlacements(entry.second, instanceBuffer_);
    }
    return entry.second;
}

SharedShape ObjectScene::gestureShape(const Gesture& gesture)
{
    if (gesture.algorithm == "Sit") {
        if (!seat_)
            seat_ = makeShape(seatMesh(seatColor));
        return seat_;
    }
    const auto shape = handShapeOf(gesture.handShape);
    const bool right = gesture.modeledFor == Hand::Right;
    auto& hand = hands_[int(shape) * 2 + int(right)];
    if (!hand)
        hand = makeShape(handMesh(shape, right, right ? rightHandColor : leftHandColor));
    return hand;
}

void ObjectScene::add(const ItemId& id, const SharedShape& shape)
{
    SceneItem item;
    item.id = id;
    item.shape = shape;
    item.entity = new Qt3DCore::QEntity(itemsRoot_);
    item.transform = new Qt3DCore::QTransform(item.entity);
    item.entity->addComponent(item.transform);
    for (const auto& mesh : shape->meshes) {
        auto* piece = item.entity;
        if (shape->meshes.size() > 1)
            piece = new Qt3DCore::QEntity(item.entity);
        item.colors.push_back(addShadedMaterial(piece, effect_, mesh->color));
        // Positions and gestures are the edited object's: only its first copy shows them.
        auto* renderer = rendererOf(mesh);
        renderer->setInstanceCount(id.kind == FeatureKind::Part ? int(placements_.size()) : 1);
        piece->addComponent(renderer);
        item.pieces.push_back(piece);
    }
    applyColor(item, false);
    items_.push_back(item);
}

void ObjectScene::rebuild(const SmartObject& object, const QString& objectFile, const std::vector<QMatrix4x4>& placements)
{
    delete itemsRoot_;
    itemsRoot_ = new Qt3DCore::QEntity(root_);
    items_.clear();
    warnings_.clear();
    setPlacements(placements);
    std::vector<SharedShape> partShapes;
    for (const auto& part : object.parts) {
        partShapes.push_back(geometry_.shape(part, objectFile));
        for (const auto& warning : geometry_.warnings(part, objectFile))
            warnings_ << QString("part '%1': %2").arg(QString::fromStdString(part.name), warning);
    }
    for (std::size_t i = 0; i < object.parts.size(); ++i)
        add({FeatureKind::Part, int(i)}, partShapes[i]);
    for (std::size_t i = 0; handles_ && i < object.positions.size(); ++i)
        add({FeatureKind::Position, int(i)}, arrow_);
    for (std::size_t i = 0; handles_ && i < object.gestures.size(); ++i)
        add({FeatureKind::Gesture, int(i)}, gestureShape(object.gestures[i]));
    // Renderers of meshes no longer shown go (the cache holds the last reference).
    for (auto it = renderers_.begin(); it != renderers_.end();) {
        if (it->second.first.use_count() == 1) {
            delete it->second.second;
            it = renderers_.erase(it);
        } else {
            ++it;
        }
    }
    if (highlight_ && !find(*highlight_))
        highlight_.reset();
    setHighlight(highlight_);
    place(object);
}

void ObjectScene::place(const SmartObject& object, const std::vector<QMatrix4x4>& motions)
{
    const auto worlds = partWorlds(object, motions);
    for (auto& item : items_) {
        const auto i = std::size_t(item.id.index);
        QMatrix4x4 world;
        switch (item.id.kind) {
        case FeatureKind::Part:
            if (i < worlds.size())
                world = worlds[i];
            break;
        case FeatureKind::Position:
            if (i < object.positions.size())
                world = positionFrame(object.positions[i]);
            break;
        case FeatureKind::Gesture:
            if (i < object.gestures.size())
                world = toQt(object.gestures[i].handMatrix);
            break;
        default: break;
        }
        item.world = placements_.front() * world;
        item.transform->setMatrix(item.world);
    }
}

void ObjectScene::placeParts(const std::vector<QMatrix4x4>& worlds)
{
    for (auto& item : items_) {
        const auto i = std::size_t(item.id.index);
        if (item.id.kind == FeatureKind::Part && i < worlds.size()) {
            item.world = worlds[i];
            item.transform->setMatrix(item.world);
        }
    }
}

void ObjectScene::preview(const ItemId& id, const QMatrix4x4& world)
{
    for (auto& item : items_)
        if (item.id == id) {
            item.world = world;
            item.transform->setMatrix(world);
        }
}

void ObjectScene::applyColor(SceneItem& item, bool highlighted)
{
    for (std::size_t m = 0; m < item.colors.size(); ++m) {
        const QColor own = item.shape->meshes[m]->color;
        // The selection keeps a trace of its own colour, so that a part's materials still read.
        const QColor base = highlighted ? QColor::fromRgbF(0.6f * highlightColor().redF() + 0.4f * own.redF(),
                                                           0.6f * highlightColor().greenF() + 0.4f * own.greenF(),
                                                           0.6f * highlightColor().blueF() + 0.4f * own.blueF())
                                        : own;
        item.colors[m].set(base);
    }
}

void ObjectScene::setHighlight(std::optional<ItemId> id)
{
    highlight_ = id;
    for (auto& item : items_)
        applyColor(item, id && item.id == *id);
}

const SceneItem* ObjectScene::find(const ItemId& id) const
{
    for (const auto& item : items_)
        if (item.id == id)
            return &item;
    return nullptr;
}

std::optional<ItemId> ObjectScene::pick(const QVector3D& origin, const QVector3D& direction) const
{
    const auto nearest = hit(origin, direction);
    return nearest ? std::optional<ItemId>(nearest->first) : std::nullopt;
}

std::optional<std::pair<ItemId, float>> ObjectScene::hit(const QVector3D& origin, const QVector3D& direction) const
{
    std::optional<std::pair<ItemId, float>> best;
    for (const auto& item : items_) {
        for (const auto& mesh : item.shape->meshes) {
            const auto distance = intersect(*mesh, item.world, origin, direction);
            if (distance && (!best || *distance < best->second))
                best = std::pair{item.id, *distance};
        }
    }
    return best;
}

Bounds ObjectScene::bounds(const SceneItem& item, const QMatrix4x4& copy) const
{
    return item.shape->bounds.mapped(copy * item.world);
}

Bounds ObjectScene::bounds() const
{
    Bounds b;
    for (const auto& item : items_)
        for (const auto& copy : relative_)
            b.add(bounds(item, copy));
    return b;
}

}  // namespace somod::view
