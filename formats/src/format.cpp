#include "somod/formats/format.h"

namespace somod {

std::vector<Diagnostic> Format::losses(const SmartObject&, const std::string&) const
{
    return {};
}

}  // namespace somod
