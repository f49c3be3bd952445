// The templates' own part files (templates/tools/make_geometry.py): each loads with no
// placeholder, and the shapes agree with the .so files' matrices, actions, positions and
// gestures, so that the objects look as their interaction information says.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "somod/common/smartobject.h"
#include "somod/common/validator.h"
#include "somod/formats/geometry.h"
#include "testpaths.h"

namespace somod {
namespace {

// A .so matrix (row vectors, translation in the last row) as Eigen's column-vector form.
Eigen::Matrix4f columnForm(const Matrix4& m)
{
    Eigen::Matrix4f out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out(c, r) = static_cast<float>(m.values[static_cast<std::size_t>(r * 4 + c)]);
    return out;
}

Eigen::AlignedBox3f transformed(const Eigen::AlignedBox3f& box, const Eigen::Matrix4f& m)
{
    Eigen::AlignedBox3f out;
    for (int corner = 0; corner < 8; ++corner)
        out.extend((m * box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)).homogeneous()).head<3>());
    return out;
}

Eigen::Vector3f point(const Vec3& v) { return {float(v[0]), float(v[1]), float(v[2])}; }

// One template read, each part's geometry loaded and placed at rest in object coordinates.
struct LoadedTemplate {
    SmartObject object;
    std::map<std::string, Eigen::AlignedBox3f> bounds;  // by part name
    std::vector<Diagnostic> diagnostics;
    std::vector<std::shared_ptr<const Geometry>> geometries;

    const Action& action(const std::string& name) const
    {
        for (const auto& action : object.actions)
            if (action.name == name)
                return action;
        ADD_FAILURE() << "no action " << name;
        return object.actions.front();
    }
    const Gesture& gesture(const std::string& name) const
    {
        for (const auto& gesture : object.gestures)
            if (gesture.name == name)
                return gesture;
        ADD_FAILURE() << "no gesture " << name;
        return object.gestures.front();
    }
    std::vector<Eigen::Vector3f> positions(const std::string& name) const
    {
        std::vector<Eigen::Vector3f> found;
        for (const auto& position : object.positions)
            if (position.name == name)
                found.push_back(point(position.point));
        EXPECT_FALSE(found.empty()) << name;
        return found;
    }
    Eigen::AlignedBox3f part(const std::string& name) const { return bounds.at(name); }
};

LoadedTemplate load(GeometryLibrary& library, const std::string& name)
{
    LoadedTemplate loaded;
    const auto file = test::templatePath(name);
    loaded.object = test::readObject(file);
    for (const auto& part : loaded.object.parts) {
        auto geometry = library.loadPart(part, file, loaded.diagnostics);
        loaded.bounds[part.name] = transformed(geometry->bounds, columnForm(part.matrix));
        loaded.geometries.push_back(std::move(geometry));
    }
    return loaded;
}

Eigen::Vector3f translationOf(const Action& action) { return point(action.matrix.translation()); }
Eigen::Vector3f handOf(const Gesture& gesture) { return point(gesture.handMatrix.translation()); }

class TemplateGeometry : public testing::TestWithParam<std::string> {};

TEST_P(TemplateGeometry, EveryPartLoadsWithoutPlaceholderOrWarning)
{
    GeometryLibrary library;
    const auto loaded = load(library, GetParam());
    EXPECT_TRUE(loaded.diagnostics.empty()) << testing::PrintToString(test::toStrings(loaded.diagnostics));
    for (const auto& geometry : loaded.geometries) {
        EXPECT_FALSE(geometry->placeholder) << geometry->file;
        EXPECT_EQ(geometry->reader, "coin");
        for (const auto& mesh : geometry->meshes)
            EXPECT_TRUE(mesh.starVertex) << geometry->file << ": " << testing::PrintToString(geometry->notes);
    }
}

INSTANTIATE_TEST_SUITE_P(Appendix, TemplateGeometry, testing::ValuesIn(test::appendixObjects));
INSTANTIATE_TEST_SUITE_P(Ours, TemplateGeometry, testing::ValuesIn(test::ourTemplates));

constexpr float onTheHandle = 30.0f;  // a hand matrix's origin lies within this of its part

