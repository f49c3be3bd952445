#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "somod/common/diagnostic.h"

namespace somod::legacy {

// A word of a line: what lies between spaces or tabs, before any comment.
struct Token {
    std::string_view text;
    std::uint32_t column = 0;  // 1-based, in code points
    std::size_t offset = 0;    // byte offset in the line
};

// One line with its tokens. `text` is the whole line without its end-of-line characters.
struct Line {
    std::uint32_t number = 0;
    std::string_view text;
    std::vector<Token> tokens;
    std::size_t commentOffset = 0;  // where a comment starts, or text.size()

    bool empty() const { return tokens.empty(); }
    SourceLocation at(std::size_t token) const { return {number, tokens[token].column}; }
    SourceLocation start() const { return tokens.empty() ? SourceLocation{number, 1} : at(0); }
    bool is(std::size_t token, std::string_view word) const { return token < tokens.size() && tokens[token].text == word; }
    // The text from token `first` to the comment, without surrounding spaces.
    std::string_view rest(std::size_t first) const;
    // The line without its trailing spaces.
    std::string_view trimmedRight() const;
};

// Walks the lines of a file. Lines with no tokens (blank or only a comment) are skipped by
// next(), and lines with bytes that are not text (control characters, invalid UTF-8) are
// reported and skipped. peek() looks at the next line with tokens without taking it.
class LineCursor {
public:
    LineCursor(std::string_view input, DiagnosticSink& sink);

    // The next line with tokens, left in place.
    const Line* peek();
    // Takes the next line with tokens. It stays valid until the next call of next(), while
    // peek() and skip() look at and drop the lines after it.
    const Line* next();
    // Drops the line peek() returned.
    void skip() { hasCurrent_ = false; }
    // True when nothing but blank lines and comments follows the line peek() returned.
    bool onlyCommentsAfterPeeked() const;
    // The raw lines from the current position up to (not including) the next line whose first
    // token is END, which is left to be read. For verbatim text sections. Returns false when
    // the input ends first.
    bool rawUntilEnd(std::vector<Line>& lines);
    // The number of the last line of the input (for errors at the end of the file).
    std::uint32_t lastLineNumber() const { return lastLine_; }
    bool stopped() const { return sink_.full(); }

private:
    bool readLine(Line& line);
    bool scan(Line& line);

    std::string_view input_;
    std::size_t position_ = 0;
    std::uint32_t lineNumber_ = 0;
    std::uint32_t lastLine_ = 0;
    DiagnosticSink& sink_;
    Line current_;
    Line taken_;
    bool hasCurrent_ = false;
};

}  // namespace somod::legacy
