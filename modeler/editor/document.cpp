#include "document.h"

#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>
#include <algorithm>
#include <tuple>

#include "edits.h"

#include "somod/common/validator.h"
#include "somod/formats/fileio.h"
#include "somod/formats/registry.h"

namespace somod::editor {
namespace {

// A message that cites another element by its line ("the first is on line 12") names the
// element instead: lines say little in the editor, where nothing needs to have one.
void nameCitedElement(Diagnostic& diagnostic, const SmartObject& object)
{
    auto& citation = diagnostic.citation;
    if (citation.length == 0 || citation.offset + citation.length > diagnostic.message.size())
        return;
    const auto name = describe(object, diagnostic.related).toStdString();
    diagnostic.message.replace(citation.offset, citation.length, name);
    citation.length = name.size();
}

}  // namespace

Document::Document(SmartObject object, QString fileName, QObject* parent)
    : QObject(parent), object_(std::move(object)), fileName_(std::move(fileName))
{
    connect(&undoStack_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    revalidate();
}

void Document::setFileName(const QString& fileName)
{
    if (fileName == fileName_)
        return;
    fileName_ = fileName;
    emit fileNameChanged(fileName_);
}

bool Document::hasErrors() const
{
    return somod::hasErrors(diagnostics_);
}

void Document::notify(const ChangeEvent& event)
{
    emit changed(event);
    // Several edits in one event-loop turn (a macro, a rename) validate once.
    if (!validationPending_) {
        validationPending_ = true;
        QTimer::singleShot(0, this, [this] { revalidate(); });
    }
}

void Document::revalidate()
{
    validationPending_ = false;
    ValidationOptions options;
    if (!fileName_.isEmpty())
        options.objectFolder = QFileInfo(fileName_).absolutePath().toStdString();
    diagnostics_ = validate(object_, QFileInfo(fileName_).fileName().toStdString(), options);
    // In the order of the lists, not of the file: features made here have no line.
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
        const auto key = [](const Subject& s) {
            return std::tuple(s.known(), s.kind, s.index, s.instruction, s.argument);
        };
        return key(a.subject) < key(b.subject);
    });
    for (auto& diagnostic : diagnostics_)
        nameCitedElement(diagnostic, object_);
    emit diagnosticsChanged();
}

std::vector<const Diagnostic*> Document::diagnosticsAbout(FeatureKind kind, int index, int instruction) const
{
    std::vector<const Diagnostic*> found;
    for (const auto& diagnostic : diagnostics_) {
        const auto& a = diagnostic.subject;
        if (a.known() && a.kind == kind && a.index == index && (instruction < 0 || a.instruction == instruction))
            found.push_back(&diagnostic);
    }
    return found;
}

std::unique_ptr<Document> Document::open(const QString& path, std::vector<Diagnostic>& diagnostics)
{
    auto result = readSmartObject(path.toStdString());
    diagnostics = std::move(result.diagnostics);
    if (!result.ok())
        return nullptr;
    return std::make_unique<Document>(std::move(*result.object), QFileInfo(path).absoluteFilePath());
}

std::vector<Diagnostic> Document::losses(const QString& path) const
{
    const Format* format = FormatRegistry::builtin().forPath(path.toStdString());
    if (!format)
        return {};
    return format->losses(object_, QFileInfo(path).fileName().toStdString());
}

bool Document::save(const QString& path, std::vector<Diagnostic>& diagnostics)
{
    const Format* format = FormatRegistry::builtin().forPath(path.toStdString());
    if (!format) {
        diagnostics = {{Severity::Error, path.toStdString(), {},
                        "unknown file type; somod writes " + FormatRegistry::builtin().extensionList()}};
        return false;
    }
    auto written = format->write(object_, QFileInfo(path).fileName().toStdString());
    diagnostics = written.diagnostics;
    if (!written.ok())
        return false;
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(written.bytes.data(), static_cast<qint64>(written.bytes.size())) !=
            static_cast<qint64>(written.bytes.size()) ||
        !file.commit()) {
        diagnostics.push_back({Severity::Error, path.toStdString(), {},
                               "cannot write the file: " + file.errorString().toStdString()});
        return false;
    }
    undoStack_.setClean();
    setFileName(QFileInfo(path).absoluteFilePath());
    return true;
}

}  // namespace somod::editor
