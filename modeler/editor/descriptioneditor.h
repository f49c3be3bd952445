#pragma once

#include <QWidget>

#include "document.h"

class QLineEdit;
class QPlainTextEdit;
class QTableWidget;

namespace somod::editor {

// The description feature: the object's semantic name, its design intent, and free texts by
// type (thesis 4.4.2, table 4.1).
class DescriptionEditor final : public QWidget {
    Q_OBJECT
public:
    explicit DescriptionEditor(Document* document, QWidget* parent = nullptr);

    QLineEdit* nameEdit() const { return name_; }
    QPlainTextEdit* intentEdit() const { return intent_; }
    QTableWidget* textsTable() const { return texts_; }

private:
    void refresh();
    void commit(int key);

    Document* document_;
    QLineEdit* name_;
    QPlainTextEdit* intent_;
    QTableWidget* texts_;
    bool refreshing_ = false;
};

}  // namespace somod::editor
