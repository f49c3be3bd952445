#pragma once

#include <QTreeWidget>

#include "document.h"

namespace somod::editor {

// The validator's errors and warnings, live: each row says which feature (and instruction)
// it is about; activating a row selects that feature.
class DiagnosticsPanel final : public QTreeWidget {
    Q_OBJECT
public:
    explicit DiagnosticsPanel(QWidget* parent = nullptr);
    void setDocument(Document* document);

signals:
    void activated(const somod::Subject& subject);

private:
    void refresh();

    Document* document_ = nullptr;
};

}  // namespace somod::editor
