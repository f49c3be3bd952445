// The actor's data readers (mapping.h, hand.h, resources.h) on any bytes: they never crash,
// a refused file says why, and a mapping they accept builds a body from the real walk or is
// refused with a reason (bvhskeleton.h), never a broken skeleton.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "somod/runtime/actor/bvhskeleton.h"
#include "somod/runtime/actor/resources.h"

namespace {

const somod::bvh::Clip& walk()
{
    static const auto clip = somod::bvh::read(SOMOD_SOURCE_DIR "/resources/actors/walkfwd.bvh").clip;
    if (!clip)
        std::abort();
    return *clip;
}

template <typename Parse>
void check(Parse parse, std::string_view bytes)
{
    somod::DiagnosticSink sink("fuzz.json");
    const auto read = parse(bytes, "fuzz.json", sink);
    if (!read && !sink.hasErrors())
        std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace somod::runtime::actor;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    check(parseHandShape, bytes);
    check(parseActionAlgorithm, bytes);
    somod::DiagnosticSink sink("fuzz.json");
    const auto mapping = parseMapping(bytes, "fuzz.json", sink);
    if (!mapping) {
        if (!sink.hasErrors())
            std::abort();
        return 0;
    }
    const auto body = buildBody(walk(), *mapping, sink);
    if (!body) {
        if (!sink.hasErrors())
            std::abort();
        return 0;
    }
    if (body->skeleton.jointCount() < static_cast<int>(walk().joints.size()) || !(body->scale > 0))
        std::abort();
    return 0;
}
