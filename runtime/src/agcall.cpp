// AgCall: an aglib call as Python text, and run through AgWorld (agcall.h).
#include "somod/runtime/agcall.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "somod/runtime/agworld.h"

namespace somod::runtime {

namespace {

// A float as Python's repr writes it: the shortest text that reads back, with ".0" when whole.
std::string pythonNumber(double value)
{
    if (std::isnan(value))
        return "float('nan')";
    if (std::isinf(value))
        return value > 0 ? "float('inf')" : "-float('inf')";
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    std::string text(buffer, end);
    if (text.find_first_of(".e") == std::string::npos)
        text += ".0";
    return text;
}

std::string pythonString(const std::string& value)
{
    std::string text = "\"";
    for (const char c : value) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            text += '\\';
            text += c;
        } else if (byte < 0x20 || byte == 0x7f) {
            char escape[5];
            std::snprintf(escape, sizeof escape, "\\x%02x", byte);
            text += escape;
        } else {
            text += c;
        }
    }
    return text + "\"";
}

std::string pythonValue(const AgValue& value)
{
    if (const auto* i = std::get_if<int>(&value))
        return std::to_string(*i);
    if (const auto* d = std::get_if<double>(&value))
        return pythonNumber(*d);
    return pythonString(std::get<std::string>(value));
}

// The arguments of a call, checked against what the function takes.
class Arguments {
public:
    Arguments(const AgCall& call, std::size_t least, std::size_t most) : call_(call)
    {
        const auto n = call.arguments.size();
        if (n < least || n > most)
            refuse("takes " + std::to_string(least) + (least == most ? "" : " to " + std::to_string(most)) +
                   " arguments, not " + std::to_string(n));
    }
    bool given(std::size_t i) const { return i < call_.arguments.size(); }
    int id(std::size_t i) const
    {
        const auto* value = std::get_if<int>(&call_.arguments[i]);
        if (!value)
            refuse("argument " + std::to_string(i + 1) + " must be an integer");
        return *value;
    }
    double number(std::size_t i, double fallback) const
    {
        if (!given(i))
            return fallback;
        if (const auto* value = std::get_if<int>(&call_.arguments[i]))
            return *value;
        const auto* value = std::get_if<double>(&call_.arguments[i]);
        if (!value)
            refuse("argument " + std::to_string(i + 1) + " must be a number");
        return *value;
    }
    std::string text(std::size_t i) const
    {
        if (!given(i))
            return {};
        const auto* value = std::get_if<std::string>(&call_.arguments[i]);
        if (!value)
            refuse("argument " + std::to_string(i + 1) + " must be a string");
        return *value;
    }
    [[noreturn]] void refuse(const std::string& message) const
    {
        throw AgError(AgError::Kind::Type, call_.function + ": " + message);
    }

private:
    const AgCall& call_;
};

// What a predicate call returns, the others none.
bool call(AgWorld& world, const AgCall& c)
{
    const auto& f = c.function;
    if (f == "sointeract") {
        const Arguments a(c, 2, 4);
        world.interact(a.id(0), a.id(1), a.text(2), a.given(3) ? a.id(3) : -1);
    } else if (f == "soexec") {
        const Arguments a(c, 1, 3);
        world.exec(a.id(0), a.given(1) ? a.id(1) : -1, a.text(2));
    } else if (f == "sowait") {
        const Arguments a(c, 1, 1);
        world.wait(a.id(0));
    } else if (f == "vhwalk") {
        const Arguments a(c, 3, 5);
        world.walk(a.id(0), a.number(1, 0), a.number(2, 0), a.number(3, 0), a.number(4, 0));
    } else if (f == "vhwalking") {
        const Arguments a(c, 1, 1);
        return world.walking(a.id(0));
    } else if (f == "vhlook") {
        const Arguments a(c, 3, 4);
        world.look(a.id(0), a.number(1, 0), a.number(2, 0), a.number(3, 1600));
    } else if (f == "update") {
        const Arguments a(c, 0, 1);
        world.update(a.given(0) ? a.id(0) : 1);
    } else {
        throw AgError(AgError::Kind::Value, f + ": not a function the shell runs");
    }
    return false;
}

}  // namespace

std::string python(const AgCall& c)
{
    std::string text = c.function + "(";
    for (std::size_t i = 0; i < c.arguments.size(); ++i)
        text += (i == 0 ? "" : ", ") + pythonValue(c.arguments[i]);
    text += ")";
    return c.whileTrue ? "while " + text + ": update()" : text;
}

void run(AgWorld& world, const AgCall& c)
{
    if (!c.whileTrue) {
        call(world, c);
        return;
    }
    // As sowait does: a wait that does not end gives up after the world's limit.
    for (std::int64_t frames = 0; call(world, c); ++frames) {
        if (frames >= world.options().waitLimit)
            throw AgError(AgError::Kind::Runtime, c.function + ": still true after " + std::to_string(frames) +
                                                      " frames; the wait gave up");
        world.update();
    }
}

}  // namespace somod::runtime
