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
        if (const auto* diagnostic = at(indexOfTopLevelItem(item)))
            emit activated(diagnostic->subject);
    });
}

void DiagnosticsPanel::setDocument(Document* document)
{
    if (document_)
        disconnect(document_, nullptr, this, nullptr);
    document_ = document;
    reports_.clear();
    connect(document_, &Document::diagnosticsChanged, this, &DiagnosticsPanel::refresh);
    refresh();
}

void DiagnosticsPanel::setReports(std::vector<Diagnostic> reports)
{
    reports_ = std::move(reports);
    refresh();
}

const Diagnostic* DiagnosticsPanel::at(int row) const
{
    if (!document_ || row < 0)
        return nullptr;
    const auto r = static_cast<std::size_t>(row);
    const auto& diagnostics = document_->diagnostics();
    if (r < diagnostics.size())
        return &diagnostics[r];
    return r - diagnostics.size() < reports_.size() ? &reports_[r - diagnostics.size()] : nullptr;
}

void DiagnosticsPanel::refresh()
{
    clear();
    if (!document_)
        return;
    const auto rows = document_->diagnostics().size() + reports_.size();
    for (std::size_t i = 0; i < rows; ++i) {
        const Diagnostic& diagnostic = *at(static_cast<int>(i));
        auto* item = new QTreeWidgetItem(this);
        const bool error = diagnostic.severity == Severity::Error;
        item->setIcon(0, style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning));
        item->setText(0, describe(document_->object(), diagnostic.subject));
        item->setText(1, QString::fromStdString(diagnostic.message));
        item->setToolTip(1, item->text(1));
    }
}

}  // namespace somod::editor
