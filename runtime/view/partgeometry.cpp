#include "partgeometry.h"

#include <QFileInfo>
#include <map>

#include "shapes.h"

#ifdef SOMOD_VIEW_HAS_GEOMETRY
#include "somod/formats/geometry.h"
#endif

namespace somod::view {
namespace {

// The side of the box that stands in for a part that cannot be shown, centred on its origin.
constexpr float placeholderSide = 100.f;
const QColor placeholderColor(190, 190, 200);

SharedShape placeholderShape()
{
    static const SharedShape shape = [] {
        Bounds box;
        box.add(QVector3D(-1, -1, -1) * placeholderSide / 2);
        box.add(QVector3D(1, 1, 1) * placeholderSide / 2);
        return makeShape(placeholderBox(box, placeholderColor));
    }();
    return shape;
}

#ifdef SOMOD_VIEW_HAS_GEOMETRY

QColor colorOf(const Eigen::Vector3f& rgb)
{
    return QColor::fromRgbF(std::clamp(rgb.x(), 0.f, 1.f), std::clamp(rgb.y(), 0.f, 1.f), std::clamp(rgb.z(), 0.f, 1.f));
}

// A geometry file's meshes in the part's frame, as the view draws them.
SharedShape shapeOf(const Geometry& geometry)
{
    std::vector<RenderMesh> meshes;
    for (const auto& source : geometry.meshes) {
        RenderMesh mesh;
        const Eigen::Matrix4f& m = source.transform;
        const Eigen::Matrix3f normalMatrix = m.topLeftCorner<3, 3>().inverse().transpose();
        const auto& p = source.buffers.positions;
        mesh.positions.reserve(p.size());
        mesh.normals.reserve(p.size());
        for (std::size_t v = 0; v + 2 < p.size(); v += 3) {
            const Eigen::Vector4f at = m * Eigen::Vector4f(p[v], p[v + 1], p[v + 2], 1);
            mesh.positions.insert(mesh.positions.end(), {at.x(), at.y(), at.z()});
            Eigen::Vector3f n = Eigen::Vector3f::UnitY();
            if (v + 2 < source.normals.size())
                n = (normalMatrix * Eigen::Vector3f(source.normals[v], source.normals[v + 1], source.normals[v + 2]))
                        .normalized();
            mesh.normals.insert(mesh.normals.end(), {n.x(), n.y(), n.z()});
        }
        mesh.triangles = source.buffers.triangles;
        mesh.color = colorOf(source.material.diffuse);
        mesh.placeholder = geometry.placeholder;
        mesh.computeBounds();
        meshes.push_back(std::move(mesh));
    }
    if (meshes.empty())
        return placeholderShape();
    return makeShape(std::move(meshes));
}

// The geometry library of formats/: each file read once, its shape made once.
class LibraryGeometry final : public PartGeometry {
public:
    SharedShape shape(const Part& part, const QString& objectFile) override
    {
        std::vector<Diagnostic> diagnostics;
        const auto geometry = objectFile.isEmpty() ? library_.load(part.file, diagnostics)
                                                   : library_.loadPart(part, objectFile.toStdString(), diagnostics);
        QStringList& messages = warnings_[key(part, objectFile)];
        messages.clear();
        for (const auto& d : diagnostics)
            messages << QString::fromStdString(d.message);
        auto& entry = shapes_[geometry.get()];
        if (!entry.second) {
            entry.first = geometry;
            entry.second = shapeOf(*geometry);
        }
        return entry.second;
    }
    QStringList warnings(const Part& part, const QString& objectFile) override
    {
        const auto it = warnings_.find(key(part, objectFile));
        return it == warnings_.end() ? QStringList() : it->second;
    }

private:
    static QString key(const Part& part, const QString& objectFile)
    {
        return QFileInfo(objectFile).absolutePath() + '\n' + QString::fromStdString(part.file);
    }
    GeometryLibrary library_;
    std::map<const Geometry*, std::pair<std::shared_ptr<const Geometry>, SharedShape>> shapes_;
    std::map<QString, QStringList> warnings_;
};

#else

// Without the geometry library every part is a box.
class PlaceholderGeometry final : public PartGeometry {
public:
    SharedShape shape(const Part&, const QString&) override { return placeholderShape(); }
    QStringList warnings(const Part& part, const QString&) override
    {
        return {QString("'%1' is shown as a box: this build has no geometry import").arg(QString::fromStdString(part.file))};
    }
};

#endif

}  // namespace

std::unique_ptr<PartGeometry> makePartGeometry()
{
#ifdef SOMOD_VIEW_HAS_GEOMETRY
    return std::make_unique<LibraryGeometry>();
#else
    return std::make_unique<PlaceholderGeometry>();
#endif
}

}  // namespace somod::view
