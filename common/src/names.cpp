#include "somod/common/names.h"

#include <algorithm>
#include <numeric>

namespace somod {

std::string_view nameProblem(std::string_view name)
{
    if (name.empty())
        return "is empty";
    if (name == "END" || name == "ROOT" || name == "-")
        return "is a reserved word of the .so format";
    if (name.front() == '#')
        return "starts with '#', which begins a comment";
    for (const char c : name) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == ' ' || c == '\t')
            return "contains a space";
        if (byte < 0x20 || byte == 0x7f)
            return "contains a control character";
        if (c == ',')
            return "contains a comma, which separates position lists";
        if (c == '#')
            return "contains '#', which begins a comment";
    }
    return {};
}

namespace {

std::size_t editDistance(std::string_view a, std::string_view b, std::size_t limit)
{
    if (a.size() > b.size() + limit || b.size() > a.size() + limit)
        return limit + 1;
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        std::size_t best = row[0];
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
            best = std::min(best, row[j]);
        }
        if (best > limit)
            return limit + 1;
    }
    return row[b.size()];
}

}  // namespace

std::string_view closestName(std::string_view name, const std::vector<std::string_view>& candidates)
{
    const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
    std::string_view best;
    std::size_t bestDistance = limit + 1;
    for (const auto candidate : candidates) {
        const auto distance = editDistance(name, candidate, limit);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = candidate;
        }
    }
    return best;
}

}  // namespace somod
