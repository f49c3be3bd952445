#include "viewmath.h"

#include <cmath>
#include <unordered_map>

#include "somod/common/transform.h"

namespace somod::view {
QMatrix4x4 toQtMatrix(const Eigen::Matrix4d& matrix)
{
    QMatrix4x4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m(r, c) = float(matrix(r, c));
    return m;
}

QMatrix4x4 toQt(const Matrix4& m)
{
    return toQtMatrix(toAffine(m).matrix());
}

Matrix4 toMatrix4(const QMatrix4x4& m)
{
    Matrix4 out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out.at(std::size_t(c), std::size_t(r)) = double(m(r, c));
    // Rows of a file matrix end 0 0 0 1.
    for (std::size_t r = 0; r < 3; ++r)
        out.at(r, 3) = 0;
    out.at(3, 3) = 1;
    return out;
}

std::vector<int> partParents(const SmartObject& object)
{
    std::unordered_map<std::string, int> byName;
    for (std::size_t i = 0; i < object.parts.size(); ++i)
        byName.emplace(object.parts[i].name, int(i));
    std::vector<int> parents(object.parts.size(), -1);
    for (std::size_t i = 0; i < object.parts.size(); ++i) {
        const auto it = byName.find(object.parts[i].parent);
        if (!object.parts[i].parent.empty() && it != byName.end())
            parents[i] = it->second;
    }
    // The validator reports cycles; here a part in one becomes a root.
    for (std::size_t i = 0; i < parents.size(); ++i) {
        int p = parents[i];
        for (std::size_t steps = 0; p >= 0; ++steps, p = parents[std::size_t(p)])
            if (p == int(i) || steps > parents.size()) {
                parents[i] = -1;
                break;
            }
    }
    return parents;
}

std::vector<int> partSubtree(const SmartObject& object, int part)
{
    const auto parents = partParents(object);
    std::vector<int> subtree;
    for (int i = 0; i < int(parents.size()); ++i)
        for (int p = i; p >= 0; p = parents[std::size_t(p)])
            if (p == part) {
                subtree.push_back(i);
                break;
            }
    return subtree;
}

std::vector<QMatrix4x4> partWorlds(const SmartObject& object, const std::vector<QMatrix4x4>& motions)
{
    // As the runtime has it (Instance::displacement): a part's displacement from where it
    // rests is D = D(parent) * M * motion * M^-1, and it is drawn at D * M.
    const auto parents = partParents(object);
    std::vector<QMatrix4x4> displacements(object.parts.size());
    std::vector<char> done(object.parts.size(), 0);
    const auto displacement = [&](auto&& self, std::size_t i) -> const QMatrix4x4& {
        if (!done[i]) {
            QMatrix4x4 own;
            if (i < motions.size() && !motions[i].isIdentity()) {
                const QMatrix4x4 rest = toQt(object.parts[i].matrix);
                own = rest * motions[i] * rest.inverted();
            }
            displacements[i] = parents[i] >= 0 ? self(self, std::size_t(parents[i])) * own : own;
            done[i] = 1;
        }
        return displacements[i];
    };
    std::vector<QMatrix4x4> worlds(object.parts.size());
    for (std::size_t i = 0; i < worlds.size(); ++i)
        worlds[i] = displacement(displacement, i) * toQt(object.parts[i].matrix);
    return worlds;
}

std::vector<QMatrix4x4> commandMotions(const SmartObject& object, const std::string& name, double s)
{
    std::vector<QMatrix4x4> motions(object.parts.size());
    for (const auto& line : object.commands) {
        if (line.name != name)
            continue;
        const Action* action = nullptr;
        for (const auto& a : object.actions)
            if (a.name == line.action)
                action = &a;
        for (std::size_t p = 0; action && p < object.parts.size(); ++p)
            if (object.parts[p].name == line.part) {
                const double t = line.ini + s * (line.end - line.ini);
                motions[p] = toQtMatrix(ActionMotion(*action).at(t).matrix()) * motions[p];
            }
    }
    return motions;
}

QMatrix4x4 positionFrame(const Position& position)
{
    QVector3D forward = toQt(position.direction);
    if (forward.lengthSquared() < 1e-12f)
        forward = {0, 0, 1};
    forward.normalize();
    QVector3D up(0, 1, 0);
    if (std::abs(QVector3D::dotProduct(up, forward)) > 0.99f)
        up = {0, 0, -1};
    const QVector3D right = QVector3D::crossProduct(up, forward).normalized();
    up = QVector3D::crossProduct(forward, right);
    QMatrix4x4 m;
    m.setColumn(0, QVector4D(right, 0));
    m.setColumn(1, QVector4D(up, 0));
    m.setColumn(2, QVector4D(forward, 0));
    m.setColumn(3, QVector4D(toQt(position.point), 1));
    return m;
}

namespace {

Affine affineOf(const Displacement& step)
{
    Affine m = Affine::Identity();
    const Vector axis = toVector(step.axis).normalized();
    if (step.type == Displacement::Type::Translate) {
        m.translate(axis * step.amount);
    } else if (step.type == Displacement::Type::Rotate) {
        const Vector center = toVector(step.center);
        m.translate(center);
        m.rotate(Eigen::AngleAxisd(step.amount * M_PI / 180, axis));
        m.translate(-center);
    }
    return m;
}

Affine affineOf(const std::vector<Displacement>& steps)
{
    Affine m = Affine::Identity();
    for (const auto& step : steps)
        m = affineOf(step) * m;
    return m;
}

// The file matrix of an affine transform; round-off of a turn (6e-17 for a zero) is dropped.
Matrix4 fileMatrix(const Affine& affine)
{
    Matrix4 out;
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t c = 0; c < 3; ++c) {
            double v = affine.matrix()(Eigen::Index(c), Eigen::Index(r));
            if (std::abs(v) < 1e-12)
                v = 0;
            out.at(r, c) = v;
        }
    return out;
}

// Where a part rests, in object coordinates: its positioning matrix (thesis table 4.1: "in
// relation to the object's skeleton root"; the hierarchy says whose motion it follows).
Affine restWorld(const SmartObject& object, int part)
{
    return toAffine(object.parts[std::size_t(part)].matrix);
}

}  // namespace