TEST(AutodoorGeometry, PanelsCloseTheOpeningAndTheirActionsClearIt)
{
    GeometryLibrary library;
    const auto door = load(library, "autodoor");
    const auto frame = door.part("all"), p1 = door.part("part1"), p2 = door.part("part2");
    // Closed, the two panels cover z from 0 to the jamb without a gap.
    EXPECT_LE(p1.min().z(), 0.0f);
    EXPECT_GE(p1.max().z(), p2.min().z());
    EXPECT_NEAR(p2.max().z(), frame.max().z() - 126.0f, 1.0f);  // the jamb is 126 mm deep
    // Open (trans1 and trans2 at 1), both lie in the pocket at z <= 0 (to the file's -826.997,
    // and 2.3 mm over for its -1651.75 against two panels of 827).
    EXPECT_LE(p1.max().z() + translationOf(door.action("trans1")).z(), 0.01f);
    EXPECT_LE(p2.max().z() + translationOf(door.action("trans2")).z(), 2.5f);
    EXPECT_GE(p2.min().z() + translationOf(door.action("trans2")).z(), frame.min().z());
    // Users pass from one side of the frame to the other, through the opening.
    for (const auto* name : {"pos_in", "pos_out_2"})
        for (const auto& p : door.positions(name)) {
            EXPECT_LT(p.x(), frame.min().x()) << name;
            EXPECT_GT(p.z(), p1.min().z());
            EXPECT_LT(p.z(), p2.max().z());
        }
    for (const auto* name : {"pos_out", "pos_in_2"})
        for (const auto& p : door.positions(name))
            EXPECT_GT(p.x(), frame.max().x()) << name;
}

TEST(DeskGeometry, HandsSitOnTheHandlesOfTheirParts)
{
    GeometryLibrary library;
    const auto desk = load(library, "desk");
    for (const auto& gesture : desk.object.gestures) {
        const float distance = desk.part(gesture.part).exteriorDistance(handOf(gesture));
        // gest3close is the closing hand on the door at rest: by the handle, over its top.
        // gestbook hovers 60 mm over the cover's free edge, which open_book's centre puts at
        // y = 984: the hand's origin there is the wrist, not the fingers.
        const float reach = gesture.name == "gest3close" || gesture.name == "gestbook" ? 65.0f : onTheHandle;
        EXPECT_LE(distance, reach) << gesture.name;
    }
}

TEST(DeskGeometry, DrawersSlideOutAlongTheirTranslationAndStayInTheDesk)
{
    GeometryLibrary library;
    const auto desk = load(library, "desk");
    const auto body = desk.part("desk");
    const Eigen::Vector3f slide = translationOf(desk.action("translate"));
    EXPECT_TRUE(slide.isApprox(Eigen::Vector3f(0, 0, 200)));
    for (const auto* name : {"drawer1", "drawer2"}) {
        const auto drawer = desk.part(name);
        // Closed, its front is flush with the desk's front (within the handle) and it is inside
        // the pedestal; open, its back is still inside.
        EXPECT_NEAR(drawer.min().z() + 0.0f, 120.0f, 1.0f) << name;
        EXPECT_LT(drawer.min().z() + slide.z(), 540.0f) << name;
        EXPECT_GT(drawer.min().x(), body.min().x()) << name;
        EXPECT_LT(drawer.max().y(), body.max().y()) << name;
    }
    // The drawers do not overlap each other.
    EXPECT_LE(desk.part("drawer2").max().y(), desk.part("drawer1").min().y());
}

TEST(DeskGeometry, RotationCentresSitOnTheHinges)
{
    GeometryLibrary library;
    const auto desk = load(library, "desk");
    const auto door = desk.part("door");
    const auto& openDoor = desk.action("open_door");
    EXPECT_NEAR(float(openDoor.center[0]), door.max().x(), 10.0f);  // hinge at the door's right edge
    const auto lamp = desk.part("lamp");
    const auto& moveLamp = desk.action("move_lamp");
    EXPECT_NEAR(float(moveLamp.center[0]), lamp.min().x() + 85.0f, 1.0f);  // the base's axis
    EXPECT_NEAR(float(moveLamp.center[2]), lamp.min().z() + 85.0f, 1.0f);
    const auto cover = desk.part("bookcover");
    const auto& openBook = desk.action("open_book");
    EXPECT_NEAR(float(openBook.center[0]), cover.min().x(), 1.0f);  // along the cover's left edge
    EXPECT_NEAR(float(openBook.center[1]), cover.min().y(), 1.0f);
}

