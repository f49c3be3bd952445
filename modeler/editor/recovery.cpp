#include "recovery.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>
#include <algorithm>

#include "somod/formats/jsonformat.h"

namespace somod::editor {

Recovery::Recovery(QString folder, QObject* parent)
    : QObject(parent),
      folder_(folder.isEmpty() ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery"
                               : std::move(folder)),
      session_(QDateTime::currentDateTimeUtc().toString("yyyyMMdd-hhmmss") + "-" +
               QUuid::createUuid().toString(QUuid::Id128).left(8))
{
    QDir().mkpath(folder_);
    lock_ = std::make_unique<QLockFile>(folder_ + "/" + session_ + ".lock");
    lock_->setStaleLockTime(0);
    lock_->tryLock(0);
    timer_.setSingleShot(true);
    timer_.setInterval(1000);
    connect(&timer_, &QTimer::timeout, this, &Recovery::saveNow);
}

Recovery::~Recovery()
{
    // A session that ends normally leaves nothing behind but what it could not save.
    if (document_ && !document_->isModified())
        discard();
}

void Recovery::watch(Document* document)
{
    if (document_)
        disconnect(document_, nullptr, this, nullptr);
    document_ = document;
    connect(document, &Document::changed, this, [this] { timer_.start(); });
    connect(document, &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            discard();
    });
}

void Recovery::saveNow()
{
    timer_.stop();
    if (!document_ || !document_->isModified())
        return;
    const auto written = JsonFormat().write(document_->object(), "recovery.json");
    if (!written.ok())
        return;
    QSaveFile file(sessionFile());
    if (file.open(QIODevice::WriteOnly)) {
        file.write(written.bytes.data(), static_cast<qint64>(written.bytes.size()));
        file.commit();
    }
    QSaveFile origin(folder_ + "/" + session_ + ".origin");
    if (origin.open(QIODevice::WriteOnly)) {
        origin.write(document_->fileName().toUtf8());
        origin.commit();
    }
}

void Recovery::discard()
{
    timer_.stop();
    QFile::remove(sessionFile());
    QFile::remove(folder_ + "/" + session_ + ".origin");
}

// Recovery files whose session is gone: its lock can be taken (QLockFile sees the owner dead).
QStringList Recovery::orphans() const
{
    QStringList found;
    const auto entries = QDir(folder_).entryInfoList({"*.json"}, QDir::Files, QDir::Name);
    for (const auto& entry : entries) {
        const auto base = entry.completeBaseName();
        if (base == session_)
            continue;
        QLockFile lock(folder_ + "/" + base + ".lock");
        lock.setStaleLockTime(0);
        if (lock.tryLock(0)) {
            lock.unlock();
            found << entry.absoluteFilePath();
        }
    }
    return found;
}

int Recovery::pendingCount() const
{
    return static_cast<int>(orphans().size());
}

std::unique_ptr<Document> Recovery::recover(QWidget* parent, bool ask)
{
    const auto files = orphans();
    if (files.isEmpty())
        return nullptr;
    if (ask && QMessageBox::question(parent, tr("Recover unsaved work"),
                                     tr("somod ended without saving %n object(s). Recover the last one?", nullptr,
                                        static_cast<int>(files.size())),
                                     QMessageBox::Yes | QMessageBox::No) != QMessageBox::Yes)
        return nullptr;
    const auto newest = files.back();
    QFile file(newest);
    if (!file.open(QIODevice::ReadOnly))
        return nullptr;
    const auto bytes = file.readAll();
    auto result = JsonFormat().read(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                                    newest.toStdString());
    if (!result.ok())
        return nullptr;
    const auto base = QFileInfo(newest).completeBaseName();
    QFile origin(folder_ + "/" + base + ".origin");
    QString originalName;
    if (origin.open(QIODevice::ReadOnly))
        originalName = QString::fromUtf8(origin.readAll());
    auto document = std::make_unique<Document>(std::move(*result.object), originalName);
    document->undoStack()->resetClean();  // what was recovered is not saved yet
    for (const auto& orphan : files) {
        const auto orphanBase = QFileInfo(orphan).completeBaseName();
        QFile::remove(orphan);
        QFile::remove(folder_ + "/" + orphanBase + ".origin");
        QFile::remove(folder_ + "/" + orphanBase + ".lock");
    }
    return document;
}

}  // namespace somod::editor
