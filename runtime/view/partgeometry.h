#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <string>

#include "rendermesh.h"
#include "somod/common/smartobject.h"

namespace somod::view {

// Where the view gets the meshes of part files: the one place that knows the geometry
// library. A file is loaded once and its mesh shared by every part that names it.
class PartGeometry {
public:
    virtual ~PartGeometry() = default;
    // The meshes of a part's file (relative to the folder of `objectFile`); a placeholder
    // box, marked so, when the file cannot be shown. Never null.
    virtual SharedShape shape(const Part& part, const QString& objectFile) = 0;
    // Why the part shows as a placeholder, or other remarks on its file (empty: none).
    virtual QStringList warnings(const Part& part, const QString& objectFile) = 0;
};

// The geometry library of formats/ when it is built in, else placeholder boxes.
std::unique_ptr<PartGeometry> makePartGeometry();

}  // namespace somod::view
