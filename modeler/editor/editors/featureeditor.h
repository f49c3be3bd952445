#pragma once

#include <QWidget>

#include "../document.h"

namespace somod::editor {

// The panel that edits one feature of one kind (thesis 4.4: a dialog per feature type).
// It shows feature index() and refreshes when the document changes it; its edits go
// through edits.h, so each is an undo step.
class FeatureEditor : public QWidget {
    Q_OBJECT
public:
    FeatureEditor(Document* document, FeatureKind kind, QWidget* parent = nullptr);
    ~FeatureEditor() override;

    FeatureKind kind() const { return kind_; }
    int index() const { return index_; }
    // Shows feature `index`, or nothing for -1.
    void setIndex(int index);
    // Selects an instruction, for editors of plans (a click on a diagnostic).
    virtual void selectInstruction(int instruction) { (void)instruction; }

protected:
    Document* document() const { return document_; }
    // Shows the feature as the document holds it now (called after every change to it).
    virtual void refresh() = 0;
    // True while refresh() fills the widgets, so that their change signals make no edit.
    bool refreshing() const { return refreshing_; }

private:
    void documentAboutToChange(const ChangeEvent& event);
    void documentChanged(const ChangeEvent& event);

    Document* document_;
    FeatureKind kind_;
    int index_ = -1;
    bool refreshing_ = false;
};

// The editor for `kind`.
FeatureEditor* createFeatureEditor(FeatureKind kind, Document* document, QWidget* parent);

}  // namespace somod::editor
