#include "edits.h"

#include <QCoreApplication>
#include <algorithm>

#include "somod/common/references.h"

namespace somod::editor {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("somod::editor::Edits", text);
}

template <FeatureKind Kind>
FeatureType<Kind> newFeature(const SmartObject& object, const std::string& name)
{
    FeatureType<Kind> feature{};
    feature.name = name;
    if constexpr (Kind == FeatureKind::Command) {
        if (!object.actions.empty())
            feature.action = object.actions.front().name;
        if (!object.parts.empty())
            feature.part = object.parts.front().name;
    } else if constexpr (Kind == FeatureKind::Gesture) {
        feature.handShape = "Grasp";
        feature.algorithm = "ActionDefault";
    } else if constexpr (Kind == FeatureKind::Part) {
        feature.file = name + ".iv";
    }
    return feature;
}

// The name a new feature of `kind` starts from: the kind's name as a token ("state_machine").
std::string baseName(FeatureKind kind)
{
    std::string name(toString(kind));
    std::replace(name.begin(), name.end(), ' ', '_');
    return name;
}

}  // namespace

QString kindName(FeatureKind kind, bool plural)
{
    switch (kind) {
    case FeatureKind::Part: return plural ? tr("Parts") : tr("Part");
    case FeatureKind::Action: return plural ? tr("Actions") : tr("Action");
    case FeatureKind::Command: return plural ? tr("Commands") : tr("Command");
    case FeatureKind::Position: return plural ? tr("Positions") : tr("Position");
    case FeatureKind::Gesture: return plural ? tr("Gestures") : tr("Gesture");
    case FeatureKind::Variable: return plural ? tr("Variables") : tr("Variable");
    case FeatureKind::Behavior: return plural ? tr("Behaviors") : tr("Behavior");
    case FeatureKind::StateMachine: return plural ? tr("State machines") : tr("State machine");
    }
    return {};
}

QString describe(const SmartObject& object, const Subject& subject)
{
    if (!subject.known())
        return tr("the object");
    const auto index = static_cast<std::size_t>(subject.index);
    if (index >= featureCount(object, subject.kind))
        return kindName(subject.kind).toLower();
    QString text = QString("%1 '%2'").arg(kindName(subject.kind).toLower(),
                                          QString::fromStdString(featureName(object, subject.kind, index)));
    if (subject.instruction >= 0)
        text += tr(", instruction %1").arg(subject.instruction + 1);
    return text;
}

std::string uniqueName(const SmartObject& object, FeatureKind kind, const std::string& base)
{
    const auto taken = [&](const std::string& name) {
        for (std::size_t i = 0; i < featureCount(object, kind); ++i)
            if (featureName(object, kind, i) == name)
                return true;
        return false;
    };
    if (!taken(base))
        return base;
    for (int n = 2;; ++n)
        if (const auto name = base + "_" + std::to_string(n); !taken(name))
            return name;
}

int addFeature(Document* document, FeatureKind kind, int after)
{
    return withKind(kind, [&](auto k) {
        constexpr FeatureKind K = decltype(k)::value;
        const auto& list = featureList<K>(document->object());
        const int index = after < 0 ? static_cast<int>(list.size()) : after + 1;
        auto feature = newFeature<K>(document->object(), uniqueName(document->object(), K, baseName(K)));
        document->undoStack()->push(
            new InsertFeature<K>(document, index, std::move(feature), tr("Add %1").arg(kindName(K).toLower())));
        return index;
    });
}

int duplicateFeature(Document* document, FeatureKind kind, int index)
{
    return withKind(kind, [&](auto k) {
        constexpr FeatureKind K = decltype(k)::value;
        auto copy = featureList<K>(document->object())[static_cast<std::size_t>(index)];
        if (K != FeatureKind::Position && K != FeatureKind::Command)
            copy.name = uniqueName(document->object(), K, copy.name + "_copy");
        document->undoStack()->push(
            new InsertFeature<K>(document, index + 1, std::move(copy), tr("Duplicate %1").arg(kindName(K).toLower())));
        return index + 1;
    });
}

void removeFeature(Document* document, FeatureKind kind, int index)
{
    withKind(kind, [&](auto k) {
        constexpr FeatureKind K = decltype(k)::value;
        document->undoStack()->push(new RemoveFeature<K>(document, index, tr("Delete %1").arg(kindName(K).toLower())));
    });
}

void moveFeature(Document* document, FeatureKind kind, int from, int to)
{
    if (from == to)
        return;
    withKind(kind, [&](auto k) {
        constexpr FeatureKind K = decltype(k)::value;
        document->undoStack()->push(new MoveFeature<K>(document, from, to, tr("Move %1").arg(kindName(K).toLower())));
    });
}

void renameFeature(Document* document, FeatureKind kind, int index, const std::string& name)
{
    if (featureName(document->object(), kind, static_cast<std::size_t>(index)) == name)
        return;
    SmartObject renamed = document->object();
    somod::renameFeature(renamed, kind, static_cast<std::size_t>(index), name);
    document->undoStack()->push(new ReplaceObject(
        document, std::move(renamed), tr("Rename %1 to %2").arg(kindName(kind).toLower(), QString::fromStdString(name))));
}

void changeDescription(Document* document, Description value, const QString& text, MergeKey key)
{
    if (document->object().description == value)
        return;
    document->undoStack()->push(new ChangeDescription(document, std::move(value), text, key));
}

}  // namespace somod::editor
