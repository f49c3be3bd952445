#include <QLabel>
#include <QVBoxLayout>

#include "../edits.h"
#include "actioneditor.h"
#include "behavioreditor.h"
#include "commandeditor.h"
#include "featureeditor.h"
#include "gestureeditor.h"
#include "parteditor.h"
#include "positioneditor.h"
#include "statemachineeditor.h"
#include "variableeditor.h"

namespace somod::editor {
namespace {

// Stands in for an editor that is not written yet: shows the feature's name.
class PlaceholderEditor final : public FeatureEditor {
public:
    PlaceholderEditor(Document* document, FeatureKind kind, QWidget* parent)
        : FeatureEditor(document, kind, parent), label_(new QLabel)
    {
        auto* layout = new QVBoxLayout(this);
        layout->addWidget(label_);
        layout->addStretch();
    }

protected:
    void refresh() override
    {
        label_->setText(index() < 0 ? tr("Nothing selected") : kindName(kind()) + " " + QString::number(index()));
    }

private:
    QLabel* label_;
};

}  // namespace

FeatureEditor* createFeatureEditor(FeatureKind kind, Document* document, QWidget* parent)
{
    switch (kind) {
    case FeatureKind::Part: return new PartEditor(document, parent);
    case FeatureKind::Action: return new ActionEditor(document, parent);
    case FeatureKind::Command: return new CommandEditor(document, parent);
    case FeatureKind::Position: return new PositionEditor(document, parent);
    case FeatureKind::Gesture: return new GestureEditor(document, parent);
    case FeatureKind::Variable: return new VariableEditor(document, parent);
    case FeatureKind::Behavior: return createBehaviorEditor(document, parent);
    case FeatureKind::StateMachine: return new StateMachineEditor(document, parent);
    }
    return new PlaceholderEditor(document, kind, parent);
}

}  // namespace somod::editor
