#pragma once

#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>


#include "document.h"

class QWidget;

namespace somod::editor {

// Keeps unsaved work safe: while a document has changes, it is written (as JSON, atomically)
// to the recovery folder a second after the last edit. Each session holds a lock file there;
// the files of a session whose lock is stale (it crashed or was killed) are offered back at
// the next start.
class Recovery final : public QObject {
    Q_OBJECT
public:
    explicit Recovery(QString folder = {}, QObject* parent = nullptr);
    ~Recovery() override;

    void watch(Document* document);
    // Writes the document now if it has changes (the timer does this after edits).
    void saveNow();
    // This session's work is safe elsewhere (saved, or dropped on purpose).
    void discard();
    // The work of sessions that ended without saving: the newest, ready to edit, with its
    // original file name and marked modified; null when there is none or the user declines.
    // With `ask` false it does not ask (for tests and --recover).
    std::unique_ptr<Document> recover(QWidget* parent, bool ask = true);
    int pendingCount() const;

    const QString& folder() const { return folder_; }
    QString sessionFile() const { return folder_ + "/" + session_ + ".json"; }
    void setDelay(int milliseconds) { timer_.setInterval(milliseconds); }

private:
    QStringList orphans() const;

    QString folder_;
    QString session_;
    std::unique_ptr<QLockFile> lock_;
    QTimer timer_;
    Document* document_ = nullptr;
};

}  // namespace somod::editor
