#pragma once

#include "featureeditor.h"

namespace somod::editor {

// The editor of interaction plans (thesis figures 4.9 and 4.10).
FeatureEditor* createBehaviorEditor(Document* document, QWidget* parent);

}  // namespace somod::editor
