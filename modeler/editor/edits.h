#pragma once

#include <QString>
#include <string>

#include "document.h"
#include "undocommands.h"

namespace somod::editor {

// The edits the main window offers on any kind of feature; each is one undo step.

// "Parts", "Part": the name of a kind of feature, translated.
QString kindName(FeatureKind kind, bool plural = false);
// "behavior 'open_1', instruction 4": the element a diagnostic is about, or cites.
QString describe(const SmartObject& object, const Subject& subject);

// A name no feature of `kind` has yet: `base`, else base_2, base_3, ...
std::string uniqueName(const SmartObject& object, FeatureKind kind, const std::string& base);

// Adds a new feature after `index` (or at the end), named so that it is unique, and
// returns where it went. A new command line uses the first action and part.
int addFeature(Document* document, FeatureKind kind, int after = -1);
// A copy after the original; positions and command lines keep the name (another slot,
// another line), the others get a unique one.
int duplicateFeature(Document* document, FeatureKind kind, int index);
void removeFeature(Document* document, FeatureKind kind, int index);
void moveFeature(Document* document, FeatureKind kind, int from, int to);
// Renames a feature; every reference follows (common/references.h).
void renameFeature(Document* document, FeatureKind kind, int index, const std::string& name);

// Replaces feature `index` of `Kind`; edits with the same key merge.
template <FeatureKind Kind>
void changeFeature(Document* document, int index, FeatureType<Kind> value, const QString& text, MergeKey key = 0)
{
    if (featureList<Kind>(document->object())[static_cast<std::size_t>(index)] == value)
        return;
    document->undoStack()->push(new ChangeFeature<Kind>(document, index, std::move(value), text, key));
}

void changeDescription(Document* document, Description value, const QString& text, MergeKey key = 0);

}  // namespace somod::editor
