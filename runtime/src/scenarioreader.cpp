#include <algorithm>
#include <cmath>

#include "somod/common/numbers.h"
#include "somod/formats/fileio.h"
#include "somod/formats/jsondocument.h"
#include "somod/runtime/scenario.h"
#include "jsonfields.h"

namespace somod::runtime {
namespace {

using json::Document;
using json::NodeId;
using json::NodeKind;
using json::noNode;

// Reads the members of a scenario's objects with plain-word errors at their place.
class ScenarioReader {
public:
    ScenarioReader(const Document& document, DiagnosticSink& sink) : d_(document), sink_(sink), f_(document, sink) {}

    std::optional<Scenario> read(const std::filesystem::path& file);

private:
    void known(NodeId object, std::string_view what, std::initializer_list<std::string_view> keys);
    NodeId require(NodeId object, std::string_view key, std::string_view what);
    bool string(NodeId node, std::string& out, std::string_view what);
    bool number(NodeId node, double& out, std::string_view what);
    bool integer(NodeId node, std::int64_t& out, std::string_view what, std::int64_t minimum);
    bool vector(NodeId node, Vector& out, std::string_view what);
    bool boolean(NodeId node, bool& out, std::string_view what);
    void error(NodeId node, std::string message) { sink_.error(d_[node].location, std::move(message)); }

