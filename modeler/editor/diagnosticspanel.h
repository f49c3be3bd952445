#pragma once

#include <QTreeWidget>

#include "document.h"

namespace somod::editor {

// The validator's errors and warnings, live, then what the preview's runtime reported (reach
// errors, requests unavailable or failed: setReports): each row says which feature (and
// instruction) it is about; activating a row selects that feature.
class DiagnosticsPanel final : public QTreeWidget {
    Q_OBJECT
public:
    explicit DiagnosticsPanel(QWidget* parent = nullptr);
    void setDocument(Document* document);
    void setReports(std::vector<Diagnostic> reports);

signals:
    void activated(const somod::Subject& subject);

private:
    void refresh();

    const Diagnostic* at(int row) const;

    Document* document_ = nullptr;
    std::vector<Diagnostic> reports_;
};

}  // namespace somod::editor
