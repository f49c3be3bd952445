#pragma once

// The words the natural-language shell compares (agdialog.h, docs/aglib.md): those of a
// sentence, and those of the names and descriptions in the smart objects.

#include <string>
#include <string_view>
#include <vector>

namespace somod::runtime::agwords {

// Lower case; letters and digits apart ("drawer1" is drawer, 1; "open_book" open, book); plurals
// singular ("drawers" is drawer); ordinals and number words as digits ("first", "1st", "one"
// are 1); everything else between words (punctuation, '_', apostrophes) dropped.
std::vector<std::string> wordsOf(std::string_view text);

// Words that carry nothing to match: articles, prepositions, pronouns, politeness.
bool isFiller(std::string_view word);
bool isNumber(std::string_view word);

// How a word of a sentence matches a word of a name: the same word, or (four letters or more,
// not a number) the start or the end of a word joined of several ("cover" and "book" match
// "bookcover").
enum class Match { None, Joined, Same };
Match match(std::string_view said, std::string_view named);

// Where `name` (its words) first appears in `words`; npos when it does not.
std::size_t find(const std::vector<std::string>& words, const std::vector<std::string>& name);

}  // namespace somod::runtime::agwords
