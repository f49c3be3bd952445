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
    void activated(const somod::editor::FeatureAddress& address);

private:
    void refresh();

    Document* document_ = nullptr;
};

// "behavior 'open_1', instruction 4" for a diagnostic's address.
QString describe(const SmartObject& object, const FeatureAddress& address);

}  // namespace somod::editor
