#include "somod/formats/jsonformat.h"

#include <exception>

#include "jsonreader.h"
#include "jsonwriter.h"

namespace somod {
namespace {

// What went wrong inside the reader or writer itself (memory, a bug): reported, never thrown,
// since a caller must be able to hand any bytes to read().
Diagnostic internalError(const std::string& fileName, std::string_view doing, const char* why)
{
    return {Severity::Error, fileName, {}, "the JSON " + std::string(doing) + " failed: " + why};
}

}  // namespace

std::span<const std::string_view> JsonFormat::extensions() const
{
    static constexpr std::string_view list[] = {".json"};
    return list;
}

ReadResult JsonFormat::read(std::string_view bytes, const std::string& fileName) const
{
    ReadResult result;
    try {
        DiagnosticSink sink(fileName);
        try {
            result.object = json::read(bytes, sink);
        } catch (const std::exception& exception) {
            result.object.reset();
            sink.add(internalError(fileName, "reader", exception.what()));
        }
        if (sink.hasErrors())
            result.object.reset();
        result.diagnostics = sink.take();
    } catch (...) {
        result.object.reset();
        result.diagnostics.clear();
        try {
            result.diagnostics.push_back(internalError(fileName, "reader", "out of memory"));
        } catch (...) {  // nothing more can be said
        }
    }
    return result;
}

WriteResult JsonFormat::write(const SmartObject& object, const std::string& fileName) const
{
    WriteResult result;
    try {
        DiagnosticSink sink(fileName);
        try {
            result.bytes = json::write(object, sink);
        } catch (const std::exception& exception) {
            sink.add(internalError(fileName, "writer", exception.what()));
        }
        if (sink.hasErrors())
            result.bytes.clear();
        result.diagnostics = sink.take();
    } catch (...) {
        result.bytes.clear();
        result.diagnostics.clear();
        try {
            result.diagnostics.push_back(internalError(fileName, "writer", "out of memory"));
        } catch (...) {  // nothing more can be said
        }
    }
    return result;
}

}  // namespace somod
