#include "legacyreaderimpl.h"
#include "somod/common/numbers.h"

namespace somod::legacy {

void Reader::readParts(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        constexpr std::string_view form = "name file [mass [x y z of the centre of mass]]";
        if (!arity(line, 2, 6, form))
            return;
        Part part;
        part.name = line.tokens[0].text;
        part.file = line.tokens[1].text;
        part.location = line.at(0);
        part.fileLocation = line.at(1);
        const std::string what = "part " + inQuotes(part.name);
        if (line.tokens.size() >= 3) {
            double mass = 0;
            if (!number(line, 2, mass, "the mass of " + what))
                return;
            part.mass = mass;
        }
        if (line.tokens.size() == 4 || line.tokens.size() == 5) {
            sink_.error(line.at(3), "the centre of mass of " + what + " needs three numbers; found " +
                                        std::to_string(line.tokens.size() - 3));
            return;
        }
        if (line.tokens.size() == 6) {
            Vec3 center{};
            if (!numbers(line, 3, center.data(), 3, "the centre of mass of " + what))
                return;
            part.centerOfMass = center;
        }
        object_.parts.push_back(std::move(part));
    });
}

void Reader::readHierarchy(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 2, 2, "parent child (ROOT for a part with no parent)"))
            return;
        const auto parent = line.tokens[0].text;
        parents_.push_back({std::string(line.tokens[1].text), parent == "ROOT" ? std::string() : std::string(parent),
                            line.at(1), line.at(0)});
    });
}

void Reader::readMatrices(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        PendingMatrix pending;
        pending.part = line.tokens[0].text;
        pending.location = line.at(0);
        if (readMatrix(line, 1, pending.matrix, "the matrix of part " + inQuotes(pending.part)))
            matrices_.push_back(std::move(pending));
    });
}

void Reader::readActions(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        Action action;
        action.name = line.tokens[0].text;
        action.location = line.at(0);
        if (line.tokens.size() < 2) {
            sink_.error(line.start(), "action " + inQuotes(action.name) + " has no type; expected matrix or rotation");
            skipNumberLines();
            return;
        }
        const auto type = line.tokens[1].text;
        const std::string what = "action " + inQuotes(action.name);
        if (type == "matrix") {
            action.type = ActionType::Matrix;
            action.dataLocation = line.tokens.size() > 2 ? line.at(2) : SourceLocation{line.number + 1, 1};
            if (readMatrix(line, 2, action.matrix, "the matrix of " + what))
                object_.actions.push_back(std::move(action));
            return;
        }
        if (type == "rotation") {
            action.type = ActionType::Rotation;
            double data[7] = {};
            bool ok = false;
            if (line.tokens.size() == 9) {
                action.dataLocation = line.at(2);
                ok = numbers(line, 2, data, 7, "the rotation of " + what);
            } else if (line.tokens.size() == 2) {
                if (const Line* next = cursor_.peek())
                    action.dataLocation = next->start();
                ok = readNumberLine(line, data, 7, "the rotation of " + what + " (centre, axis, angle)");
            } else {
                sink_.error(line.at(2), "the rotation of " + what +
                                            " has 7 numbers (centre x y z, axis x y z, angle); this line has " +
                                            std::to_string(line.tokens.size() - 2));
                skipNumberLines();
            }
            if (!ok)
                return;
            action.center = {data[0], data[1], data[2]};
            action.axis = {data[3], data[4], data[5]};
            action.angle = data[6];
            object_.actions.push_back(std::move(action));
            return;
        }
        sink_.error(line.at(1), what + " has unknown type " + inQuotes(type) + "; expected matrix or rotation");
        skipNumberLines();
    });
}

void Reader::readGestures(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        constexpr std::string_view form = "name hand-shape action-algorithm part follow";
        if (!arity(line, 5, 5, form)) {
            skipGestureRest();
            return;
        }
        Gesture gesture;
        gesture.name = line.tokens[0].text;
        gesture.handShape = line.tokens[1].text;
        gesture.algorithm = line.tokens[2].text;
        gesture.part = line.is(3, "-") ? std::string() : std::string(line.tokens[3].text);
        gesture.location = line.at(0);
        gesture.handShapeLocation = line.at(1);
        gesture.algorithmLocation = line.at(2);
        gesture.partLocation = line.at(3);
        const std::string what = "gesture " + inQuotes(gesture.name);
        if (!boolean(line, 4, gesture.follow, "follow of " + what)) {
            skipGestureRest();
            return;
        }
        const Line* flags = cursor_.peek();
        if (!flags || flags->tokens.size() != 3 || sectionHeader(*flags) || flags->is(0, "END")) {
            sink_.error(flags ? flags->start() : SourceLocation{line.number, 1},
                        what + " needs a line 'take put parameter' (true or false, true or false, a number) after line " +
                            std::to_string(line.number));
            skipGestureRest();
            return;
        }
        bool ok = boolean(*flags, 0, gesture.take, "take of " + what);
        ok = boolean(*flags, 1, gesture.put, "put of " + what) && ok;
        ok = number(*flags, 2, gesture.parameter, "the parameter of " + what) && ok;
        const Line flagsCopy = *flags;
        cursor_.skip();
        if (!ok) {
            skipGestureRest();
            return;
        }
        if (!readMatrix(flagsCopy, flagsCopy.tokens.size(), gesture.handMatrix, "the hand matrix of " + what)) {
            skipGestureRest();
            return;
        }
        if (const Line* hand = cursor_.peek(); hand && hand->is(0, "RightHandGeom:")) {
            if (arity(*hand, 2, 2, "RightHandGeom: true|false")) {
                bool right = false;
                if (boolean(*hand, 1, right, "RightHandGeom of " + what))
                    gesture.modeledFor = right ? Hand::Right : Hand::Left;
            }
            cursor_.skip();
        }
        object_.gestures.push_back(std::move(gesture));
    });
}

void Reader::readPositions(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 7, 7, "name x y z direction-x direction-y direction-z"))
            return;
        Position position;
        position.name = line.tokens[0].text;
        position.location = line.at(0);
        const std::string what = "position " + inQuotes(position.name);
        if (numbers(line, 1, position.point.data(), 3, "the point of " + what) &&
            numbers(line, 4, position.direction.data(), 3, "the direction of " + what))
            object_.positions.push_back(std::move(position));
    });
}

void Reader::readCommands(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 6, 6, "name action part ini end inc"))
            return;
        CommandLine command;
        command.name = line.tokens[0].text;
        command.action = line.tokens[1].text;
        command.part = line.tokens[2].text;
        command.location = line.at(0);
        command.actionLocation = line.at(1);
        command.partLocation = line.at(2);
        command.incLocation = line.at(5);
        const std::string what = "command " + inQuotes(command.name);
        bool ok = number(line, 3, command.ini, "ini of " + what);
        ok = number(line, 4, command.end, "end of " + what) && ok;
        ok = number(line, 5, command.inc, "inc of " + what) && ok;
        if (ok)
            object_.commands.push_back(std::move(command));
    });
}

void Reader::readVariables(const Line& header)
{
    forEachLine(header, [&](const Line& line) {
        if (!arity(line, 2, 2, "name initial-value"))
            return;
        Variable variable;
        variable.name = line.tokens[0].text;
        variable.location = line.at(0);
        if (number(line, 1, variable.value, "the value of variable " + inQuotes(variable.name)))
            object_.variables.push_back(std::move(variable));
    });
}

}  // namespace somod::legacy