TEST(DeskGeometry, BookAndLampStandOnTheTopAndUsersInFront)
{
    GeometryLibrary library;
    const auto desk = load(library, "desk");
    const float top = desk.part("desk").max().y();
    EXPECT_FLOAT_EQ(desk.part("book").min().y(), top);
    EXPECT_FLOAT_EQ(desk.part("lamp").min().y(), top);
    EXPECT_FLOAT_EQ(desk.part("bookcover").min().y(), desk.part("book").max().y());
    for (const auto* name : {"pos_desk", "pos1", "pos2", "pos3"})
        for (const auto& p : desk.positions(name))
            for (const auto& [part, box] : desk.bounds)
                EXPECT_GT(p.z(), box.max().z()) << name << " in front of " << part;
}

TEST(LiftGeometry, CabinHoldsItsPositionsOnBothFloors)
{
    GeometryLibrary library;
    const auto lift = load(library, "lift");
    const auto cabin = lift.part("cabine");
    const Eigen::Vector3f up = translationOf(lift.action("ac_up"));
    EXPECT_FLOAT_EQ(up.y(), 5400.0f);
    for (const auto& [name, rise] : {std::pair{"pos_cabine", 0.0f}, std::pair{"pos_cabine_2", up.y()}})
        for (const auto& p : lift.positions(name)) {
            EXPECT_FLOAT_EQ(p.y(), rise) << name;  // on the cabin's floor, at y = 0 before it rises
            EXPECT_GT(p.x(), cabin.min().x() + 100.0f) << name;
            EXPECT_LT(p.x(), cabin.max().x() - 100.0f) << name;
            EXPECT_GT(p.z(), cabin.min().z()) << name;
            EXPECT_LT(p.z(), cabin.max().z()) << name;
        }
    EXPECT_FLOAT_EQ(cabin.min().y() + 120.0f, 0.0f);  // its floor's top is at y = 0
}

TEST(LiftGeometry, LandingsLieOutsideTheShaftOnTheirFloors)
{
    GeometryLibrary library;
    const auto lift = load(library, "lift");
    for (const auto* name : {"pos_press", "pos_enter", "pos_goout"})
        for (const auto& p : lift.positions(name)) {
            EXPECT_GT(p.z(), 1500.0f) << name;  // in front of the shaft's front wall
            EXPECT_FLOAT_EQ(p.y(), 0.0f) << name;
        }
    for (const auto* name : {"pos_press_2", "pos_enter_2", "pos_goout_2"})
        for (const auto& p : lift.positions(name)) {
            EXPECT_LT(p.z(), -1500.0f) << name;  // behind its back wall
            EXPECT_FLOAT_EQ(p.y(), 5400.0f) << name;
        }
}

TEST(LiftGeometry, DoorsSlideClearOfTheOpening)
{
    GeometryLibrary library;
    const auto lift = load(library, "lift");
    const float right = translationOf(lift.action("ac_openr")).x(), left = translationOf(lift.action("ac_openl")).x();
    EXPECT_LE(lift.part("door1l").max().x() + left, 1010.0f);   // the opening is x 1000..2100
    EXPECT_GE(lift.part("door1r").min().x() + right, 2090.0f);
    EXPECT_LE(lift.part("door2r").max().x() + left, 1010.0f);
    EXPECT_GE(lift.part("door2l").min().x() + right, 2090.0f);
    // Closed, each pair covers the opening.
    EXPECT_LE(lift.part("door1l").min().x(), 1000.0f);
    EXPECT_GE(lift.part("door1r").max().x(), 2100.0f);
    EXPECT_GE(lift.part("door1l").max().x(), lift.part("door1r").min().x());
}

