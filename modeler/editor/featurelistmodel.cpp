#include "featurelistmodel.h"

#include <QApplication>
#include <QMimeData>
#include <QStyle>

#include "edits.h"
#include "somod/common/references.h"

namespace somod::editor {
namespace {

const char* rowMimeType = "application/x-somod-feature-row";

}  // namespace

FeatureListModel::FeatureListModel(Document* document, FeatureKind kind, QObject* parent)
    : QAbstractListModel(parent), document_(document), kind_(kind)
{
    connect(document, &Document::aboutToChange, this, &FeatureListModel::documentAboutToChange);
    connect(document, &Document::changed, this, &FeatureListModel::documentChanged);
    connect(document, &Document::diagnosticsChanged, this, [this] {
        if (rowCount() > 0)
            emit dataChanged(index(0), index(rowCount() - 1), {Qt::DecorationRole, Qt::ToolTipRole});
    });
}

int FeatureListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(featureCount(document_->object(), kind_));
}

QVariant FeatureListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const auto row = static_cast<std::size_t>(index.row());
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return QString::fromStdString(featureName(document_->object(), kind_, row));
    case Qt::DecorationRole:
    case Qt::ToolTipRole: {
        const auto diagnostics = document_->diagnosticsAbout(kind_, index.row());
        if (diagnostics.empty())
            return {};
        bool error = false;
        QStringList messages;
        for (const auto* d : diagnostics) {
            error = error || d->severity == Severity::Error;
            messages << QString::fromStdString(d->message);
        }
        if (role == Qt::ToolTipRole)
            return messages.join('\n');
        return QApplication::style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                                         : QStyle::SP_MessageBoxWarning);
    }
    default: return {};
    }
}

Qt::ItemFlags FeatureListModel::flags(const QModelIndex& index) const
{
    const auto base = QAbstractListModel::flags(index) | Qt::ItemIsDropEnabled;
    return index.isValid() ? base | Qt::ItemIsDragEnabled | Qt::ItemIsEditable : base;
}

QStringList FeatureListModel::mimeTypes() const
{
    return {rowMimeType};
}

QMimeData* FeatureListModel::mimeData(const QModelIndexList& indexes) const
{
    if (indexes.isEmpty())
        return nullptr;
    auto* data = new QMimeData;
    data->setData(rowMimeType, QByteArray::number(indexes.front().row()));
    return data;
}

bool FeatureListModel::dropMimeData(const QMimeData* data, Qt::DropAction, int row, int, const QModelIndex& parent)
{
    if (!data->hasFormat(rowMimeType))
        return false;
    const int from = data->data(rowMimeType).toInt();
    int to = row >= 0 ? row : parent.isValid() ? parent.row() : rowCount();
    if (to > from)
        --to;  // the row leaves its place before it is inserted
    to = std::clamp(to, 0, rowCount() - 1);
    moveFeature(document_, kind_, from, to);
    return false;  // the move is done; the view must not remove the dragged row
}

// Qt models announce a change before it happens: begin here, end in documentChanged.
void FeatureListModel::documentAboutToChange(const ChangeEvent& event)
{
    if (event.type == ChangeEvent::Type::Reset) {
        rowsBeforeReset_ = rowCount();  // decided in documentChanged
        return;
    }
    if (event.kind != kind_)
        return;
    switch (event.type) {
    case ChangeEvent::Type::FeatureAdded: beginInsertRows({}, event.index, event.index); break;
    case ChangeEvent::Type::FeatureRemoved: beginRemoveRows({}, event.index, event.index); break;
    case ChangeEvent::Type::FeatureMoved:
        beginMoveRows({}, event.index, event.index, {}, event.to > event.index ? event.to + 1 : event.to);
        break;
    default: break;
    }
}

void FeatureListModel::documentChanged(const ChangeEvent& event)
{
    // A rename with its references replaces the whole object, but the rows stay: the view keeps
    // its current row (a model reset would leave the list with none while the editor still
    // shows the feature). Nothing reads the model between the two signals, so a reset can
    // still be announced here when the rows did change.
    if (event.type == ChangeEvent::Type::Reset) {
        if (rowCount() == rowsBeforeReset_) {
            if (rowCount() > 0)
                emit dataChanged(index(0), index(rowCount() - 1));
        } else {
            beginResetModel();
            endResetModel();
        }
        rowsBeforeReset_ = -1;
        return;
    }
    if (event.kind != kind_)
        return;
    switch (event.type) {
    case ChangeEvent::Type::FeatureChanged: emit dataChanged(index(event.index), index(event.index)); break;
    case ChangeEvent::Type::FeatureAdded: endInsertRows(); break;
    case ChangeEvent::Type::FeatureRemoved: endRemoveRows(); break;
    case ChangeEvent::Type::FeatureMoved: endMoveRows(); break;
    default: break;
    }
}

}  // namespace somod::editor
