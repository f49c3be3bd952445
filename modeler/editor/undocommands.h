#pragma once

#include <QCoreApplication>
#include <QUndoCommand>

#include "document.h"

namespace somod::editor {

// Ids for QUndoStack merging: successive edits of one field of one feature merge into one
// undo step (typing a name letter by letter is one edit).
enum class CommandId : int { ChangeFeature = 1, ChangeDescription = 2 };

// What part of a feature an edit changes: edits merge only with edits of the same field.
// Editors pass a field's own key; 0 never merges.
using MergeKey = int;

// Replaces feature `index` of `Kind` with a new value (Tiled's ChangeValue).
template <FeatureKind Kind>
class ChangeFeature final : public QUndoCommand {
public:
    using Feature = FeatureType<Kind>;
    ChangeFeature(Document* document, int index, Feature after, const QString& text, MergeKey key = 0)
        : QUndoCommand(text), document_(document), index_(index),
          before_(featureList<Kind>(document->object())[static_cast<std::size_t>(index)]), after_(std::move(after)),
          key_(key)
    {
    }
    int id() const override { return key_ ? static_cast<int>(CommandId::ChangeFeature) : -1; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* next = dynamic_cast<const ChangeFeature*>(other);
        if (!next || next->document_ != document_ || next->index_ != index_ || next->key_ != key_)
            return false;
        after_ = next->after_;
        return true;
    }
    void redo() override { set(after_); }
    void undo() override { set(before_); }

private:
    void set(const Feature& value)
    {
        document_->apply({ChangeEvent::Type::FeatureChanged, Kind, index_},
                         [&](SmartObject& o) { featureList<Kind>(o)[static_cast<std::size_t>(index_)] = value; });
    }
    Document* document_;
    int index_;
    Feature before_;
    Feature after_;
    MergeKey key_;
};

// Inserts a feature at `index`.
template <FeatureKind Kind>
class InsertFeature final : public QUndoCommand {
public:
    InsertFeature(Document* document, int index, FeatureType<Kind> feature, const QString& text)
        : QUndoCommand(text), document_(document), index_(index), feature_(std::move(feature))
    {
    }
    void redo() override { insert(document_, index_, feature_); }
    void undo() override { erase(document_, index_); }

    static void insert(Document* document, int index, const FeatureType<Kind>& feature)
    {
        document->apply({ChangeEvent::Type::FeatureAdded, Kind, index}, [&](SmartObject& o) {
            auto& list = featureList<Kind>(o);
            list.insert(list.begin() + index, feature);
        });
    }
    static void erase(Document* document, int index)
    {
        document->apply({ChangeEvent::Type::FeatureRemoved, Kind, index}, [&](SmartObject& o) {
            auto& list = featureList<Kind>(o);
            list.erase(list.begin() + index);
        });
    }

private:
    Document* document_;
    int index_;
    FeatureType<Kind> feature_;
};

// Removes the feature at `index`.
template <FeatureKind Kind>
class RemoveFeature final : public QUndoCommand {
public:
    RemoveFeature(Document* document, int index, const QString& text)
        : QUndoCommand(text), document_(document), index_(index),
          feature_(featureList<Kind>(document->object())[static_cast<std::size_t>(index)])
    {
    }
    void redo() override { InsertFeature<Kind>::erase(document_, index_); }
    void undo() override { InsertFeature<Kind>::insert(document_, index_, feature_); }

private:
    Document* document_;
    int index_;
    FeatureType<Kind> feature_;
};

// Moves the feature at `from` to `to` (the order matters: slots, command lines, plans).
template <FeatureKind Kind>
class MoveFeature final : public QUndoCommand {
public:
    MoveFeature(Document* document, int from, int to, const QString& text)
        : QUndoCommand(text), document_(document), from_(from), to_(to)
    {
    }
    void redo() override { move(from_, to_); }
    void undo() override { move(to_, from_); }

private:
    void move(int from, int to)
    {
        document_->apply({ChangeEvent::Type::FeatureMoved, Kind, from, to}, [&](SmartObject& o) {
            auto& list = featureList<Kind>(o);
            auto feature = std::move(list[static_cast<std::size_t>(from)]);
            list.erase(list.begin() + from);
            list.insert(list.begin() + to, std::move(feature));
        });
    }
    Document* document_;
    int from_;
    int to_;
};

// Replaces the whole object: for edits that reach everywhere (a rename that updates every
// reference, a deletion of referenced features, an import).
class ReplaceObject final : public QUndoCommand {
public:
    ReplaceObject(Document* document, SmartObject after, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document* document_;
    SmartObject before_;
    SmartObject after_;
};

// Changes the description (name, intent, texts).
class ChangeDescription final : public QUndoCommand {
public:
    ChangeDescription(Document* document, Description after, const QString& text, MergeKey key = 0);
    int id() const override { return key_ ? static_cast<int>(CommandId::ChangeDescription) : -1; }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;
    void undo() override;

private:
    Document* document_;
    Description before_;
    Description after_;
    MergeKey key_;
};

}  // namespace somod::editor
