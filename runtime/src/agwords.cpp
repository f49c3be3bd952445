// The words of sentences and names for the natural-language shell (agwords.h).
#include "agwords.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace somod::runtime::agwords {

namespace {

bool isLetter(char c)
{
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || static_cast<unsigned char>(c) >= 0x80;
}

bool isDigit(char c)
{
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// "first" and "one" as "1", up to ten.
std::string asNumber(const std::string& word)
{
    static const std::array<std::pair<std::string_view, std::string_view>, 20> numbers = {{
        {"one", "1"},   {"two", "2"},   {"three", "3"}, {"four", "4"},  {"five", "5"},  {"six", "6"},
        {"seven", "7"}, {"eight", "8"}, {"nine", "9"},  {"ten", "10"},  {"first", "1"}, {"second", "2"},
        {"third", "3"}, {"fourth", "4"}, {"fifth", "5"}, {"sixth", "6"}, {"seventh", "7"}, {"eighth", "8"},
        {"ninth", "9"}, {"tenth", "10"},
    }};
    for (const auto& [name, digits] : numbers)
        if (word == name)
            return std::string(digits);
    return word;
}

// "drawers" as drawer; not "glass", "bus", "this".
std::string singular(std::string word)
{
    if (word.size() > 3 && word.back() == 's' && !word.ends_with("ss") && !word.ends_with("us") &&
        !word.ends_with("is"))
        word.pop_back();
    return word;
}

}  // namespace

std::vector<std::string> wordsOf(std::string_view text)
{
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < text.size()) {
        const bool digits = isDigit(text[i]);
        if (!digits && !isLetter(text[i])) {
            ++i;
            continue;
        }
        std::string word;
        for (; i < text.size() && (digits ? isDigit(text[i]) : isLetter(text[i])); ++i)
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
        if (digits) {
            word.erase(0, std::min(word.find_first_not_of('0'), word.size() - 1));
        } else if (!words.empty() && isNumber(words.back()) &&
                   (word == "st" || word == "nd" || word == "rd" || word == "th")) {
            continue;  // 1st, 2nd
        } else {
            word = singular(asNumber(word));
        }
        words.push_back(std::move(word));
    }
    return words;
}

bool isFiller(std::string_view word)
{
    static constexpr std::array<std::string_view, 32> fillers = {
        "a",   "an",  "the",   "please", "kindly", "to",   "at",    "of",   "on",  "onto", "in",
        "into", "it", "its",   "this",   "that",   "s",    "my",    "your", "his", "her",  "their",
        "and", "then", "now",  "me",     "for",    "you",  "can",   "could", "would", "will",
    };
    return std::find(fillers.begin(), fillers.end(), word) != fillers.end();
}

bool isNumber(std::string_view word)
{
    return !word.empty() && std::all_of(word.begin(), word.end(), isDigit);
}

Match match(std::string_view said, std::string_view named)
{
    if (said == named)
        return Match::Same;
    if (said.size() >= 4 && named.size() > said.size() && !isNumber(said) &&
        (named.starts_with(said) || named.ends_with(said)))
        return Match::Joined;
    return Match::None;
}

std::size_t find(const std::vector<std::string>& words, const std::vector<std::string>& name)
{
    if (name.empty() || name.size() > words.size())
        return std::string::npos;
    for (std::size_t at = 0; at + name.size() <= words.size(); ++at)
        if (std::equal(name.begin(), name.end(), words.begin() + static_cast<std::ptrdiff_t>(at)))
            return at;
    return std::string::npos;
}

}  // namespace somod::runtime::agwords
