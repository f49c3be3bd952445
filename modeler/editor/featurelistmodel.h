#pragma once

#include <QAbstractListModel>

#include "document.h"

namespace somod::editor {

// The features of one kind as a list for a view: names, with the validator's diagnostics
// as an icon and a tooltip; rows move by drag and drop (one undo step each).
class FeatureListModel final : public QAbstractListModel {
    Q_OBJECT
public:
    FeatureListModel(Document* document, FeatureKind kind, QObject* parent = nullptr);

    FeatureKind kind() const { return kind_; }
    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

private:
    void documentAboutToChange(const ChangeEvent& event);
    void documentChanged(const ChangeEvent& event);

    Document* document_;
    FeatureKind kind_;
    int rowsBeforeReset_ = -1;
};

}  // namespace somod::editor
