#include "jsontext.h"

#include <cstdint>
#include <cstdio>

namespace somod::json {

namespace {

void appendUnicodeEscape(std::string& out, unsigned char byte)
{
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(byte));
    out += buffer;
}

}  // namespace

void appendQuoted(std::string& out, std::string_view text)
{
    out += '"';
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        switch (c) {
        case '"': out += "\\\""; continue;
        case '\\': out += "\\\\"; continue;
        case '\b': out += "\\b"; continue;
        case '\f': out += "\\f"; continue;
        case '\n': out += "\\n"; continue;
        case '\r': out += "\\r"; continue;
        case '\t': out += "\\t"; continue;
        default: break;
        }
        if (byte < 0x20 || byte == 0x7F)
            appendUnicodeEscape(out, byte);
        else
            out += c;
    }
    out += '"';
}

std::string hexByte(unsigned char byte)
{
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "0x%02X", static_cast<unsigned>(byte));
    return buffer;
}

std::string quoted(std::string_view text)
{
    constexpr std::size_t maxCodePoints = 60;
    std::string out = "'";
    std::size_t shown = 0;
    for (std::size_t i = 0; i < text.size(); ++shown) {
        if (shown == maxCodePoints) {
            out += "...";
            break;
        }
        const auto byte = static_cast<unsigned char>(text[i]);
        const auto length = utf8SequenceLength(text, i);
        if (length == 0 || byte < 0x20 || byte == 0x7F) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\x%02X", static_cast<unsigned>(byte));
            out += buffer;
            ++i;
            continue;
        }
        out.append(text.substr(i, length));
        i += length;
    }
    out += '\'';
    return out;
}

std::string joinWords(std::span<const std::string_view> words, std::string_view last)
{
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0 && i + 1 == words.size()) {
            out += ' ';
            out += last;
            out += ' ';
        } else if (i > 0) {
            out += ", ";
        }
        out += words[i];
    }
    return out;
}

}  // namespace somod::json
