#pragma once

// Comparing the final states of one scenario played by the two actors (SPEC.md section 7).

#include <nlohmann/json.hpp>

#include <regex>
#include <string>

namespace somod::test {

// The state with each "out of reach by N mm" reason's N taken out: a gesture out of reach
// misses by what each body lacks (docs/semantics.md, "UserDoGest when the target is far").
inline nlohmann::json withoutMisses(nlohmann::json state)
{
    static const std::regex miss("out of reach by [0-9]+ mm");
    for (auto& request : state["requests"])
        request["reason"] = std::regex_replace(request["reason"].get<std::string>(), miss, "out of reach by N mm");
    return state;
}

}  // namespace somod::test
