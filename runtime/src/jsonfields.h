#pragma once

// Typed reads of a positioned JSON document (formats/jsondocument.h) with one plain-word
// diagnostic at the value's line and column for each mistake: the runtime's JSON readers
// (scenarios, the actor's mapping, hand shapes, action descriptions) share it.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "somod/formats/jsondocument.h"

namespace somod::runtime::detail {

class JsonFields {
public:
    JsonFields(const json::Document& document, DiagnosticSink& sink) : d_(document), sink_(sink) {}

    const json::Document& document() const { return d_; }
    json::NodeId root() const { return d_.root; }
    const json::Node& operator[](json::NodeId id) const { return d_[id]; }
    bool isObject(json::NodeId node, std::string_view what);
    bool isArray(json::NodeId node, std::string_view what);
    // Unknown keys are errors that list the known ones.
    void known(json::NodeId object, std::string_view what, std::initializer_list<std::string_view> keys);
    // The member, or noNode with an error.
    json::NodeId require(json::NodeId object, std::string_view key, std::string_view what);
    bool string(json::NodeId node, std::string& out, std::string_view what);
    bool number(json::NodeId node, double& out, std::string_view what);
    bool vector3(json::NodeId node, Eigen::Vector3d& out, std::string_view what);
    // [lower, upper] with lower <= upper.
    bool range(json::NodeId node, double& lower, double& upper, std::string_view what);
    // "format" and "version" must say what the file is.
    bool header(std::string_view format, int version);
    void error(json::NodeId node, std::string message) { sink_.error(d_[node].location, std::move(message)); }
    void errorAtKey(json::NodeId node, std::string message) { sink_.error(d_[node].keyLocation, std::move(message)); }
    DiagnosticSink& sink() { return sink_; }

private:
    const json::Document& d_;
    DiagnosticSink& sink_;
};

// Parses JSON text into `document` (which refers to `bytes`); false with diagnostics in
// `sink` when it is empty, is not JSON or does not hold an object.
bool parseJson(std::string_view bytes, json::Document& document, DiagnosticSink& sink);

}  // namespace somod::runtime::detail
