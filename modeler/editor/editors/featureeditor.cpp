#include "featureeditor.h"

#include "somod/common/references.h"

namespace somod::editor {

FeatureEditor::FeatureEditor(Document* document, FeatureKind kind, QWidget* parent)
    : QWidget(parent), document_(document), kind_(kind)
{
    connect(document, &Document::changed, this, &FeatureEditor::documentChanged);
    connect(document, &Document::diagnosticsChanged, this, [this] {
        if (index_ >= 0)
            setIndex(index_);
    });
}

void FeatureEditor::setIndex(int index)
{
    index_ = index < static_cast<int>(featureCount(document_->object(), kind_)) ? index : -1;
    setEnabled(index_ >= 0);
    refreshing_ = true;
    refresh();
    refreshing_ = false;
}

void FeatureEditor::documentChanged(const ChangeEvent& event)
{
    using Type = ChangeEvent::Type;
    if (event.type == Type::Reset) {
        setIndex(index_);
        return;
    }
    if (event.kind != kind_ || index_ < 0 || event.type == Type::DescriptionChanged)
        return;
    int index = index_;
    if (event.type == Type::FeatureRemoved && event.index == index)
        index = -1;
    else if (event.type == Type::FeatureRemoved && event.index < index)
        --index;
    else if (event.type == Type::FeatureAdded && event.index <= index)
        ++index;
    else if (event.type == Type::FeatureMoved && event.index == index)
        index = event.to;
    else if (event.type == Type::FeatureMoved) {
        if (event.index < index && event.to >= index)
            --index;
        else if (event.index > index && event.to <= index)
            ++index;
    } else if (event.type != Type::FeatureChanged || event.index != index)
        return;
    setIndex(index);
}

}  // namespace somod::editor
