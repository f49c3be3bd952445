#include "bvhcheck.h"

#include <algorithm>
#include <cmath>

#include "somod/common/numbers.h"

namespace somod::bvh::detail {
namespace {

// Values beyond this are refused: Assimp keeps single-precision floats.
constexpr double largestValue = 1e9;

struct Token {
    std::string_view text;
    SourceLocation where;
    bool end() const { return text.empty(); }
};

// Whitespace-separated words with their positions (columns count code points).
class Tokens {
public:
    Tokens(std::string_view bytes, DiagnosticSink& sink) : bytes_(bytes), sink_(sink)
    {
        if (bytes_.starts_with("\xEF\xBB\xBF"))
            pos_ = 3;
    }

    // The next word; an empty one at the end or after a bad byte (then `failed`).
    Token next()
    {
        skipSpace();
        Token token{{}, {line_, column_}};
        const auto start = pos_;
        while (pos_ < bytes_.size() && !isSpace(bytes_[pos_])) {
            const auto c = static_cast<unsigned char>(bytes_[pos_]);
            if (c < 0x20 || c == 0x7F) {
                if (report)
                    sink_.error({line_, column_}, "the file holds a control character (byte " + hex(c) +
                                                  "); a BVH file is text");
                failed = true;
                return {{}, {line_, column_}};
            }
            advance();
        }
        token.text = bytes_.substr(start, pos_ - start);
        return token;
    }
    // Where the text ends (for "the file ends ..." diagnostics).
    SourceLocation endLocation()
    {
        skipSpace();
        return {line_, column_};
    }
    bool atEnd()
    {
        skipSpace();
        return pos_ >= bytes_.size();
    }
    // The line of the next word, without taking it.
    std::uint32_t nextLine()
    {
        skipSpace();
        return line_;
    }

    bool failed = false;
    bool report = true;  // false: a look-ahead copy, which reports nothing

private:
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
    static std::string hex(unsigned char c)
    {
        const char* digits = "0123456789ABCDEF";
        return std::string("0x") + digits[c >> 4] + digits[c & 15];
    }
    void advance()
    {
        const auto c = static_cast<unsigned char>(bytes_[pos_++]);
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++column_;
        }
    }
    void skipSpace()
    {
        while (pos_ < bytes_.size() && isSpace(bytes_[pos_]))
            advance();
    }

    std::string_view bytes_;
    DiagnosticSink& sink_;
    std::size_t pos_ = 0;
    std::uint32_t line_ = 1, column_ = 1;
};

std::string quote(std::string_view text)
{
    constexpr std::size_t shown = 40;
    return "'" + std::string(text.substr(0, shown)) + (text.size() > shown ? "...'" : "'");
}

std::optional<Channel> channelOf(std::string_view text)
{
    for (auto c : {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Xrotation,
                   Channel::Yrotation, Channel::Zrotation})
        if (channelName(c) == text)
            return c;
    return std::nullopt;
}

class Checker {
public:
    Checker(std::string_view bytes, DiagnosticSink& sink) : tokens_(bytes, sink), sink_(sink) {}

    bool run(Checked& out);

private:
    bool fail(SourceLocation where, std::string message)
    {
        if (!tokens_.failed)
            sink_.error(where, std::move(message));
        return false;
    }
    // The next word, which must be `word`; `context` says where it is expected.
    bool expect(std::string_view word, std::string_view context)
    {
        const auto t = tokens_.next();
        if (t.text == word)
            return true;
        if (t.end())
            return fail(t.where, "the file ends; expected '" + std::string(word) + "' " + std::string(context));
        return fail(t.where, "expected '" + std::string(word) + "' " + std::string(context) + ", found " + quote(t.text));
    }
    bool number(std::string_view what, double& value, SourceLocation* where = nullptr)
    {
        const auto t = tokens_.next();
        if (where)
            *where = t.where;
        if (t.end())
            return fail(t.where, "the file ends; " + std::string(what) + " expects a number");
        const auto parsed = parseNumber(t.text);
        if (!parsed.ok())
            return fail(t.where, std::string(what) + " must be a number, found " + quote(t.text));
        if (!(std::fabs(parsed.value) <= largestValue))
            return fail(t.where, std::string(what) + " is out of range: " + quote(t.text) + " (at most 1e9 in size)");
        value = parsed.value;
        return true;
    }
    bool joint(std::string name, SourceLocation where, std::int32_t parent, std::size_t depth);
    bool endSite(SourceLocation where, std::int32_t parent);
    bool motion(Checked& out);