// The one button file, placed by each button's matrix, sits in its wall, its face towards the
// landing, where the press gestures reach: the hand matrices' origins are the wrists, a
// hand's length (under 200 mm) from the button.
TEST(LiftGeometry, ButtonsSitInTheWallsWhereTheGesturesReach)
{
    GeometryLibrary library;
    const auto lift = load(library, "lift");
    const auto b1 = lift.part("button1"), b2 = lift.part("button2");
    EXPECT_LT(b1.min().z(), 1500.0f);
    EXPECT_GT(b1.max().z(), 1500.0f);
    EXPECT_LT(b2.min().z(), -1500.0f);
    EXPECT_GT(b2.max().z(), -1500.0f);
    EXPECT_LE(b1.exteriorDistance(handOf(lift.gesture("press"))), 200.0f);
    EXPECT_LE(b2.exteriorDistance(handOf(lift.gesture("press_2"))), 200.0f);
    EXPECT_GT(handOf(lift.gesture("press")).z(), b1.max().z());     // in front of button1's face
    EXPECT_LT(handOf(lift.gesture("press_2")).z(), b2.min().z());   // and of button2's
    // Both buttons share one geometry.
    const auto& parts = lift.object.parts;
    const auto index = [&](const std::string& name) {
        return std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.name == name; }) - parts.begin();
    };
    EXPECT_EQ(lift.geometries[std::size_t(index("button1"))].get(), lift.geometries[std::size_t(index("button2"))].get());
}

// The component templates for the template loader: valid objects with no warning at all, their
// geometry read without placeholder, their hands on their parts.
class ComponentTemplate : public testing::TestWithParam<std::string> {};

TEST_P(ComponentTemplate, IsValidAndHasItsGeometry)
{
    const auto file = test::sourceDir() / "templates" / "components" / GetParam() / (GetParam() + ".so");
    const auto object = test::readObject(file);
    ValidationOptions options;
    options.objectFolder = file.parent_path();
    EXPECT_EQ(test::toStrings(validate(object, file.filename().string(), options)), std::vector<std::string>{});
    GeometryLibrary library;
    std::vector<Diagnostic> diagnostics;
    std::map<std::string, Eigen::AlignedBox3f> bounds;
    for (const auto& part : object.parts) {
        const auto geometry = library.loadPart(part, file, diagnostics);
        EXPECT_FALSE(geometry->placeholder) << part.name;
        for (const auto& mesh : geometry->meshes)
            EXPECT_TRUE(mesh.starVertex) << part.name;
        bounds[part.name] = transformed(geometry->bounds, columnForm(part.matrix));
    }
    EXPECT_TRUE(diagnostics.empty()) << testing::PrintToString(test::toStrings(diagnostics));
    for (const auto& gesture : object.gestures)
        EXPECT_LE(bounds.at(gesture.part).exteriorDistance(handOf(gesture)), onTheHandle) << gesture.name;
    // Users stand clear of every part.
    for (const auto& position : object.positions)
        for (const auto& [part, box] : bounds)
            EXPECT_GT(box.exteriorDistance(point(position.point)), 100.0f) << position.name << " and " << part;
}

INSTANTIATE_TEST_SUITE_P(Components, ComponentTemplate, testing::Values("door", "drawer", "button"));

TEST(ComponentGeometry, DoorSwingsAboutItsHingeEdgeTowardsTheFront)
{
    const auto file = test::sourceDir() / "templates" / "components" / "door" / "door.so";
    const auto object = test::readObject(file);
    GeometryLibrary library;
    std::vector<Diagnostic> diagnostics;
    const auto leaf = library.loadPart(object.parts.at(1), file, diagnostics)->bounds;
    const auto& swing = object.actions.at(0);
    EXPECT_NEAR(float(swing.center[0]), leaf.min().x(), 3.0f);
    // Turning the leaf's free edge (x = 898, z = 0) by the action's angle about +y moves it to +z.
    const float angle = float(swing.angle);
    EXPECT_GT(-leaf.max().x() * std::sin(angle), 800.0f);
}

}  // namespace
}  // namespace somod
