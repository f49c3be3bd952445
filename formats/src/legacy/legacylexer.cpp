#include "legacylexer.h"

#include "somod/common/utf8.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace somod::legacy {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string hexByte(unsigned char byte)
{
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "0x%02X", byte);
    return buffer;
}

}  // namespace

std::string_view Line::rest(std::size_t first) const
{
    if (first >= tokens.size())
        return {};
    const auto begin = tokens[first].offset;
    const auto& last = tokens.back();
    return text.substr(begin, last.offset + last.text.size() - begin);
}

std::string_view Line::trimmedRight() const
{
    auto view = text;
    while (!view.empty() && isSpace(view.back()))
        view.remove_suffix(1);
    return view;
}

LineCursor::LineCursor(std::string_view input, DiagnosticSink& sink) : input_(input), sink_(sink)
{
    lastLine_ = static_cast<std::uint32_t>(std::count(input.begin(), input.end(), '\n') + 1);
    if (!input.empty() && input.back() == '\n')
        --lastLine_;
    // Editors on Windows may start UTF-8 text with a byte order mark; it carries nothing.
    if (input.starts_with("\xEF\xBB\xBF"))
        position_ = 3;
}

bool LineCursor::readLine(Line& line)
{
    if (position_ >= input_.size() || stopped())
        return false;
    const auto end = std::min(input_.find('\n', position_), input_.size());
    line.text = input_.substr(position_, end - position_);
    line.number = ++lineNumber_;
    position_ = end + 1;
    return true;
}

// Splits `line` into tokens. Returns false, after reporting, when the line is not text.
bool LineCursor::scan(Line& line)
{
    line.tokens.clear();
    line.commentOffset = line.text.size();
    const auto text = line.text;
    std::uint32_t column = 1;
    bool inToken = false;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        const auto byte = static_cast<unsigned char>(c);
        if (isSpace(c)) {
            inToken = false;
            ++i;
            ++column;
            continue;
        }
        if (c == '#' && !inToken) {
            line.commentOffset = i;
            break;
        }
        if (byte < 0x20 || byte == 0x7F) {
            sink_.error({line.number, column},
                        "unexpected control character " + hexByte(byte) + "; a .so file is text");
            return false;
        }
        const auto length = utf8SequenceLength(text, i);
        if (length == 0) {
            sink_.error({line.number, column}, "invalid UTF-8 (byte " + hexByte(byte) + ")");
            return false;
        }
        if (!inToken) {
            line.tokens.push_back({text.substr(i, 0), column, i});
            inToken = true;
        }
        auto& token = line.tokens.back();
        token.text = text.substr(token.offset, i + length - token.offset);
        i += length;
        ++column;
    }
    // A comment may hold any text, but it must still be text.
    for (std::size_t i = line.commentOffset; i < text.size(); ++column) {
        const auto byte = static_cast<unsigned char>(text[i]);
        const bool control = (byte < 0x20 && byte != '\t' && byte != '\r') || byte == 0x7F;
        const auto length = control ? 0 : utf8SequenceLength(text, i);
        if (length == 0) {
            sink_.error({line.number, column}, "comment holds bytes that are not text (" + hexByte(byte) + ")");
            return false;
        }
        i += length;
    }
    return true;
}

const Line* LineCursor::peek()
{
    while (!hasCurrent_) {
        if (!readLine(current_))
            return nullptr;
        if (scan(current_) && !current_.empty())
            hasCurrent_ = true;
    }
    return &current_;
}

const Line* LineCursor::next()
{
    if (!peek())
        return nullptr;
    std::swap(current_, taken_);
    hasCurrent_ = false;
    return &taken_;
}

bool LineCursor::onlyCommentsAfterPeeked() const
{
    for (std::size_t i = position_; i < input_.size(); ++i) {
        const char c = input_[i];
        if (isSpace(c) || c == '\n')
            continue;
        if (c != '#')
            return false;
        i = std::min(input_.find('\n', i), input_.size());
    }
    return true;
}

bool LineCursor::rawUntilEnd(std::vector<Line>& lines)
{
    lines.clear();
    if (hasCurrent_) {
        if (current_.is(0, "END"))
            return true;
        lines.push_back(current_);
        hasCurrent_ = false;
    }
    Line line;
    while (readLine(line)) {
        if (!scan(line))
            continue;
        if (line.is(0, "END")) {
            current_ = line;
            hasCurrent_ = true;
            return true;
        }
        lines.push_back(line);
    }
    return false;
}

}  // namespace somod::legacy
