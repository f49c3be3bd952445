#include "featureeditor.h"

#include "somod/common/references.h"

namespace somod::editor {

FeatureEditor::FeatureEditor(Document* document, FeatureKind kind, QWidget* parent)
    : QWidget(parent), document_(document), kind_(kind)
{
    connect(document, &Document::aboutToChange, this, &FeatureEditor::documentAboutToChange);
    connect(document, &Document::changed, this, &FeatureEditor::documentChanged);
    connect(document, &Document::diagnosticsChanged, this, [this] {
        if (index_ >= 0)
            setIndex(index_);
    });
}

// Editors are deleted while the document lives on: an edit made as one closes (a field losing
// focus) must not reach it half destroyed.
FeatureEditor::~FeatureEditor()
{
    disconnect(document_, nullptr, this, nullptr);
}

void FeatureEditor::setIndex(int index)
{
    index_ = index < static_cast<int>(featureCount(document_->object(), kind_)) ? index : -1;
    setEnabled(index_ >= 0);
    refreshing_ = true;
    refresh();
    refreshing_ = false;
}

// The feature shown keeps its identity when others are added, removed or moved. This runs
// before the lists hear of the change, so a list that then selects another row has the last word.
void FeatureEditor::documentAboutToChange(const ChangeEvent& event)
{
    using Type = ChangeEvent::Type;
    if (event.kind != kind_ || index_ < 0 || event.type == Type::Reset || event.type == Type::DescriptionChanged)
        return;
    int& index = index_;
    if (event.type == Type::FeatureRemoved && event.index == index)
        index = -1;
    else if (event.type == Type::FeatureRemoved && event.index < index)
        --index;
    else if (event.type == Type::FeatureAdded && event.index <= index)
        ++index;
    else if (event.type == Type::FeatureMoved && event.index == index)
        index = event.to;
    else if (event.type == Type::FeatureMoved && event.index < index && event.to >= index)
        --index;
    else if (event.type == Type::FeatureMoved && event.index > index && event.to <= index)
        ++index;
}

void FeatureEditor::documentChanged(const ChangeEvent& event)
{
    if (event.type == ChangeEvent::Type::Reset || (event.kind == kind_ && event.type != ChangeEvent::Type::DescriptionChanged))
        setIndex(index_);
}

}  // namespace somod::editor
