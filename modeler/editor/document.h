#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "changeevent.h"
#include "featuretraits.h"
#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::editor {

// An open smart object (Tiled's Document): the model, its file, its undo stack, and the
// diagnostics of the validator, kept up to date. Every edit is a QUndoCommand on the stack
// (undocommands.h); views listen to changed() and update what it names.
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(SmartObject object = {}, QString fileName = {}, QObject* parent = nullptr);

    const SmartObject& object() const { return object_; }
    QUndoStack* undoStack() { return &undoStack_; }
    const QString& fileName() const { return fileName_; }
    void setFileName(const QString& fileName);
    bool isModified() const { return !undoStack_.isClean(); }

    // The validator's diagnostics of the object as it is now; each says what it is about
    // (Diagnostic::subject), and a message that cites another element names it.
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    bool hasErrors() const;
    // The diagnostics about one feature (for marking it in lists), or one instruction.
    std::vector<const Diagnostic*> diagnosticsAbout(FeatureKind kind, int index, int instruction = -1) const;

    // Reads a file with the format its extension names; null, with the reasons, when it cannot.
    static std::unique_ptr<Document> open(const QString& path, std::vector<Diagnostic>& diagnostics);
    // Writes atomically (QSaveFile) in the format `path` names; the document is then clean.
    // Returns false, with the reasons, when nothing was written.
    bool save(const QString& path, std::vector<Diagnostic>& diagnostics);
    // What saving to `path` would leave out (the legacy format cannot hold everything).
    std::vector<Diagnostic> losses(const QString& path) const;

    // For undo commands only: changes the model with `change`, telling views before and after.
    template <typename Change>
    void apply(const ChangeEvent& event, Change&& change)
    {
        emit aboutToChange(event);
        change(object_);
        notify(event);
    }

signals:
    void aboutToChange(const somod::editor::ChangeEvent& event);
    void changed(const somod::editor::ChangeEvent& event);
    void diagnosticsChanged();
    void fileNameChanged(const QString& fileName);
    void modifiedChanged(bool modified);

private:
    void notify(const ChangeEvent& event);
    void revalidate();

    SmartObject object_;
    QString fileName_;
    QUndoStack undoStack_;
    std::vector<Diagnostic> diagnostics_;
    bool validationPending_ = false;
};

}  // namespace somod::editor
