#include "somod/common/numbers.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace somod {
namespace {

// Accepts [+-]digits[.digits][(e|E)[+-]digits] with at least one digit before the exponent.
bool hasNumberSyntax(std::string_view text)
{
    std::size_t i = 0;
    const auto digits = [&] {
        const auto start = i;
        while (i < text.size() && text[i] >= '0' && text[i] <= '9')
            ++i;
        return i - start;
    };
    if (i < text.size() && (text[i] == '+' || text[i] == '-'))
        ++i;
    auto mantissa = digits();
    if (i < text.size() && text[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0)
        return false;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < text.size() && (text[i] == '+' || text[i] == '-'))
            ++i;
        if (digits() == 0)
            return false;
    }
    return i == text.size();
}

bool readsBackAs(const char* text, std::size_t size, double value)
{
    double back = 0;
    const auto result = std::from_chars(text, text + size, back);
    return result.ec == std::errc{} && back == value && std::signbit(back) == std::signbit(value);
}

}  // namespace

ParsedNumber parseNumber(std::string_view text)
{
    if (!hasNumberSyntax(text))
        return {0, NumberProblem::NotANumber};
    if (text.front() == '+')
        text.remove_prefix(1);
    double value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec == std::errc::result_out_of_range || !std::isfinite(value))
        return {0, NumberProblem::OutOfRange};
    if (result.ec != std::errc{} || result.ptr != text.data() + text.size())
        return {0, NumberProblem::NotANumber};
    return {value, NumberProblem::None};
}

std::string formatLegacyNumber(double value)
{
    std::array<char, 64> buffer{};
    if (std::fabs(value) < 1e15) {
        for (const int decimals : {2, 6}) {
            const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                           std::chars_format::fixed, decimals).ptr;
            const auto size = static_cast<std::size_t>(end - buffer.data());
            if (readsBackAs(buffer.data(), size, value))
                return std::string(buffer.data(), size);
        }
    }
    return formatShortestNumber(value);
}

std::string formatShortestNumber(double value)
{
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

bool valuesEqual(double a, double b)
{
    return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

std::optional<long long> integerValue(double value)
{
    if (!std::isfinite(value) || std::fabs(value) > 1e15 || std::nearbyint(value) != value)
        return std::nullopt;
    return static_cast<long long>(value);
}

}  // namespace somod
