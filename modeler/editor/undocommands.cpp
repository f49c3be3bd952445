#include "undocommands.h"

namespace somod::editor {

ReplaceObject::ReplaceObject(Document* document, SmartObject after, const QString& text)
    : QUndoCommand(text), document_(document), before_(document->object()), after_(std::move(after))
{
}

void ReplaceObject::redo()
{
    document_->apply({ChangeEvent::Type::Reset}, [this](SmartObject& o) { o = after_; });
}

void ReplaceObject::undo()
{
    document_->apply({ChangeEvent::Type::Reset}, [this](SmartObject& o) { o = before_; });
}

ChangeDescription::ChangeDescription(Document* document, Description after, const QString& text, MergeKey key)
    : QUndoCommand(text), document_(document), before_(document->object().description), after_(std::move(after)),
      key_(key)
{
}

bool ChangeDescription::mergeWith(const QUndoCommand* other)
{
    const auto* next = dynamic_cast<const ChangeDescription*>(other);
    if (!next || next->document_ != document_ || next->key_ != key_)
        return false;
    after_ = next->after_;
    return true;
}

void ChangeDescription::redo()
{
    document_->apply({ChangeEvent::Type::DescriptionChanged}, [this](SmartObject& o) { o.description = after_; });
}

void ChangeDescription::undo()
{
    document_->apply({ChangeEvent::Type::DescriptionChanged}, [this](SmartObject& o) { o.description = before_; });
}

}  // namespace somod::editor
