#include "diagnosticspanel.h"

#include <QHeaderView>
#include <QStyle>

#include "edits.h"

namespace somod::editor {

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
        if (document_ && row >= 0 && row < static_cast<int>(document_->diagnostics().size()))
            emit activated(document_->diagnostics()[static_cast<std::size_t>(row)].subject);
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
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        auto* item = new QTreeWidgetItem(this);
        const bool error = diagnostics[i].severity == Severity::Error;
        item->setIcon(0, style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning));
        item->setText(0, describe(document_->object(), diagnostics[i].subject));
        item->setText(1, QString::fromStdString(diagnostics[i].message));
        item->setToolTip(1, item->text(1));
    }
}

}  // namespace somod::editor
