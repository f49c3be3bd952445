#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "somod/common/validator.h"
#include "somod/formats/format.h"

namespace somod::fuzz {

// Reads `data` with `format`; whatever it accepts must validate without trouble and write
// back to the same model, or the writer must refuse it with an error.
inline void exercise(const Format& format, const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const auto result = format.read(bytes, "fuzz");
    if (result.ok() == hasErrors(result.diagnostics)) {
        std::fprintf(stderr, "read() and its diagnostics disagree about success\n");
        std::abort();
    }
    if (!result.ok())
        return;
    (void)validate(*result.object, "fuzz");
    const auto written = format.write(*result.object, "fuzz");
    if (!written.ok())
        return;
    const auto back = format.read(written.bytes, "fuzz");
    if (!back.ok() || !(*back.object == *result.object)) {
        std::fprintf(stderr, "written object does not read back the same:\n%s\n", written.bytes.c_str());
        std::abort();
    }
    if (format.write(*back.object, "fuzz").bytes != written.bytes) {
        std::fprintf(stderr, "writing twice gives different bytes\n");
        std::abort();
    }
}

}  // namespace somod::fuzz
