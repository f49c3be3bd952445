#include <QLabel>
#include <QVBoxLayout>

#include "../edits.h"
#include "behavioreditor.h"
#include "featureeditor.h"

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

// Until the behavior editor exists.
FeatureEditor* createBehaviorEditor(Document* document, QWidget* parent)
{
    return new PlaceholderEditor(document, FeatureKind::Behavior, parent);
}

FeatureEditor* createFeatureEditor(FeatureKind kind, Document* document, QWidget* parent)
{
    if (kind == FeatureKind::Behavior)
        return createBehaviorEditor(document, parent);
    return new PlaceholderEditor(document, kind, parent);
}

}  // namespace somod::editor
