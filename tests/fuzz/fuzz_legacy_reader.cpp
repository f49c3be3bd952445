#include "pipeline.h"
#include "somod/formats/legacyformat.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const somod::LegacyFormat format;
    somod::fuzz::exercise(format, data, size);
    return 0;
}
