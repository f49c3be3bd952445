#include "helpformat.h"

#include <string_view>

namespace somod::cli {
namespace {

constexpr std::size_t width = 80;
constexpr std::size_t descriptionIndent = 6;  // under a command's usage line
constexpr std::size_t columnIndent = 24;      // after an argument's or option's name

// `text` wrapped to `width` columns, each line indented by `indent`; its own line breaks are kept,
// so an empty line parts paragraphs.
std::string wrapped(std::string_view text, std::size_t indent)
{
    std::string out;
    while (!text.empty()) {
        const auto end = text.find('\n');
        auto line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        std::size_t column = 0;
        while (!line.empty()) {
            const auto space = line.find(' ');
            const auto word = line.substr(0, space);
            line = space == std::string_view::npos ? std::string_view() : line.substr(space + 1);
            if (column > indent && column + 1 + word.size() > width) {
                out += '\n';
                column = 0;
            }
            if (column == 0) {
                out.append(indent, ' ');
                column = indent;
            } else {
                out += ' ';
                ++column;
            }
            out += word;
            column += word.size();
        }
        out += '\n';
    }
    return out;
}

// " FILE.jsonl" for an option that takes a value, nothing for a flag.
std::string value(const CLI::Option& option)
{
    const auto type = option.get_type_name();
    return type.empty() ? type : " " + type;
}

// "--trace FILE.jsonl", "-h, --help", "SCENARIO.json".
std::string label(const CLI::Option& option)
{
    if (option.get_positional())
        return option.get_name();
    std::string names;
    for (const auto& name : option.get_snames())
        names += (names.empty() ? "-" : ", -") + name;
    for (const auto& name : option.get_lnames())
        names += (names.empty() ? "--" : ", --") + name;
    return names + value(option);
}

// "sotool play SCENARIO.json [--trace FILE.jsonl] [--frames N] [--trust]".
std::string usage(const CLI::App& command)
{
    std::string line = command.get_name();
    for (const auto* parent = command.get_parent(); parent != nullptr; parent = parent->get_parent())
        line = parent->get_name() + " " + line;
    for (const auto* option : command.get_options()) {
        if (option == command.get_help_ptr())
            continue;
        const bool repeated = option->get_expected_max() > 1;
        std::string part = option->get_name() + (option->get_positional() ? "" : value(*option));
        if (option->get_positional() && repeated)
            part += "...";
        if (!option->get_required())
            part = "[" + part + "]";
        if (!option->get_positional() && repeated)
            part += "...";
        line += " " + part;
    }
    return line;
}

// A name and its description, the description in a column, or under the name when it is long.
std::string row(const std::string& name, const std::string& description)
{
    auto text = wrapped(description, columnIndent);
    const auto head = "  " + name;
    if (head.size() + 2 <= columnIndent)
        text.replace(0, head.size(), head);
    else
        text = head + '\n' + text;
    return text;
}

std::string section(std::string_view title, const std::vector<const CLI::Option*>& options)
{
    if (options.empty())
        return {};
    std::string out = "\n" + std::string(title) + ":\n";
    for (const auto* option : options)
        out += row(label(*option), option->get_description());
    return out;
}

std::string commandHelp(const CLI::App& command)
{
    std::string out = usage(command) + '\n' + wrapped(command.get_description(), descriptionIndent);
    out += section("Arguments", command.get_options([](const CLI::Option* o) { return o->get_positional(); }));
    // --help last: it is there for every command, the others are what this one is about.
    auto options = command.get_options([&command](const CLI::Option* o) {
        return o->nonpositional() && o != command.get_help_ptr();
    });
    options.push_back(command.get_help_ptr());
    out += section("Options", options);
    if (!command.get_footer().empty())
        out += '\n' + wrapped(command.get_footer(), 0);
    return out;
}

std::string programHelp(const CLI::App& program)
{
    std::string out = wrapped(program.get_description(), 0) + '\n';
    for (const auto* command : program.get_subcommands([](const CLI::App*) { return true; }))
        out += "  " + usage(*command) + '\n' + wrapped(command->get_description(), descriptionIndent);
    for (const auto* option : program.get_options())
        out += "  " + program.get_name() + " " + option->get_name() + '\n' +
               wrapped(option->get_description(), descriptionIndent);
    if (!program.get_footer().empty())
        out += '\n' + wrapped(program.get_footer(), 0);
    return out;
}

}  // namespace

std::string HelpFormat::make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const
{
    return app->get_parent() == nullptr ? programHelp(*app) : commandHelp(*app);
}

}  // namespace somod::cli
