#include "somod/formats/legacyformat.h"

#include "legacyreader.h"
#include "legacywriter.h"

namespace somod {

std::span<const std::string_view> LegacyFormat::extensions() const
{
    static constexpr std::string_view list[] = {".so"};
    return list;
}

ReadResult LegacyFormat::read(std::string_view bytes, const std::string& fileName) const
{
    DiagnosticSink sink(fileName);
    ReadResult result;
    result.object = legacy::read(bytes, sink);
    result.diagnostics = sink.take();
    return result;
}

WriteResult LegacyFormat::write(const SmartObject& object, const std::string& fileName) const
{
    DiagnosticSink sink(fileName);
    legacy::reportLosses(object, sink);
    WriteResult result;
    result.bytes = legacy::write(object, sink);
    if (sink.hasErrors())
        result.bytes.clear();
    result.diagnostics = sink.take();
    return result;
}

std::vector<Diagnostic> LegacyFormat::losses(const SmartObject& object, const std::string& fileName) const
{
    DiagnosticSink sink(fileName);
    legacy::reportLosses(object, sink);
    return sink.take();
}

}  // namespace somod
