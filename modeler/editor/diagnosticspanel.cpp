#include "diagnosticspanel.h"

#include <QHeaderView>
#include <QStyle>

#include "edits.h"
#include "somod/common/references.h"

namespace somod::editor {

QString describe(const SmartObject& object, const FeatureAddress& address)
{
    if (address.description || address.index < 0)
        return QObject::tr("the object");
    const auto count = featureCount(object, address.kind);
    if (static_cast<std::size_t>(address.index) >= count)
        return kindName(address.kind).toLower();
    QString text = QString("%1 '%2'").arg(kindName(address.kind).toLower(),
                                          QString::fromStdString(featureName(object, address.kind,
                                                                             static_cast<std::size_t>(address.index))));
    if (address.instruction >= 0)
        text += QObject::tr(", instruction %1").arg(address.instruction + 1);
    return text;
}

DiagnosticsPanel::DiagnosticsPanel(QWidget* parent) : QTreeWidget(parent)
{
    setObjectName("diagnostics");
    setColumnCount(2);
    setHeaderLabels({tr("Where"), tr("Problem")});
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
        const auto row = indexOfTopLevelItem(item);
        if (document_ && row >= 0 && row < static_cast<int>(document_->addresses().size()))
            emit activated(document_->addresses()[static_cast<std::size_t>(row)]);
    });
}

void DiagnosticsPanel::setDocument(Document* document)
{
    if (document_)
        disconnect(document_, nullptr, this, nullptr);
    document_ = document;
    connect(document_, &Document::diagnosticsChanged, this, &DiagnosticsPanel::refresh);
    refresh();
}

void DiagnosticsPanel::refresh()
{
    clear();
    const auto& diagnostics = document_->diagnostics();
    const auto& addresses = document_->addresses();
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        auto* item = new QTreeWidgetItem(this);
        const bool error = diagnostics[i].severity == Severity::Error;
        item->setIcon(0, style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning));
        item->setText(0, describe(document_->object(), addresses[i]));
        item->setText(1, QString::fromStdString(diagnostics[i].message));
        item->setToolTip(1, item->text(1));
    }
}

}  // namespace somod::editor
