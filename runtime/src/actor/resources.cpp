#include "somod/runtime/actor/resources.h"

#include <algorithm>

#include "../jsonfields.h"
#include "somod/formats/fileio.h"

namespace somod::runtime::actor {
namespace {

// The *.json files of a folder, by name.
std::vector<std::filesystem::path> jsonFiles(const std::filesystem::path& folder)
{
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
        if (it->path().extension() == ".json" && it->is_regular_file())
            files.push_back(it->path());
    std::sort(files.begin(), files.end());
    return files;
}

template <typename Item, typename Read>
void scan(const std::filesystem::path& folder, std::vector<Item>& out, std::vector<Diagnostic>& diagnostics, Read read)
{
    if (!std::filesystem::is_directory(folder)) {
        diagnostics.push_back({Severity::Error, folder.string(), {}, "the resources folder has no " +
                                                                      folder.filename().string() + "/ folder"});
        return;
    }
    for (const auto& file : jsonFiles(folder)) {
        DiagnosticSink sink(file.string());
        auto item = read(file, sink);
        if (item) {
            const auto twin = std::find_if(out.begin(), out.end(), [&](const Item& i) { return i.name == item->name; });
            if (twin != out.end())
                sink.error({1, 1}, "'" + item->name + "' is already defined by " + twin->file.filename().string() +
                                       "; this file is left out");
            else
                out.push_back(std::move(*item));
        }
        auto taken = sink.take();
        diagnostics.insert(diagnostics.end(), taken.begin(), taken.end());
    }
    std::sort(out.begin(), out.end(), [](const Item& a, const Item& b) { return a.name < b.name; });
}

}  // namespace

std::optional<ActionAlgorithm> readActionAlgorithm(const std::filesystem::path& file, DiagnosticSink& sink)
{
    std::string bytes, error;
    if (!readFile(file, bytes, error)) {
        sink.error({}, error);
        return std::nullopt;
    }
    return parseActionAlgorithm(bytes, file, sink);
}

std::optional<ActionAlgorithm> parseActionAlgorithm(std::string_view bytes, const std::filesystem::path& file, DiagnosticSink& sink)
{
    json::Document document;
    if (!runtime::detail::parseJson(bytes, document, sink))
        return std::nullopt;
    runtime::detail::JsonFields f(document, sink);
    const auto root = f.root();
    f.known(root, "an action algorithm", {"format", "version", "name", "description", "parameters"});
    if (!f.header("somod-action-algorithm", 1))
        return std::nullopt;
    ActionAlgorithm action;
    action.file = file;
    if (const auto n = f.require(root, "name", "an action algorithm"); n != json::noNode)
        f.string(n, action.name, "\"name\"");
    if (const auto n = f.require(root, "description", "an action algorithm"); n != json::noNode)
        f.string(n, action.description, "\"description\"");
    if (const auto list = f.require(root, "parameters", "an action algorithm");
        list != json::noNode && f.isArray(list, "\"parameters\""))
        for (auto p = document[list].first; p != json::noNode; p = document[p].next) {
            if (!f.isObject(p, "a parameter"))
                continue;
            f.known(p, "a parameter", {"name", "description"});
            ActionAlgorithm::Parameter parameter;
            const auto name = f.require(p, "name", "a parameter");
            const auto description = f.require(p, "description", "a parameter");
            if (name == json::noNode || description == json::noNode || !f.string(name, parameter.name, "a parameter's name") ||
                !f.string(description, parameter.description, "a parameter's description"))
                continue;
            static const std::vector<std::string> fields = {"parameter", "part", "follow", "take", "put", "hand_shape",
                                                            "hand_matrix"};
            if (std::find(fields.begin(), fields.end(), parameter.name) == fields.end()) {
                f.error(name, "a parameter names one of the gesture's fields (parameter, part, follow, take, put, "
                              "hand_shape, hand_matrix), found \"" + parameter.name + "\"");
                continue;
            }
            action.parameters.push_back(std::move(parameter));
        }
    if (sink.hasErrors())
        return std::nullopt;
    return action;
}

const HandShape* ActorResources::hand(std::string_view name) const
{
    for (const auto& h : hands)
        if (h.name == name)
            return &h;
    return nullptr;
}

const ActionAlgorithm* ActorResources::action(std::string_view name) const
{
    for (const auto& a : actions)
        if (a.name == name)
            return &a;
    return nullptr;
}

ActorResources discoverResources(const std::filesystem::path& folder, std::vector<Diagnostic>& diagnostics)
{
    ActorResources resources;
    scan(folder / "hands", resources.hands, diagnostics, readHandShape);
    scan(folder / "actions", resources.actions, diagnostics, readActionAlgorithm);
    return resources;
}

}  // namespace somod::runtime::actor
