#include "jsonfields.h"

#include <algorithm>

#include "somod/common/numbers.h"

namespace somod::runtime::detail {

using json::NodeId;
using json::NodeKind;
using json::noNode;

bool JsonFields::isObject(NodeId node, std::string_view what)
{
    if (d_[node].kind == NodeKind::Object)
        return true;
    error(node, std::string(what) + " must be an object, found " + json::describe(d_, node));
    return false;
}

bool JsonFields::isArray(NodeId node, std::string_view what)
{
    if (d_[node].kind == NodeKind::Array)
        return true;
    error(node, std::string(what) + " must be a list, found " + json::describe(d_, node));
    return false;
}

void JsonFields::known(NodeId object, std::string_view what, std::initializer_list<std::string_view> keys)
{
    for (auto child = d_[object].first; child != noNode; child = d_[child].next) {
        const auto key = d_.key(d_[child]);
        if (std::find(keys.begin(), keys.end(), key) != keys.end())
            continue;
        std::string list;
        for (const auto k : keys)
            list += (list.empty() ? "" : ", ") + std::string(k);
        errorAtKey(child, "unknown key '" + std::string(key) + "' in " + std::string(what) + "; expected " + list);
    }
}

NodeId JsonFields::require(NodeId object, std::string_view key, std::string_view what)
{
    const auto node = d_.member(object, key);
    if (node == noNode)
        error(object, std::string(what) + " needs \"" + std::string(key) + "\"");
    return node;
}

bool JsonFields::string(NodeId node, std::string& out, std::string_view what)
{
    if (d_[node].kind != NodeKind::String || d_.text(d_[node]).empty()) {
        error(node, std::string(what) + " must be a non-empty string, found " + json::describe(d_, node));
        return false;
    }
    out = d_.text(d_[node]);
    return true;
}

bool JsonFields::number(NodeId node, double& out, std::string_view what)
{
    const auto parsed = d_[node].kind == NodeKind::Number ? parseNumber(d_.text(d_[node])) : ParsedNumber{};
    if (!parsed.ok()) {
        error(node, std::string(what) + " must be a finite number, found " + json::describe(d_, node));
        return false;
    }
    out = parsed.value;
    return true;
}

bool JsonFields::vector3(NodeId node, Eigen::Vector3d& out, std::string_view what)
{
    if (d_[node].kind != NodeKind::Array || d_[node].count != 3) {
        error(node, std::string(what) + " must be [x, y, z], found " + json::describe(d_, node));
        return false;
    }
    for (int i = 0; i < 3; ++i)
        if (!number(d_.element(node, static_cast<std::size_t>(i)), out[i], what))
            return false;
    return true;
}

bool JsonFields::range(NodeId node, double& lower, double& upper, std::string_view what)
{
    if (d_[node].kind != NodeKind::Array || d_[node].count != 2) {
        error(node, std::string(what) + " must be [lower, upper] in radians, found " + json::describe(d_, node));
        return false;
    }
    if (!number(d_.element(node, 0), lower, what) || !number(d_.element(node, 1), upper, what))
        return false;
    if (lower > upper) {
        error(node, std::string(what) + " has its lower limit above its upper one");
        return false;
    }
    return true;
}

bool JsonFields::header(std::string_view format, int version)
{
    const auto f = require(d_.root, "format", "the file");
    std::string text;
    if (f == noNode || !string(f, text, "\"format\""))
        return false;
    if (text != format) {
        error(f, "this is not a " + std::string(format) + " file (\"format\" is \"" + text + "\")");
        return false;
    }
    const auto v = require(d_.root, "version", "the file");
    double value = 0;
    if (v == noNode || !number(v, value, "\"version\""))
        return false;
    if (value != version) {
        error(v, "version " + formatShortestNumber(value) + " of " + std::string(format) + " is not known; this reader " +
                     "reads version " + std::to_string(version));
        return false;
    }
    return true;
}

bool parseJson(std::string_view bytes, json::Document& document, DiagnosticSink& sink)
{
    if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) {
        sink.error({1, 1}, "the file is empty");
        return false;
    }
    if (!json::parse(bytes, document, sink))
        return false;
    if (document[document.root].kind != json::NodeKind::Object) {
        sink.error(document[document.root].location,
                   "the file must hold a JSON object, found " + json::describe(document, document.root));
        return false;
    }
    return true;
}

}  // namespace somod::runtime::detail
