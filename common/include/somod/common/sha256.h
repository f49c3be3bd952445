#pragma once

// SHA-256 (FIPS 180-4) of some bytes, as 64 lower-case hex digits: how the trust store knows a
// file it trusted has changed (runtime/truststore.h).

#include <string>
#include <string_view>

namespace somod {

std::string sha256Hex(std::string_view bytes);

}  // namespace somod
