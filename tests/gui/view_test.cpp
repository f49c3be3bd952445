// The 3D view as a designer uses it: the templates drawn, a click selects in the lists, the
// lists highlight in the view, a manipulator drag is one undo step, an action is defined by
// displacing a part, a command previews, and pictures from fixed cameras match references.
// The runtime first: Qt's `slots` keyword would otherwise rename its member functions.
#include "somod/runtime/definition.h"
#include "somod/runtime/scene.h"
#include "somod/runtime/transform.h"

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QListView>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QWindow>

#include "document.h"
#include "guitest.h"
#include "mainwindow.h"
#include "objectview.h"
#include "picking.h"
#include "viewmath.h"

using namespace somod;
using namespace somod::editor;
using namespace somod::view;
using somod::guitest::sourcePath;

namespace {

const char* const templates[] = {"autodoor/autodoor.so", "desk/desk.so", "lift/lift.so", "computer/computer.so",
                                 "chair/chair.so"};

// How many pixels differ from the background: a picture with the object in it.
int pixelsOtherThan(const QImage& image, QRgb background)
{
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            count += qRgb(qRed(image.pixel(x, y)), qGreen(image.pixel(x, y)), qBlue(image.pixel(x, y))) != background;
    return count;
}

// The share of pixels whose colour differs by more than `tolerance` in a channel.
double differingShare(const QImage& a, const QImage& b, int tolerance)
{
    if (a.size() != b.size())
        return 1;
    int differing = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            differing += std::abs(qRed(p) - qRed(q)) > tolerance || std::abs(qGreen(p) - qGreen(q)) > tolerance ||
                         std::abs(qBlue(p) - qBlue(q)) > tolerance;
        }
    return double(differing) / (a.width() * a.height());
}

// One row per template: its file below templates/.
void templateRows()
{
    QTest::addColumn<QString>("file");
    for (const auto* file : templates)
        QTest::newRow(file) << QString(file);
}

bool orangeish(QRgb p)
{
    return qRed(p) > qGreen(p) + 40 && qGreen(p) > qBlue(p) + 20;
}

}  // namespace

class ViewTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        QVERIFY(folder_.isValid());
        window_ = std::make_unique<MainWindow>(folder_.path() + "/recovery");
        window_->resize(1500, 900);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        view_ = window_->objectView();
        QVERIFY(view_);
    }
    void cleanup()
    {
        window_.reset();
    }

    void drawsTheThreeTemplates_data() { templateRows(); }
    void drawsTheThreeTemplates()
    {
        QFETCH(QString, file);
        QVERIFY(window_->openFile(sourcePath("templates/" + file)));
        const auto& object = window_->document()->object();
        const auto& items = view_->scene().items();
        QCOMPARE(items.size(), object.parts.size() + object.positions.size() + object.gestures.size());
        for (std::size_t i = 0; i < object.parts.size(); ++i)
            QVERIFY(view_->scene().find({FeatureKind::Part, int(i)}));
        const QImage frame = view_->capture();
        QVERIFY(!frame.isNull());
        // Framed: the object covers a good part of the view, and not all of it.
        const int drawn = pixelsOtherThan(frame, qRgb(236, 238, 242));
        QVERIFY2(drawn > frame.width() * frame.height() / 50, qPrintable(QString::number(drawn)));
        QVERIFY(drawn < frame.width() * frame.height());
        const QString name = QFileInfo(file).baseName();
        QDir().mkpath(SOMOD_SCREENSHOTS);
        view_->grabWithView(window_.get()).save(QString(SOMOD_SCREENSHOTS) + "/view-window-" + name + ".png");
    }

    // Copies of the object (a scene of many) are drawn by instancing: the parts of each copy,
    // the positions and gestures of the first only; the scene keeps one item per feature.
    void copiesShowTheirPartsAndOnlyTheFirstItsGlyphs()
    {
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        const auto& object = window_->document()->object();
        const QVector3D offset(3000, 0, 0);
        QMatrix4x4 copy;
        copy.translate(offset);
        view_->scene().rebuild(object, window_->document()->fileName(), {QMatrix4x4(), copy});
        QCOMPARE(view_->scene().items().size(), object.parts.size() + object.positions.size() + object.gestures.size());
        QVERIFY(view_->scene().bounds().max.x() > view_->scene().bounds(*view_->scene().find({FeatureKind::Part, 0})).max.x() + 2000);
        view_->setStandardView(OrbitCamera::Standard::Iso);
        view_->frameAll();
        const QImage frame = view_->capture();
        QVERIFY(!frame.isNull());
        QDir().mkpath(SOMOD_SCREENSHOTS);
        frame.save(QString(SOMOD_SCREENSHOTS) + "/view-copies.png");
        const auto pixelAt = [&](const QVector3D& point) {
            return frame.pixel((view_->project(point) * frame.devicePixelRatio()).toPoint());
        };
        const auto background = [](QRgb p) { return std::abs(qRed(p) - 236) < 8 && std::abs(qBlue(p) - 242) < 8; };
        const auto green = [](QRgb p) { return qGreen(p) > qRed(p) + 50 && qGreen(p) > qBlue(p) + 30; };
        // The desk's top, in both copies (half-way between its centre and a corner, off the handles).
        const Bounds desk = view_->scene().bounds(*view_->scene().find({FeatureKind::Part, 0}));
        const QVector3D body((desk.center().x() + desk.max.x()) / 2, desk.max.y() - 1, (desk.center().z() + desk.max.z()) / 2);
        QVERIFY2(!background(pixelAt(body)), qPrintable(QColor(pixelAt(body)).name()));
        QVERIFY2(!background(pixelAt(body + offset)), qPrintable(QColor(pixelAt(body + offset)).name()));
        // A position's arrow: on the first copy only.
        const auto* arrow = view_->scene().find({FeatureKind::Position, 0});
        QVERIFY(arrow);
        const QVector3D tip = arrow->world.map(QVector3D(0, 2, -60));  // on its disc, behind the shaft
        QVERIFY2(green(pixelAt(tip)), qPrintable(QColor(pixelAt(tip)).name()));
        QVERIFY2(!green(pixelAt(tip + offset)), qPrintable(QColor(pixelAt(tip + offset)).name()));
    }

    // A Sit gesture's matrix is where the pelvis goes: the view draws a seat there, hip-wide
    // along the seat's x, not a hand.
    void aSitGestureIsDrawnAsASeat()
    {
        QVERIFY(window_->openFile(sourcePath("templates/chair/chair.so")));
        const auto& gestures = window_->document()->object().gestures;
        const auto sit = std::find_if(gestures.begin(), gestures.end(), [](const Gesture& g) { return g.algorithm == "Sit"; });
        QVERIFY(sit != gestures.end());
        const auto* item = view_->scene().find({FeatureKind::Gesture, int(sit - gestures.begin())});
        QVERIFY(item);
        QCOMPARE(item->shape->bounds.size().x(), 340.f);
        QVERIFY(item->shape->bounds.max.z() > 300);  // the arrow the thighs point along
    }

    // A click on a part, a position and a gesture selects it in its list.
    void aClickSelectsTheFeatureInTheList()
    {
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        view_->setStandardView(OrbitCamera::Standard::Iso);
        view_->frameAll();
        const auto& object = window_->document()->object();
        const std::vector<ItemId> targets = {{FeatureKind::Position, 0},
                                             {FeatureKind::Gesture, int(object.gestures.size()) - 1},
                                             {FeatureKind::Part, 0}};
        for (const auto& target : targets) {
            const auto point = visiblePointOf(target);
            QVERIFY2(point, qPrintable(QString("no visible point of %1 %2")
                                           .arg(QString::fromStdString(std::string(toString(target.kind))))
                                           .arg(target.index)));
            QTest::mouseClick(view_->renderWindow(), Qt::LeftButton, {}, point->toPoint());
            QCOMPARE(int(window_->currentKind()), int(target.kind));
            QCOMPARE(window_->currentIndex(), target.index);
            QVERIFY(view_->selection() == target);
            QCOMPARE(window_->featureList(target.kind)->currentIndex().row(), target.index);
        }
    }

    // Choosing in a list highlights in the view, in the picture too.
    void theListSelectionIsHighlighted()
    {
        QVERIFY(window_->openFile(sourcePath("templates/lift/lift.so")));
        window_->select(FeatureKind::Part, 1);  // a door of the ground floor
        QVERIFY(view_->selection() == (ItemId{FeatureKind::Part, 1}));
        QVERIFY(view_->scene().highlight() == (ItemId{FeatureKind::Part, 1}));
        const auto* item = view_->scene().find({FeatureKind::Part, 1});
        QVERIFY(item);
        QVERIFY(orangeish(item->colorOf(0).rgb()));
        QVERIFY(!orangeish(view_->scene().find({FeatureKind::Part, 0})->colorOf(0).rgb()));
        view_->frameSelection();
        const auto point = visiblePointOf({FeatureKind::Part, 1});
        QVERIFY(point);
        const QImage frame = view_->capture();
        const QPoint pixel = (*point * frame.devicePixelRatio()).toPoint();
        QDir().mkpath(SOMOD_SCREENSHOTS);
        frame.save(QString(SOMOD_SCREENSHOTS) + "/view-highlight.png");
        QVERIFY2(orangeish(frame.pixel(pixel)), qPrintable(QColor(frame.pixel(pixel)).name()));
        // Another kind's list: nothing in the view is highlighted.
        window_->select(FeatureKind::Variable, 0);
        QVERIFY(!view_->scene().highlight());
        QVERIFY(!view_->manipulator().visible());
    }

    // A drag on a handle moves the part; the drag is one undo step, and undo puts it back.
    void aDragIsOneUndoStep()
    {
        QVERIFY(window_->openFile(sourcePath("templates/lift/lift.so")));
        auto* document = window_->document();
        window_->select(FeatureKind::Part, 6);  // button1
        const Matrix4 before = document->object().parts[6].matrix;
        const int steps = document->undoStack()->count();
        QVERIFY(view_->manipulator().visible());
        dragHandle(0, 80);
        const Matrix4 after = document->object().parts[6].matrix;
        QCOMPARE(document->undoStack()->count(), steps + 1);
        QVERIFY(after.values[12] > before.values[12]);
        // Snapped to 10 mm, the rotation rows untouched.
        QCOMPARE(std::fmod(after.values[12] - before.values[12], 10.0) == 0 ||
                     std::abs(std::remainder(after.values[12] - before.values[12], 10.0)) < 1e-9,
                 true);
        for (std::size_t i = 0; i < 12; ++i)
            QCOMPARE(after.values[i], before.values[i]);
        QCOMPARE(after.values[13], before.values[13]);
        // The view follows the document.
        QCOMPARE(view_->scene().find({FeatureKind::Part, 6})->world(0, 3), float(after.values[12]));
        document->undoStack()->undo();
        QVERIFY(document->object().parts[6].matrix == before);
        QCOMPARE(view_->scene().find({FeatureKind::Part, 6})->world(0, 3), float(before.values[12]));
    }

    // A part below another, both placed off the origin and the parent turned by a command:
    // the view draws the child where a simulation puts it, and a drag of the parent moves
    // the child with it, in one undo step.
    void aChildPartIsWhereTheRuntimePutsIt()
    {
        const QString file = folder_.path() + "/nested.so";
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write("SMART OBJECT DESCRIPTION\nPARTS\nbase base.iv\narm arm.iv\nEND\n"
                  "HIERARCHY\nbase arm\nEND\n"
                  "MATRICES\nbase 0 0 -1 0\n 0 1 0 0\n 1 0 0 0\n 500 0 0 1\n"
                  "arm 1 0 0 0\n 0 1 0 0\n 0 0 1 0\n 800 300 100 1\nEND\n"
                  "ACTIONS\nswing rotation\n0 0 200 0 1 0 1.2\nEND\n"
                  "COMMANDS\ngo swing base 0 1 0.25\nEND\n"
                  "BEHAVIORS :\nBEHAVIOR run\n  DoCmd go\nEND\nEND\n");
        out.close();
        QVERIFY(window_->openFile(file));
        auto* document = window_->document();
        const SmartObject object = document->object();
        QCOMPARE(object.parts[1].parent, std::string("base"));

        std::vector<Diagnostic> diagnostics;
        const auto definition = runtime::Definition::compile(SmartObject(object), "nested.so", diagnostics);
        QVERIFY(definition);
        runtime::Scene scene;
        const auto instance = scene.place(definition, "nested", runtime::Vector::Zero(), 0);
        std::string error;
        QVERIFY2(scene.request(instance, "run", std::nullopt, error), error.c_str());
        for (int frame = 0; frame < 100 && !scene.idle(); ++frame)
            scene.step();
        QVERIFY(scene.idle());
        const auto worlds = partWorlds(object, commandMotions(object, "go", 1));
        for (std::size_t p = 0; p < 2; ++p) {
            const auto index = *definition->names().find(FeatureKind::Part, object.parts[p].name);
            const runtime::Affine placed =
                scene.instance(instance).partFrame(index) * runtime::toAffine(object.parts[p].matrix);
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c)
                    QVERIFY2(std::abs(double(worlds[p](r, c)) - placed.matrix()(r, c)) < 1e-3,
                             qPrintable(QString("part %1 (%2, %3): view %4, runtime %5")
                                            .arg(p).arg(r).arg(c).arg(worlds[p](r, c)).arg(placed.matrix()(r, c))));
        }
        // The child is not where a matrix relative to its parent would put it.
        QVERIFY((worlds[1].map(QVector3D()) - (worlds[0] * toQt(object.parts[1].matrix)).map(QVector3D())).length() > 100);

        window_->select(FeatureKind::Part, 0);
        view_->frameSelection();
        const int steps = document->undoStack()->count();
        dragHandle(0, 80);
        QCOMPARE(document->undoStack()->count(), steps + 1);
        const double moved = document->object().parts[0].matrix.values[12] - object.parts[0].matrix.values[12];
        QVERIFY(moved > 0);
        QCOMPARE(document->object().parts[1].matrix.values[12] - object.parts[1].matrix.values[12], moved);
        QCOMPARE(document->object().parts[1].matrix.values[13], object.parts[1].matrix.values[13]);
        document->undoStack()->undo();
        QVERIFY(document->object().parts[0].matrix == object.parts[0].matrix);
        QVERIFY(document->object().parts[1].matrix == object.parts[1].matrix);
    }

    // The rotate handles turn a gesture's hand about its origin, one step a drag.
    void aTurnOfAHandIsOneUndoStep()
    {
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        auto* document = window_->document();
        window_->select(FeatureKind::Gesture, 0);
        view_->frameSelection();
        view_->manipulator().setMode(Manipulator::Mode::Rotate);
        view_->setStandardView(OrbitCamera::Standard::Top);  // the y ring faces the camera
        const Matrix4 before = document->object().gestures[0].handMatrix;
        const int steps = document->undoStack()->count();
        dragHandle(1, 0, 60);
        const Matrix4 after = document->object().gestures[0].handMatrix;
        QCOMPARE(document->undoStack()->count(), steps + 1);
        QVERIFY(!(after == before));
        // About the hand's own origin: it stays where it was.
        for (std::size_t i = 12; i < 15; ++i)
            QVERIFY(std::abs(after.values[i] - before.values[i]) < 1e-6);
        document->undoStack()->undo();
        QVERIFY(document->object().gestures[0].handMatrix == before);
    }

    // Numbers typed beside the view move a position by exactly that much.
    void numericEntryMovesAPosition()
    {
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        auto* document = window_->document();
        window_->select(FeatureKind::Position, 1);
        const auto before = document->object().positions[1];
        const auto fields = view_->findChildren<QDoubleSpinBox*>();
        QDoubleSpinBox* x = nullptr;
        for (auto* field : fields)
            if (field->prefix() == "x ")
                x = field;
        QVERIFY(x);
        x->setValue(125);
        view_->applyNumericEntry();
        QCOMPARE(document->object().positions[1].point[0], before.point[0] + 125);
        QCOMPARE(document->object().positions[1].point[2], before.point[2]);
        QVERIFY(document->object().positions[1].direction == before.direction);
        document->undoStack()->undo();
        QVERIFY(document->object().positions[1] == before);
    }

    // Displacing a part while defining an action leaves the part and saves the movement as an
    // action and a command, in one undo step; the slider plays it back.
    void anActionIsDefinedByDisplacingAPart()
    {
        QVERIFY(window_->openFile(sourcePath("templates/lift/lift.so")));
        auto* document = window_->document();
        window_->select(FeatureKind::Part, 5);  // the cabin
        const Matrix4 rest = document->object().parts[5].matrix;
        const auto actions = document->object().actions.size();
        const auto commands = document->object().commands.size();
        view_->defineActionAction()->setChecked(true);
        dragHandle(1, 0, -80);  // up
        QVERIFY(document->object().parts[5].matrix == rest);
        QVERIFY(view_->saveActionAction()->isEnabled());
        view_->saveActionAction()->trigger();
        const auto& object = document->object();
        QCOMPARE(object.actions.size(), actions + 1);
        QCOMPARE(object.commands.size(), commands + 1);
        const auto& action = object.actions.back();
        QCOMPARE(action.name, std::string("move_cabine"));
        QVERIFY(action.type == ActionType::Matrix);
        QVERIFY(action.matrix.values[13] > 0);
        QCOMPARE(action.matrix.values[12], 0.0);
        QCOMPARE(object.commands.back().part, std::string("cabine"));
        QCOMPARE(object.commands.back().action, action.name);
        // The slider previews the new command: the cabin goes up by the action's height.
        window_->select(FeatureKind::Command, int(object.commands.size()) - 1);
        QVERIFY(view_->commandSlider()->isEnabled());
        view_->commandSlider()->setValue(view_->commandSlider()->maximum());
        QCOMPARE(view_->scene().find({FeatureKind::Part, 5})->world(1, 3), float(rest.values[13] + action.matrix.values[13]));
        view_->commandSlider()->setValue(view_->commandSlider()->maximum() / 2);
        QCOMPARE(view_->scene().find({FeatureKind::Part, 5})->world(1, 3),
                 float(rest.values[13] + action.matrix.values[13] / 2));
        QVERIFY(document->object().parts[5].matrix == rest);
        document->undoStack()->undo();
        QCOMPARE(document->object().actions.size(), actions);
        QCOMPARE(document->object().commands.size(), commands);
    }

    // A rotation of a part about one axis is saved as a rotation action.
    void aTurnIsSavedAsARotation()
    {
        QVERIFY(window_->openFile(sourcePath("templates/desk/desk.so")));
        auto* document = window_->document();
        window_->select(FeatureKind::Part, 3);  // door
        view_->manipulator().setMode(Manipulator::Mode::Rotate);
        view_->setStandardView(OrbitCamera::Standard::Top);
        view_->defineActionAction()->setChecked(true);
        dragHandle(1, 0, 60);
        view_->saveActionAction()->trigger();
        const auto& action = document->object().actions.back();
        QVERIFY(action.type == ActionType::Rotation);
        QCOMPARE(action.axis[1], 1.0);
        QVERIFY(action.angle != 0);
    }

    // Pictures of the templates from fixed cameras, against the references in
    // tests/gui/references (SOMOD_UPDATE_REFERENCES=1 writes them instead).
    void picturesMatchTheReferences_data() { templateRows(); }
    void picturesMatchTheReferences()
    {
        QFETCH(QString, file);
        window_.reset();
        ObjectView view;
        view.setFixedSize(640, 520);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        std::vector<Diagnostic> diagnostics;
        auto document = Document::open(sourcePath("templates/" + file), diagnostics);
        QVERIFY(document);
        view.setDocument(document.get());
        view.setStandardView(OrbitCamera::Standard::Iso);
        view.frameAll();
        view.capture();  // the first frame may still have the old camera
        const QImage picture = view.capture().convertToFormat(QImage::Format_RGB32);
        QVERIFY(!picture.isNull());
        const QString name = "view-" + QFileInfo(file).baseName() + ".png";
        QDir().mkpath(SOMOD_SCREENSHOTS);
        picture.save(QString(SOMOD_SCREENSHOTS) + "/" + name);
        const QString reference = sourcePath("tests/gui/references/" + name);
        if (qEnvironmentVariableIsSet("SOMOD_UPDATE_REFERENCES"))
            picture.save(reference);
        const QImage expected = QImage(reference).convertToFormat(QImage::Format_RGB32);
        QVERIFY2(!expected.isNull(), qPrintable("no reference " + reference));
        const double share = differingShare(picture, expected, 48);
        QVERIFY2(share < 0.01, qPrintable(QString("%1% of the pixels differ").arg(share * 100)));
    }