    const Document& d_;
    DiagnosticSink& sink_;
    detail::JsonFields f_;
};

void ScenarioReader::known(NodeId object, std::string_view what, std::initializer_list<std::string_view> keys)
{
    f_.known(object, what, keys);
}

NodeId ScenarioReader::require(NodeId object, std::string_view key, std::string_view what)
{
    return f_.require(object, key, what);
}

bool ScenarioReader::string(NodeId node, std::string& out, std::string_view what) { return f_.string(node, out, what); }

bool ScenarioReader::number(NodeId node, double& out, std::string_view what) { return f_.number(node, out, what); }

bool ScenarioReader::integer(NodeId node, std::int64_t& out, std::string_view what, std::int64_t minimum)
{
    double value = 0;
    if (!number(node, value, what))
        return false;
    if (value != std::floor(value) || value < static_cast<double>(minimum) || value > 1e12) {
        error(node, std::string(what) + " must be a whole number from " + std::to_string(minimum) + ", found " +
                        formatShortestNumber(value));
        return false;
    }
    out = static_cast<std::int64_t>(value);
    return true;
}

bool ScenarioReader::vector(NodeId node, Vector& out, std::string_view what)
{
    if (d_[node].kind != NodeKind::Array || d_[node].count != 3) {
        error(node, std::string(what) + " must be [x, y, z] in millimetres, found " + json::describe(d_, node));
        return false;
    }
    for (int i = 0; i < 3; ++i)
        if (!number(d_.element(node, static_cast<std::size_t>(i)), out[i], what))
            return false;
    return true;
}

bool ScenarioReader::boolean(NodeId node, bool& out, std::string_view what)
{
    if (d_[node].kind != NodeKind::Boolean) {
        error(node, std::string(what) + " must be true or false, found " + json::describe(d_, node));
        return false;
    }
    out = d_[node].boolean;
    return true;
}

std::optional<Scenario> ScenarioReader::read(const std::filesystem::path& file)
{
    const auto root = d_.root;
    if (d_[root].kind != NodeKind::Object) {
        error(root, "a scenario is a JSON object, found " + json::describe(d_, root));
        return std::nullopt;
    }
    Scenario s;
    s.file = file;
    known(root, "the scenario", {"frames", "fps", "trust_python", "objects", "actors", "requests"});
    if (const auto n = d_.member(root, "frames"); n != noNode)
        integer(n, s.frames, "\"frames\"", 1);
    if (const auto n = d_.member(root, "fps"); n != noNode && number(n, s.framesPerSecond, "\"fps\"") &&
                                               !(s.framesPerSecond > 0 && s.framesPerSecond <= 1000))
        error(n, "\"fps\" must be above 0 and at most 1000");
    if (const auto n = d_.member(root, "trust_python"); n != noNode)
        boolean(n, s.trustPython, "\"trust_python\"");

    const auto list = [&](std::string_view key) {
        const auto n = d_.member(root, key);
        if (n != noNode && d_[n].kind != NodeKind::Array) {
            error(n, "\"" + std::string(key) + "\" must be a list, found " + json::describe(d_, n));
            return noNode;
        }
        return n;
    };
    const auto named = [&](auto& items, std::string_view name, NodeId node) {
        for (const auto& item : items)
            if (item.name == name) {
                error(node, "the name '" + std::string(name) + "' is used twice (first on line " +
                                std::to_string(item.location.line) + ")");
                return false;
            }
        return true;
    };
    if (const auto objects = list("objects"); objects != noNode)
        for (auto o = d_[objects].first; o != noNode; o = d_[o].next) {
            if (d_[o].kind != NodeKind::Object) {
                error(o, "an object is {\"name\", \"file\", \"position\", \"yaw\"}, found " + json::describe(d_, o));
                continue;
            }
            known(o, "an object", {"name", "file", "position", "yaw"});
            Scenario::Object object;
            object.location = d_[o].location;
            std::string objectFile;
            const auto n = require(o, "name", "an object");
            const auto f = require(o, "file", "an object");
            if (n == noNode || f == noNode || !string(n, object.name, "an object's name") ||
                !string(f, objectFile, "\"file\""))
                continue;
            object.file = objectFile;
            if (const auto p = d_.member(o, "position"); p != noNode)
                vector(p, object.position, "\"position\"");
            if (const auto y = d_.member(o, "yaw"); y != noNode)
                number(y, object.yaw, "\"yaw\"");
            if (named(s.objects, object.name, n))
                s.objects.push_back(std::move(object));
        }
    if (const auto actors = list("actors"); actors != noNode)
        for (auto a = d_[actors].first; a != noNode; a = d_[a].next) {
            if (d_[a].kind != NodeKind::Object) {
                error(a, "an actor is {\"name\", \"position\", \"yaw\"}, found " + json::describe(d_, a));
                continue;
            }
            known(a, "an actor", {"name", "position", "yaw", "speed"});
            Scenario::Actor actor;
            actor.location = d_[a].location;
            const auto n = require(a, "name", "an actor");
            if (n == noNode || !string(n, actor.name, "an actor's name"))
                continue;
            if (const auto p = d_.member(a, "position"); p != noNode)
                vector(p, actor.position, "\"position\"");
            if (const auto y = d_.member(a, "yaw"); y != noNode)
                number(y, actor.yaw, "\"yaw\"");
            if (const auto v = d_.member(a, "speed"); v != noNode && number(v, actor.speed, "\"speed\"") &&
                                                      !(actor.speed > 0))
                error(v, "\"speed\" must be above 0 (millimetres per second)");
            if (named(s.actors, actor.name, n))
                s.actors.push_back(std::move(actor));
        }
    const auto find = [&](const auto& items, NodeId node, std::string_view what) -> std::optional<std::size_t> {
        std::string name;
        if (!string(node, name, what))
            return std::nullopt;
        std::string names;
        for (std::size_t i = 0; i < items.size(); ++i) {
            if (items[i].name == name)
                return i;
            names += (names.empty() ? "" : ", ") + items[i].name;
        }
        error(node, "the scenario has no " + std::string(what) + " '" + name + "' (" +
                        (names.empty() ? "it has none" : "it has " + names) + ")");
        return std::nullopt;
    };
    if (const auto requests = list("requests"); requests != noNode) {
        std::size_t index = 0;
        for (auto r = d_[requests].first; r != noNode; r = d_[r].next, ++index) {
            if (d_[r].kind != NodeKind::Object) {
                error(r, "a request is {\"frame\", \"actor\", \"object\", \"interaction\"} or {\"frame\", \"actor\", "
                         "\"walk\"}, found " + json::describe(d_, r));
                continue;
            }
            known(r, "a request", {"frame", "actor", "object", "interaction", "walk", "after"});
            Scenario::Request request;
            request.location = d_[r].location;
            if (const auto f = d_.member(r, "frame"); f != noNode)
                integer(f, request.frame, "\"frame\"", 0);
            if (const auto a = d_.member(r, "actor"); a != noNode && d_[a].kind != NodeKind::Null)
                request.actor = find(s.actors, a, "actor");
            if (const auto after = d_.member(r, "after"); after != noNode) {
                std::int64_t other = 0;
                if (integer(after, other, "\"after\"", 0)) {
                    if (static_cast<std::size_t>(other) >= index)
                        error(after, "\"after\" names request " + std::to_string(other) +
                                         (index == 0 ? "; the first request cannot wait for another"
                                                     : "; a request can only wait for an earlier one (0 to " +
                                                           std::to_string(index - 1) + ")"));
                    else
                        request.after = static_cast<std::size_t>(other);
                }
            }
            const auto walk = d_.member(r, "walk");
            if (walk != noNode) {
                Vector target;
                if (d_.member(r, "actor") == noNode)
                    error(r, "a walk needs an \"actor\"");
                else if (d_.member(r, "object") != noNode || d_.member(r, "interaction") != noNode)
                    error(walk, "a request is either a walk or an interaction, not both");
                else if (vector(walk, target, "\"walk\""))
                    request.walk = target;
            } else {
                const auto o = require(r, "object", "a request");
                const auto i = require(r, "interaction", "a request");
                if (o != noNode)
                    request.object = find(s.objects, o, "object");
                if (i != noNode && string(i, request.interaction, "\"interaction\""))
                    request.interactionLocation = d_[i].location;
            }
            s.requests.push_back(std::move(request));
        }
    }
    if (sink_.hasErrors())
        return std::nullopt;
    return s;
}

}  // namespace

std::optional<Scenario> readScenario(const std::filesystem::path& file, DiagnosticSink& sink)
{
    std::string bytes;
    std::string error;
    if (!readFile(file, bytes, error)) {
        sink.error({}, error);
        return std::nullopt;
    }
    if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) {
        sink.error({1, 1}, "the file is empty; a scenario is a JSON object with \"objects\", \"actors\" and "
                           "\"requests\"");
        return std::nullopt;
    }
    Document document;
    if (!json::parse(bytes, document, sink))
        return std::nullopt;
    return ScenarioReader(document, sink).read(file);
}

}  // namespace somod::runtime
