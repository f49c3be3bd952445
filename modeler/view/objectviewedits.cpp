// The view's edits: what a finished drag, the numeric fields and a defined action push on
// the document's undo stack, and the displaced drawing while a drag goes on.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>

#include "document.h"
#include "edits.h"
#include "objectview.h"
#include "undocommands.h"

namespace somod::view {
namespace {

QString name(const std::string& text)
{
    return QString::fromStdString(text);
}

}  // namespace

void ObjectView::showDrag(const Displacement& step)
{
    // The numeric fields follow the drag.
    for (int a = 0; a < 3; ++a)
        numeric_[a]->setValue(step.type == Displacement::Type::Translate ? step.axis[std::size_t(a)] * step.amount : 0);
    angle_->setValue(step.type == Displacement::Type::Rotate ? step.amount : 0);
    if (step.type == Displacement::Type::Rotate)
        angleAxis_->setCurrentIndex(step.axis[0] != 0 ? 0 : step.axis[1] != 0 ? 1 : 2);
    auto steps = definedSteps_;
    steps.push_back(step);
    previewDisplacement(steps);
}

// Draws the selection displaced by `steps` (a part with the parts below it); the document
// is not touched.
void ObjectView::previewDisplacement(const std::vector<Displacement>& steps)
{
    if (!document_ || !selection_)
        return;
    SmartObject moved = document_->object();
    const auto i = std::size_t(selection_->index);
    for (const auto& step : steps) {
        if (step.isNone())
            continue;
        switch (selection_->kind) {
        case FeatureKind::Part:
            for (const int p : partSubtree(moved, selection_->index))
                moved.parts[std::size_t(p)].matrix = displacedPartMatrix(moved, p, {step});
            break;
        case FeatureKind::Position: moved.positions[i] = displacedPosition(moved.positions[i], step); break;
        case FeatureKind::Gesture:
            moved.gestures[i].handMatrix = displacedHandMatrix(moved.gestures[i].handMatrix, step);
            break;
        default: break;
        }
    }
    scene_->place(moved);
}

void ObjectView::commit(const Displacement& step)
{
    if (!document_ || !selection_ || step.isNone()) {
        replace();
        return;
    }
    const auto& object = document_->object();
    const int index = selection_->index;
    const auto i = std::size_t(index);
    const bool turn = step.type == Displacement::Type::Rotate;
    switch (selection_->kind) {
    case FeatureKind::Part: {
        if (defineAction_->isChecked()) {
            definedSteps_.push_back(step);
            saveAction_->setEnabled(true);
            replace();
            return;
        }
        // Matrices are in object coordinates: the parts below this one move with it, all in
        // one undo step.
        const QString text = (turn ? tr("Turn part '%1'") : tr("Move part '%1'")).arg(name(object.parts[i].name));
        const auto subtree = partSubtree(object, index);
        std::vector<Part> moved;
        for (const int p : subtree) {
            moved.push_back(object.parts[std::size_t(p)]);
            moved.back().matrix = displacedPartMatrix(object, p, {step});
        }
        auto* stack = document_->undoStack();
        if (subtree.size() > 1)
            stack->beginMacro(text);
        for (std::size_t k = 0; k < subtree.size(); ++k)
            editor::changeFeature<FeatureKind::Part>(document_, subtree[k], moved[k], text);
        if (subtree.size() > 1)
            stack->endMacro();
        break;
    }
    case FeatureKind::Position: {
        const auto position = displacedPosition(object.positions[i], step);
        editor::changeFeature<FeatureKind::Position>(
            document_, index, position,
            (turn ? tr("Turn position '%1'") : tr("Move position '%1'")).arg(name(position.name)));
        break;
    }
    case FeatureKind::Gesture: {
        auto gesture = object.gestures[i];
        gesture.handMatrix = displacedHandMatrix(gesture.handMatrix, step);
        editor::changeFeature<FeatureKind::Gesture>(
            document_, index, gesture,
            (turn ? tr("Turn the hand of '%1'") : tr("Move the hand of '%1'")).arg(name(gesture.name)));
        break;
    }
    default: break;
    }
    replace();
}

void ObjectView::applyNumericEntry()
{
    if (!document_ || !selection_)
        return;
    const QVector3D by(float(numeric_[0]->value()), float(numeric_[1]->value()), float(numeric_[2]->value()));
    std::vector<Displacement> steps;
    if (!by.isNull())
        steps.push_back({Displacement::Type::Translate, toVec3(by.normalized()), {}, double(by.length())});
    if (angle_->value() != 0) {
        Vec3 axis{0, 0, 0};
        axis[std::size_t(angleAxis_->currentIndex())] = 1;
        steps.push_back({Displacement::Type::Rotate, axis, toVec3(manipulator_->center()), angle_->value()});
    }
    if (steps.size() > 1 && !defineAction_->isChecked())
        document_->undoStack()->beginMacro(tr("Move and turn"));
    for (const auto& step : steps)
        commit(step);
    if (steps.size() > 1 && !defineAction_->isChecked())
        document_->undoStack()->endMacro();
}

void ObjectView::saveDefinedAction()
{
    editor::Document* document = document_.data();
    if (!document || definedSteps_.empty() || !selection_ || selection_->kind != FeatureKind::Part)
        return;
    const auto& object = document->object();
    const auto& part = object.parts[std::size_t(selection_->index)];
    const auto action = actionFromDisplacement(object, selection_->index, definedSteps_,
                                               editor::uniqueName(object, FeatureKind::Action, "move_" + part.name));
    CommandLine line;
    line.name = editor::uniqueName(object, FeatureKind::Command, action.name);
    line.action = action.name;
    line.part = part.name;
    definedSteps_.clear();
    auto* stack = document->undoStack();
    const QString text = tr("Define action '%1'").arg(name(action.name));
    stack->beginMacro(text);
    stack->push(new editor::InsertFeature<FeatureKind::Action>(document, int(object.actions.size()), action, text));
    stack->push(new editor::InsertFeature<FeatureKind::Command>(document, int(document->object().commands.size()),
                                                                line, text));
    stack->endMacro();
    defineAction_->setChecked(false);
    saveAction_->setEnabled(false);
    replace();
}

void ObjectView::cancelDefinedAction()
{
    definedSteps_.clear();
    saveAction_->setEnabled(false);
    replace();
}

}  // namespace somod::view
