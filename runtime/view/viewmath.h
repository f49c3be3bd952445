#pragma once

#include <QMatrix4x4>
#include <QVector3D>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "somod/common/smartobject.h"

namespace somod::view {

// The file convention (row vectors, translation in the last row; common/matrix.h) to Qt's
// column vectors and back, through the model's conversion (somod/common/transform.h), which the runtime uses too.
QMatrix4x4 toQt(const Matrix4& m);
// The runtime's transforms (Eigen, column vectors; an Affine's or an Isometry's matrix()) to Qt's.
QMatrix4x4 toQtMatrix(const Eigen::Matrix4d& matrix);
Matrix4 toMatrix4(const QMatrix4x4& m);
inline QVector3D toQt(const Vec3& v) { return {float(v[0]), float(v[1]), float(v[2])}; }
inline Vec3 toVec3(const QVector3D& v) { return {double(v.x()), double(v.y()), double(v.z())}; }

// Each part's index of its parent (-1 for a root or an unknown parent; a cycle is cut).
std::vector<int> partParents(const SmartObject& object);

// `part` and every part below it in the hierarchy, in index order.
std::vector<int> partSubtree(const SmartObject& object, int part);

// Where each part is drawn, in object coordinates. A positioning matrix M is in object
// coordinates (thesis table 4.1), and the hierarchy says whose motion a part follows: a
// part's motion (the actions of a previewed command, taken in its own frame) displaces it by
// M * motion * M^-1, carried by its parent's displacement, and it is drawn at that
// displacement times M, as the runtime places it (`motions` empty: at rest, at M).
std::vector<QMatrix4x4> partWorlds(const SmartObject& object, const std::vector<QMatrix4x4>& motions = {});

// The motion of every part while command `name` runs at `s` in [0, 1] (from its lines' ini
// to their end): identity for the parts it does not move.
std::vector<QMatrix4x4> commandMotions(const SmartObject& object, const std::string& name, double s);

// The frame of a position: at its point, +z along its direction (y up where it can be).
QMatrix4x4 positionFrame(const Position& position);

// A rigid displacement in object coordinates, as a manipulator makes it: `amount` mm along
// `axis`, or `amount` degrees about `axis` through `center`.
struct Displacement {
    enum class Type { None, Translate, Rotate };
    Type type = Type::None;
    Vec3 axis{1, 0, 0};
    Vec3 center{0, 0, 0};
    double amount = 0;

    bool isNone() const { return type == Type::None || amount == 0; }
    QMatrix4x4 matrix() const;
};

// What a displacement makes of a feature, computed in double precision (entries a
// displacement leaves alone stay exactly as they were). A part's matrix M becomes D * M: it
// is in object coordinates, so a part's children follow it only if they are displaced too.
Matrix4 displacedPartMatrix(const SmartObject& object, int part, const std::vector<Displacement>& steps);
Position displacedPosition(Position position, const Displacement& step);
Matrix4 displacedHandMatrix(const Matrix4& hand, const Displacement& step);
// The action that moves `part` by `steps` from where it rests, taken in its own frame as the
// runtime takes actions: a rotation when every step turns about one axis through one centre
// and the part's frame is rigid, else a matrix.
Action actionFromDisplacement(const SmartObject& object, int part, const std::vector<Displacement>& steps,
                              const std::string& name);

}  // namespace somod::view
