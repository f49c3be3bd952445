#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QString>
#include <QStringList>
#include <map>
#include <optional>
#include <vector>

#include "partgeometry.h"
#include "qt3dforward.h"
#include "rendermesh.h"
#include "shading.h"
#include "somod/common/smartobject.h"

namespace somod::view {

// Which feature a thing in the view shows.
struct ItemId {
    FeatureKind kind = FeatureKind::Part;
    int index = -1;
    friend bool operator==(const ItemId&, const ItemId&) = default;
};

// One drawn feature: a part with its mesh, a position's arrow, a gesture's hand; drawn once
// at every placement of the scene by one instanced draw per mesh.
struct SceneItem {
    ItemId id;
    SharedShape shape;
    QMatrix4x4 world;  // where its first copy is drawn: object coordinates times the first placement
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DCore::QTransform* transform = nullptr;
    std::vector<Qt3DCore::QEntity*> pieces;               // one per mesh of the shape
    // Each piece's colour: its material's Phong parameters (the effect is shared).
    std::vector<ShadedColor> colors;
    QColor colorOf(std::size_t piece) const { return colors[piece].color(); }
};

// The Qt3D entities of a smart object: parts in their hierarchy with their matrices and
// materials, positions as arrows, gestures as hands at their hand matrices; the selected
// feature highlighted. Rebuilt when features come and go, re-placed when they change.
class ObjectScene {
public:
    // `handles`: whether positions and gestures are drawn (the designer's handles; a simulation
    // shows only the parts).
    ObjectScene(Qt3DCore::QEntity* root, PartGeometry& geometry, bool handles = true);
    ~ObjectScene();
    ObjectScene(const ObjectScene&) = delete;
    ObjectScene& operator=(const ObjectScene&) = delete;

    // Everything again; parts' files are relative to the folder of `objectFile`;
    // `placements`: one copy of the object at each (the benchmark's scene), drawn by GPU
    // instancing; the first copy is the one picked (the highlight shows on every copy).
    void rebuild(const SmartObject& object, const QString& objectFile, const std::vector<QMatrix4x4>& placements = {{}});
    // Only the matrices; `motions` moves parts (a previewed command, partWorlds).
    void place(const SmartObject& object, const std::vector<QMatrix4x4>& motions = {});
    // Every part at its own world matrix (a simulation's instance: its placement times the
    // part's displacement times its rest matrix); the first copy only.
    void placeParts(const std::vector<QMatrix4x4>& worlds);
    // Draws one item elsewhere until the next place() (a drag in progress).
    void preview(const ItemId& id, const QMatrix4x4& world);

    void setHighlight(std::optional<ItemId> id);
    std::optional<ItemId> highlight() const { return highlight_; }
    static QColor highlightColor() { return {255, 140, 0}; }

    const std::vector<SceneItem>& items() const { return items_; }
    const SceneItem* find(const ItemId& id) const;
    // The nearest item of the first copy along a ray, if any.
    std::optional<ItemId> pick(const QVector3D& origin, const QVector3D& direction) const;
    // The same with the distance along the ray to the hit.
    std::optional<std::pair<ItemId, float>> hit(const QVector3D& origin, const QVector3D& direction) const;
    // Of every copy; of one item's first copy, or of its copy at placement `copy` relative to the first.
    Bounds bounds() const;
    Bounds bounds(const SceneItem& item, const QMatrix4x4& copy = {}) const;
    // Parts shown as placeholders, and why.
    const QStringList& warnings() const { return warnings_; }

private:
    Qt3DRender::QGeometryRenderer* rendererOf(const SharedMesh& mesh);
    // A hand of the gesture's shape at its hand matrix; a seat for a Sit gesture.
    SharedShape gestureShape(const Gesture& gesture);
    void add(const ItemId& id, const SharedShape& shape);
    void setPlacements(const std::vector<QMatrix4x4>& placements);
    void applyColor(SceneItem& item, bool highlighted);

    Qt3DCore::QEntity* root_;
    bool handles_;
    Qt3DCore::QEntity* itemsRoot_ = nullptr;
    // Every item's effect (a Phong material of its own per entity would bring twenty nodes:
    // effect, techniques, passes, shaders).
    Qt3DRender::QEffect* effect_ = nullptr;
    // The placements relative to the first, as the instanced draws read them.
    Qt3DCore::QBuffer* instanceBuffer_ = nullptr;
    std::vector<QMatrix4x4> relative_;
    PartGeometry& geometry_;
    std::map<const RenderMesh*, std::pair<SharedMesh, Qt3DRender::QGeometryRenderer*>> renderers_;
    std::map<int, SharedShape> hands_;
    SharedShape arrow_;
    SharedShape seat_;
    std::vector<SceneItem> items_;
    std::vector<QMatrix4x4> placements_;
    std::optional<ItemId> highlight_;
    QStringList warnings_;
};

}  // namespace somod::view
