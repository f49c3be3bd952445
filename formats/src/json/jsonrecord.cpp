#include "jsonrecord.h"

#include <algorithm>

#include "jsontext.h"
#include "somod/common/names.h"
#include "somod/common/numbers.h"

namespace somod::json {

bool ValueReader::isA(NodeId id, NodeKind kind, std::string_view what, std::string_view expected) const
{
    if (node(id).kind == kind)
        return true;
    error(id, std::string(what) + " must be " + std::string(expected) + ", found " + describe(document_, id));
    return false;
}

bool ValueReader::text(NodeId id, std::string& out, std::string_view what) const
{
    if (!isA(id, NodeKind::String, what, "a string"))
        return false;
    out = document_.text(node(id));
    return true;
}

bool ValueReader::number(NodeId id, double& out, std::string_view what) const
{
    if (!isA(id, NodeKind::Number, what, "a number"))
        return false;
    const auto written = document_.text(node(id));
    const auto parsed = parseNumber(written);
    if (!parsed.ok()) {
        // The parser refuses numbers too large for a double; this catches those too small.
        error(id, std::string(what) + " is out of range (" + std::string(written) + ")");
        return false;
    }
    out = parsed.value;
    return true;
}

bool ValueReader::flag(NodeId id, bool& out, std::string_view what) const
{
    if (!isA(id, NodeKind::Boolean, what, "true or false"))
        return false;
    out = node(id).boolean;
    return true;
}

bool ValueReader::numbers(NodeId id, double* out, std::size_t count, std::string_view what,
                          std::string_view shape) const
{
    if (!isA(id, NodeKind::Array, what, shape))
        return false;
    if (node(id).count != count) {
        error(id, std::string(what) + " must be " + std::string(shape) + "; it has " + std::to_string(node(id).count));
        return false;
    }
    bool ok = true;
    std::size_t index = 0;
    for (auto child = node(id).first; child != noNode; child = node(child).next, ++index)
        ok = number(child, out[index], "number " + std::to_string(index + 1) + " of " + std::string(what)) && ok;
    return ok;
}

bool ValueReader::vec3(NodeId id, Vec3& out, std::string_view what) const
{
    Vec3 value{};
    if (!numbers(id, value.data(), 3, what, "3 numbers [x, y, z]"))
        return false;
    out = value;
    return true;
}

bool ValueReader::matrix(NodeId id, Matrix4& out, std::string_view what) const
{
    constexpr std::string_view shape = "4 rows of 4 numbers";
    if (!isA(id, NodeKind::Array, what, shape))
        return false;
    if (node(id).count != 4) {
        error(id, std::string(what) + " must be " + std::string(shape) + "; it has " +
                      std::to_string(node(id).count) + (node(id).count == 1 ? " row" : " rows"));
        return false;
    }
    Matrix4 value;
    bool ok = true;
    std::size_t row = 0;
    for (auto child = node(id).first; child != noNode; child = node(child).next, ++row)
        ok = numbers(child, &value.values[row * 4], 4, "row " + std::to_string(row + 1) + " of " + std::string(what),
                     "4 numbers") &&
             ok;
    if (ok)
        out = value;
    return ok;
}

Record::Record(const ValueReader& values, NodeId object, std::span<const std::string_view> keys)
    : values_(values), object_(object), keys_(keys)
{
}

void Record::identify(std::string_view kind, std::size_t index, std::string_view owner)
{
    const auto name = get("name");
    if (name != noNode && values_.node(name).kind == NodeKind::String)
        what_ = std::string(kind) + " " + quoted(values_.document().text(values_.node(name)));
    else
        what_ = std::string(kind) + " " + std::to_string(index + 1);
    what_ += owner;
}

bool Record::checkKeys(std::span<const std::string_view> keys) const
{
    const auto& document = values_.document();
    bool ok = true;
    for (auto child = values_.node(object_).first; child != noNode; child = document[child].next) {
        const auto key = document.key(document[child]);
        if (std::find(keys.begin(), keys.end(), key) != keys.end())
            continue;
        ok = false;
        const std::vector<std::string_view> candidates(keys.begin(), keys.end());
        const auto close = closestName(key, candidates);
        std::string message = "unknown key " + quoted(key) + " in " + what_ + "; ";
        message += close.empty() ? "expected " + joinWords(keys, "or") : "did you mean " + std::string(close) + "?";
        values_.errorAt(document[child].keyLocation, message);
    }
    return ok;
}

SourceLocation Record::locationOf(std::string_view key) const
{
    const auto id = get(key);
    return id == noNode ? SourceLocation{} : values_.node(id).location;
}

bool Record::require(std::span<const std::string_view> keys) const
{
    std::vector<std::string_view> missing;
    for (const auto key : keys)
        if (!has(key))
            missing.push_back(key);
    if (missing.empty())
        return true;
    values_.error(object_, what_ + " lacks " + joinWords(missing, "and") +
                               (missing.size() == 1 ? ", which is required" : ", which are required"));
    return false;
}

bool Record::text(std::string_view key, std::string& out, SourceLocation* where, bool required) const
{
    const auto id = get(key);
    if (id == noNode)
        return !required;
    if (where)
        *where = values_.node(id).location;
    return values_.text(id, out, field(key));
}

bool Record::number(std::string_view key, double& out, SourceLocation* where, bool required) const
{
    const auto id = get(key);
    if (id == noNode)
        return !required;
    if (where)
        *where = values_.node(id).location;
    return values_.number(id, out, field(key));
}

bool Record::flag(std::string_view key, bool& out) const
{
    const auto id = get(key);
    return id != noNode && values_.flag(id, out, field(key));
}

bool Record::vec3(std::string_view key, Vec3& out, SourceLocation* where, bool required) const
{
    const auto id = get(key);
    if (id == noNode)
        return !required;
    if (where)
        *where = values_.node(id).location;
    return values_.vec3(id, out, field(key));
}

bool Record::matrix(std::string_view key, Matrix4& out, SourceLocation* where, bool required) const
{
    const auto id = get(key);
    if (id == noNode)
        return !required;
    if (where)
        *where = values_.node(id).location;
    return values_.matrix(id, out, field(key));
}

}  // namespace somod::json
