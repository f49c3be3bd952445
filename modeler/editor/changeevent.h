#pragma once

#include "somod/common/smartobject.h"

namespace somod::editor {

// What an edit changed, sent by Document::changed so that views update only what they show.
struct ChangeEvent {
    enum class Type {
        Reset,               // anything may have changed (open, rename with references, import)
        FeatureChanged,      // feature `index` of `kind`
        FeatureAdded,        // at `index`
        FeatureRemoved,      // from `index`
        FeatureMoved,        // from `index` to `to`
        DescriptionChanged,  // the object's name, intent or texts
    };
    Type type = Type::Reset;
    FeatureKind kind = FeatureKind::Part;
    int index = -1;
    int to = -1;
};

}  // namespace somod::editor
