#include "document.h"

#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>
#include <regex>

#include "diagnosticspanel.h"

#include "somod/common/validator.h"
#include "somod/formats/fileio.h"
#include "somod/formats/registry.h"

namespace somod::editor {
namespace {

// The validator reports places as file lines. To know which element each diagnostic is
// about, validation runs on a copy whose locations are stamped: each element gets its own
// line, and an argument's column says which argument it is.
constexpr std::uint32_t argumentColumns = 1000;

class Stamper {
public:
    SourceLocation stamp(const FeatureAddress& address)
    {
        addresses_.push_back(address);
        return {static_cast<std::uint32_t>(addresses_.size()), 1};
    }
    std::vector<FeatureAddress> take() { return std::move(addresses_); }

private:
    std::vector<FeatureAddress> addresses_;
};

template <FeatureKind Kind>
void stampFeatures(SmartObject& object, Stamper& stamper)
{
    auto& list = featureList<Kind>(object);
    for (std::size_t i = 0; i < list.size(); ++i) {
        auto& feature = list[i];
        const auto here = stamper.stamp({false, Kind, static_cast<int>(i), -1, -1});
        feature.location = here;
        if constexpr (Kind == FeatureKind::Part) {
            feature.fileLocation = feature.parentLocation = feature.matrixLocation = here;
        } else if constexpr (Kind == FeatureKind::Action) {
            feature.dataLocation = here;
        } else if constexpr (Kind == FeatureKind::Command) {
            feature.actionLocation = feature.partLocation = feature.incLocation = here;
        } else if constexpr (Kind == FeatureKind::Gesture) {
            feature.handShapeLocation = feature.algorithmLocation = feature.partLocation = here;
        } else if constexpr (Kind == FeatureKind::Behavior) {
            for (std::size_t n = 0; n < feature.plan.size(); ++n) {
                auto& instruction = feature.plan[n];
                instruction.location = stamper.stamp({false, Kind, static_cast<int>(i), static_cast<int>(n), -1});
                for (std::size_t a = 0; a < instruction.args.size(); ++a)
                    instruction.args[a].location = {instruction.location.line,
                                                    static_cast<std::uint32_t>((a + 1) * argumentColumns)};
            }
        } else if constexpr (Kind == FeatureKind::StateMachine) {
            for (auto& state : feature.states)
                state.location = here;
            for (auto& transition : feature.transitions)
                transition.location = here;
        }
    }
}

// Messages that cite another place ("the first is on line 12") cite a stamp: name the
// element instead.
std::string unstamp(const std::string& message, const std::vector<FeatureAddress>& table, const SmartObject& object)
{
    static const std::regex line(R"(\bline (\d+))");
    std::string out;
    auto begin = message.cbegin();
    for (std::sregex_iterator it(message.begin(), message.end(), line), end; it != end; ++it) {
        const auto stamp = std::stoul((*it)[1].str());
        out.append(begin, (*it)[0].first);
        out += stamp >= 1 && stamp <= table.size() ? describe(object, table[stamp - 1]).toStdString() : it->str();
        begin = (*it)[0].second;
    }
    out.append(begin, message.cend());
    return out;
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
    SmartObject stamped = object_;
    Stamper stamper;
    stamped.description.nameLocation = stamped.description.intentLocation = stamper.stamp({true});
    for (auto& text : stamped.description.texts)
        text.location = stamped.description.nameLocation;
    for (const auto kind : allFeatureKinds)
        withKind(kind, [&](auto k) { stampFeatures<decltype(k)::value>(stamped, stamper); });
    ValidationOptions options;
    if (!fileName_.isEmpty())
        options.objectFolder = QFileInfo(fileName_).absolutePath().toStdString();
    diagnostics_ = validate(stamped, QFileInfo(fileName_).fileName().toStdString(), options);
    const auto table = stamper.take();
    addresses_.clear();
    for (auto& diagnostic : diagnostics_) {
        diagnostic.message = unstamp(diagnostic.message, table, object_);
        const auto line = diagnostic.location.line;
        FeatureAddress address = line >= 1 && line <= table.size() ? table[line - 1] : FeatureAddress{true};
        if (address.instruction >= 0 && diagnostic.location.column >= argumentColumns)
            address.argument = static_cast<int>(diagnostic.location.column / argumentColumns) - 1;
        addresses_.push_back(address);
    }
    emit diagnosticsChanged();
}

std::vector<const Diagnostic*> Document::diagnosticsAbout(FeatureKind kind, int index, int instruction) const
{
    std::vector<const Diagnostic*> found;
    for (std::size_t i = 0; i < diagnostics_.size(); ++i) {
        const auto& a = addresses_[i];
        if (!a.description && a.kind == kind && a.index == index && (instruction < 0 || a.instruction == instruction))
            found.push_back(&diagnostics_[i]);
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