QMatrix4x4 Displacement::matrix() const
{
    return toQtMatrix(affineOf(*this).matrix());
}

Matrix4 displacedPartMatrix(const SmartObject& object, int part, const std::vector<Displacement>& steps)
{
    const auto& own = object.parts[std::size_t(part)].matrix;
    Matrix4 out = fileMatrix(affineOf(steps) * restWorld(object, part));
    // A translation leaves the rotation rows as they were, to the last bit.
    bool translations = true;
    for (const auto& step : steps)
        translations = translations && step.type != Displacement::Type::Rotate;
    if (translations)
        for (std::size_t i = 0; i < 12; ++i)
            out.values[i] = own.values[i];
    return out;
}

Position displacedPosition(Position position, const Displacement& step)
{
    const Affine m = affineOf(step);
    position.point = somod::toVec3(m * toVector(position.point));
    if (step.type == Displacement::Type::Rotate)
        position.direction = somod::toVec3(m.linear() * toVector(position.direction));
    return position;
}

Matrix4 displacedHandMatrix(const Matrix4& hand, const Displacement& step)
{
    Matrix4 out = fileMatrix(affineOf(step) * toAffine(hand));
    if (step.type == Displacement::Type::Translate)
        for (std::size_t i = 0; i < 12; ++i)
            out.values[i] = hand.values[i];
    return out;
}

Action actionFromDisplacement(const SmartObject& object, int part, const std::vector<Displacement>& steps,
                              const std::string& name)
{
    const Affine frame = restWorld(object, part);
    Action action;
    action.name = name;
    bool oneTurn = !steps.empty();
    double degrees = 0;
    for (const auto& step : steps) {
        oneTurn = oneTurn && step.type == Displacement::Type::Rotate && step.axis == steps.front().axis &&
                  step.center == steps.front().center;
        degrees += step.amount;
    }
    const Eigen::Matrix3d linear = frame.linear();
    const bool rigid = (linear * linear.transpose()).isIdentity(1e-9);
    if (oneTurn && rigid) {
        action.type = ActionType::Rotation;
        const Affine toPart = frame.inverse();
        action.center = somod::toVec3(toPart * toVector(steps.front().center));
        action.axis = somod::toVec3((toPart.linear() * toVector(steps.front().axis)).normalized());
        for (auto& v : action.axis)
            v = std::abs(v) < 1e-12 ? 0 : v;
        action.angle = degrees * M_PI / 180;
        return action;
    }
    action.type = ActionType::Matrix;
    action.matrix = fileMatrix(frame.inverse() * affineOf(steps) * frame);
    return action;
}

}  // namespace somod::view