    Tokens tokens_;
    DiagnosticSink& sink_;
    std::vector<Joint> joints_;
    std::size_t channels_ = 0;
};

bool Checker::joint(std::string name, SourceLocation where, std::int32_t parent, std::size_t depth)
{
    if (depth > maxDepth)
        return fail(where, "the hierarchy is nested deeper than " + std::to_string(maxDepth) + " joints");
    if (joints_.size() >= maxJoints)
        return fail(where, "the hierarchy has more than " + std::to_string(maxJoints) + " joints");
    for (const auto& other : joints_)
        if (other.name == name)
            return fail(where, "a second joint named " + quote(name) + " (the first is on line " +
                                   std::to_string(other.location.line) + ")");
    const auto self = static_cast<std::int32_t>(joints_.size());
    joints_.push_back({name, parent, {0, 0, 0}, {}, false, where});
    const std::string context = "in joint " + quote(name);
    if (!expect("{", "after the joint's name " + quote(name)))
        return false;
    bool hasOffset = false, hasChannels = false;
    for (;;) {
        const auto t = tokens_.next();
        if (t.text == "}") {
            if (!hasOffset)
                return fail(t.where, "joint " + quote(name) + " ends without an OFFSET");
            return true;
        }
        if (t.text == "OFFSET") {
            if (hasOffset)
                return fail(t.where, "a second OFFSET " + context);
            hasOffset = true;
            std::array<double, 3> offset{};
            for (auto& v : offset)
                if (!number("OFFSET " + context, v))
                    return false;
            joints_[static_cast<std::size_t>(self)].offset = offset;
        } else if (t.text == "CHANNELS") {
            if (hasChannels)
                return fail(t.where, "a second CHANNELS " + context);
            hasChannels = true;
            double count = 0;
            SourceLocation countAt;
            if (!number("CHANNELS " + context, count, &countAt))
                return false;
            if (count != std::floor(count) || count < 0 || count > 6)
                return fail(countAt, "CHANNELS " + context + " must be a whole number from 0 to 6");
            std::vector<Channel> channels;
            for (int i = 0; i < static_cast<int>(count); ++i) {
                const auto c = tokens_.next();
                const auto channel = channelOf(c.text);
                if (!channel) {
                    if (c.end())
                        return fail(c.where, "the file ends in the CHANNELS " + context);
                    return fail(c.where, "CHANNELS " + context + " says " + std::to_string(static_cast<int>(count)) +
                                             " but lists " + std::to_string(i) + "; expected a channel (Xposition, "
                                             "Yposition, Zposition, Xrotation, Yrotation, Zrotation), found " +
                                             quote(c.text));
                }
                for (auto before : channels)
                    if (before == *channel)
                        return fail(c.where, "channel " + std::string(c.text) + " appears twice " + context);
                channels.push_back(*channel);
            }
            const bool positions = std::any_of(channels.begin(), channels.end(), [](Channel c) {
                return c == Channel::Xposition || c == Channel::Yposition || c == Channel::Zposition;
            });
            if (positions && channels.size() != 6)
                return fail(countAt, "joint " + quote(name) + " has position channels among " +
                                         std::to_string(channels.size()) + "; Assimp reads positions only from a joint "
                                         "with all six channels");
            channels_ += channels.size();
            joints_[static_cast<std::size_t>(self)].channels = std::move(channels);
        } else if (t.text == "JOINT") {
            const auto n = tokens_.next();
            if (n.end() || n.text == "{")
                return fail(n.where, "JOINT needs a name " + context);
            if (!joint(std::string(n.text), n.where, self, depth + 1))
                return false;
        } else if (t.text == "End") {
            if (!expect("Site", "after 'End'") || !endSite(t.where, self))
                return false;
        } else if (t.end()) {
            return fail(t.where, "the file ends inside joint " + quote(name) + " (a '}' is missing)");
        } else {
            return fail(t.where, "unexpected " + quote(t.text) + " " + context +
                                     "; expected OFFSET, CHANNELS, JOINT, End Site or '}'");
        }
    }
}

bool Checker::endSite(SourceLocation where, std::int32_t parent)
{
    if (joints_.size() >= maxJoints)
        return fail(where, "the hierarchy has more than " + std::to_string(maxJoints) + " joints");
    Joint site;
    site.name = "EndSite_" + joints_[static_cast<std::size_t>(parent)].name;
    site.parent = parent;
    site.endSite = true;
    site.location = where;
    for (const auto& other : joints_)
        if (other.name == site.name)
            return fail(where, "this End Site would be named " + quote(site.name) + " like the joint on line " +
                                   std::to_string(other.location.line));
    const std::string context = "in the End Site of " + quote(joints_[static_cast<std::size_t>(parent)].name);
    if (!expect("{", "after 'End Site'") || !expect("OFFSET", context))
        return false;
    for (auto& v : site.offset)
        if (!number("OFFSET " + context, v))
            return false;
    if (!expect("}", "at the end of an End Site (it holds only an OFFSET)"))
        return false;
    joints_.push_back(std::move(site));
    return true;
}

bool Checker::motion(Checked& out)
{
    const auto header = tokens_.next();
    if (header.end())
        return fail(header.where, "the file ends after the hierarchy; expected MOTION");
    if (header.text != "MOTION")
        return fail(header.where, "expected MOTION after the hierarchy, found " + quote(header.text) +
                                      (header.text == "ROOT" ? " (Assimp reads one ROOT only)" : ""));
    if (!expect("Frames:", "after MOTION"))
        return false;
    double frames = 0;
    SourceLocation framesAt;
    if (!number("Frames:", frames, &framesAt))
        return false;
    if (frames == 0)
        return fail(framesAt, "the motion has no frames (Frames: 0); a clip needs at least one");
    if (frames != std::floor(frames) || frames < 0 || frames > static_cast<double>(maxFrames))
        return fail(framesAt, "Frames: must be a whole number from 1 to " + std::to_string(maxFrames));
    if (!expect("Frame", "after the frame count") || !expect("Time:", "after 'Frame'"))
        return false;
    double frameTime = 0;
    SourceLocation timeAt;
    if (!number("Frame Time:", frameTime, &timeAt))
        return false;
    if (!(frameTime > 0 && frameTime <= 3600))
        return fail(timeAt, "Frame Time: must be above 0 and at most 3600 seconds");
    const auto frameCount = static_cast<std::size_t>(frames);
    if (frameCount * channels_ > maxValues)
        return fail(framesAt, "the motion would hold more than " + std::to_string(maxValues) + " values");
    // Files write one frame a line; where the first frame does, every line is held to it, so
    // that a wrong count is reported at its own line.
    {
        // Every line holding the same wrong count says the hierarchy and the motion disagree.
        Tokens scan = tokens_;
        scan.report = false;
        const auto firstLine = scan.nextLine();
        std::size_t onFirst = 0, total = 0;
        for (auto t = scan.next(); !t.end() && total <= maxValues; t = scan.next()) {
            onFirst += t.where.line == firstLine ? 1 : 0;
            ++total;
        }
        if (onFirst != channels_ && onFirst > 0 && total == onFirst * frameCount)
            return fail({firstLine, 1}, "every frame has " + std::to_string(onFirst) + " values but the hierarchy has " +
                                            std::to_string(channels_) + " channels");
    }
    std::size_t frame = 0, inFrame = 0;
    std::uint32_t frameLine = tokens_.nextLine();
    bool oneALine = true;
    for (std::size_t value = 0; value < frameCount * channels_; ++value) {
        const auto line = tokens_.nextLine();
        if (inFrame == 0)
            frameLine = line;
        else if (oneALine && line != frameLine) {
            if (frame == 0)
                oneALine = false;
            else
                return fail({frameLine, 1}, "frame " + std::to_string(frame + 1) + " has " + std::to_string(inFrame) +
                                                " values; the hierarchy has " + std::to_string(channels_) + " channels");
        }
        if (tokens_.atEnd())
            return fail(tokens_.endLocation(), "the motion ends in frame " + std::to_string(frame + 1) + " of " +
                                                   std::to_string(frameCount) + ", after " + std::to_string(inFrame) +
                                                   " of its " + std::to_string(channels_) + " values");
        double v = 0;
        if (!number("a motion value", v))
            return false;
        if (++inFrame == channels_) {
            inFrame = 0;
            ++frame;
            if (oneALine && tokens_.nextLine() == frameLine) {
                const auto extra = tokens_.next();
                if (!extra.end())
                    return fail(extra.where, "frame " + std::to_string(frame) + " has more than " +
                                                 std::to_string(channels_) + " values (the hierarchy's channels)");
            }
        }
    }
    const auto rest = tokens_.next();
    if (!rest.end())
        return fail(rest.where, "more motion values than Frames: " + std::to_string(frameCount) + " times " +
                                    std::to_string(channels_) + " channels, starting with " + quote(rest.text));
    if (tokens_.failed)
        return false;
    out.frameCount = frameCount;
    out.frameTime = frameTime;
    return true;
}

bool Checker::run(Checked& out)
{
    const auto first = tokens_.next();
    if (first.end())
        return fail(first.where, "the file is empty; a BVH file starts with HIERARCHY");
    if (first.text != "HIERARCHY")
        return fail(first.where, "a BVH file starts with HIERARCHY, found " + quote(first.text));
    if (!expect("ROOT", "after HIERARCHY"))
        return false;
    const auto name = tokens_.next();
    if (name.end() || name.text == "{")
        return fail(name.where, "ROOT needs a name");
    if (!joint(std::string(name.text), name.where, -1, 1) || !motion(out))
        return false;
    out.joints = std::move(joints_);
    return true;
}

}  // namespace

bool check(std::string_view bytes, DiagnosticSink& sink, Checked& out)
{
    return Checker(bytes, sink).run(out);
}

}  // namespace somod::bvh::detail