private:
    // A point on the screen where a click finds `id`: its centre, else a point of its mesh.
    std::optional<QPointF> visiblePointOf(const ItemId& id)
    {
        const auto* item = view_->scene().find(id);
        if (!item)
            return std::nullopt;
        std::vector<QVector3D> candidates = {view_->scene().bounds(*item).center()};
        for (const auto& mesh : item->shape->meshes)
            for (std::size_t v = 0; v < mesh->vertexCount(); v += 7)
                candidates.push_back(item->world.map(mesh->vertex(v) * 0.9f + mesh->bounds.center() * 0.1f));
        const QPointF center = view_->project(view_->manipulator().center());
        for (const auto& candidate : candidates) {
            const QPointF pixel = view_->project(candidate);
            // Not where the manipulator's handles are drawn over the item.
            bool underHandles = false;
            for (int axis = 0; axis < 3 && view_->manipulator().visible(); ++axis)
                underHandles = underHandles ||
                               distanceToSegment(pixel, center, view_->manipulator().handlePoint(view_->camera(), axis)) < 24;
            if (underHandles)
                continue;
            QVector3D origin, direction;
            view_->camera().ray(pixel, origin, direction);
            if (view_->scene().pick(origin, direction) == id)
                return pixel;
        }
        return std::nullopt;
    }

    // Presses on a handle, drags by (dx, dy) pixels in steps, releases.
    void dragHandle(int axis, int dx, int dy = 0)
    {
        auto* window = view_->renderWindow();
        const QPoint start = view_->manipulator().handlePoint(view_->camera(), axis).toPoint();
        QVERIFY(view_->manipulator().handleAt(view_->camera(), start) == axis);
        QTest::mousePress(window, Qt::LeftButton, {}, start);
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(window, start + QPoint(dx * i / 4, dy * i / 4));
        QTest::mouseRelease(window, Qt::LeftButton, {}, start + QPoint(dx, dy));
    }

    QTemporaryDir folder_;
    std::unique_ptr<MainWindow> window_;
    ObjectView* view_ = nullptr;
};

QTEST_MAIN(ViewTest)
#include "view_test.moc"
