#pragma once

// What the IK and push-action tests share: the reference humanoid, the templates' gesture
// targets with the position the actor stands at, and measures of a hand's error.

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <string>
#include <vector>

#include "somod/runtime/actor/humanoid.h"
#include "somod/runtime/transform.h"
#include "testpaths.h"

namespace somod::test {

inline constexpr double degrees = 180.0 / 3.14159265358979323846;

// The nearest rotation to a matrix read from a file (a few decimals), by polar decomposition.
inline Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& m)
{
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
    if (r.determinant() < 0) {
        Eigen::Matrix3d u = svd.matrixU();
        u.col(2) *= -1;
        r = u * svd.matrixV().transpose();
    }
    return r;
}

inline double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
    return Eigen::AngleAxisd(Eigen::Quaterniond(a * b.transpose()).normalized()).angle();
}

struct GestureCase {
    std::string name;      // object/gesture
    Eigen::Isometry3d actor;   // where the actor stands (the gesture's position)
    Eigen::Isometry3d target;  // the hand frame, world (the object at the origin, at rest)
    int hand;              // 0 left, 1 right: the hand the shape was modeled for
};

// Every gesture of the appendix templates, the object at the origin, the actor on the position
// the object's plans send it to before that gesture.
inline std::vector<GestureCase> templateGestures()
{
    struct Where {
        const char* object;
        const char* gesture;
        const char* position;
    };
    const std::vector<Where> table{
        {"desk", "gest1", "pos_desk"},   {"desk", "gest2", "pos_desk"},   {"desk", "gest3", "pos_desk"},
        {"desk", "gest3close", "pos_desk"}, {"desk", "gestlamp", "pos_desk"}, {"desk", "gestbook", "pos_desk"},
        {"lift", "press", "pos_press"},  {"lift", "press_2", "pos_press_2"},
    };
    std::vector<GestureCase> cases;
    for (const std::string& name : {std::string("desk"), std::string("lift")}) {
        const SmartObject object = readObject(templatePath(name));
        for (const Where& where : table) {
            if (name != where.object)
                continue;
            const Gesture* gesture = nullptr;
            for (const Gesture& g : object.gestures)
                if (g.name == where.gesture)
                    gesture = &g;
            const Position* position = nullptr;
            for (const Position& p : object.positions)
                if (p.name == where.position && !position)
                    position = &p;
            EXPECT_TRUE(gesture && position) << where.object << " " << where.gesture;
            if (!gesture || !position)
                continue;
            GestureCase c;
            c.name = std::string(where.object) + "/" + where.gesture;
            const runtime::Vector direction = runtime::toVector(position->direction);
            const runtime::Affine placed = runtime::placement(runtime::toVector(position->point),
                                                              runtime::yawOf(direction, 0));
            c.actor = Eigen::Isometry3d(placed.matrix());
            const runtime::Affine hand = runtime::toAffine(gesture->handMatrix);
            c.target = Eigen::Isometry3d::Identity();
            c.target.linear() = nearestRotation(hand.linear());
            c.target.translation() = hand.translation();
            c.hand = gesture->modeledFor == Hand::Left ? 0 : 1;
            cases.push_back(c);
        }
    }
    return cases;
}

}  // namespace somod::test
