// What the natural-language shell knows of a smart object (agknown.h).
#include "agknown.h"

#include <algorithm>
#include <set>
#include <string_view>

#include "agwords.h"
#include "somod/common/catalog.h"

namespace somod::runtime::agdialog {

namespace {

void addWords(std::vector<std::string>& words, std::string_view text, bool numbers = true)
{
    for (auto& word : agwords::wordsOf(text))
        if (!agwords::isFiller(word) && (numbers || !agwords::isNumber(word)) &&
            std::find(words.begin(), words.end(), word) == words.end())
            words.push_back(std::move(word));
}

// The parts a behavior's plan works on: those its instructions name, through the commands and
// gestures they name and the behaviors they call (the catalog says which parameter is which),
// each once.
void partsOf(const SmartObject& model, const Behavior& behavior, std::set<std::string>& parts,
             std::set<std::string_view>& visited)
{
    if (!visited.insert(behavior.name).second)
        return;
    for (const auto& instruction : behavior.plan) {
        const auto* spec = Catalog::instance().findIgnoringCase(instruction.name);
        if (!spec)
            continue;
        for (std::size_t i = 0; i < instruction.args.size() && i < spec->params.size(); ++i) {
            const auto& named = instruction.args[i].text;
            switch (spec->params[i].kind) {
            case ParamKind::Part:
                parts.insert(named);
                break;
            case ParamKind::Command:
                for (const auto& line : model.commands)
                    if (line.name == named)
                        parts.insert(line.part);
                break;
            case ParamKind::Gesture:
                for (const auto& gesture : model.gestures)
                    if (gesture.name == named && !gesture.part.empty())
                        parts.insert(gesture.part);
                break;
            case ParamKind::Behavior:
                for (const auto& called : model.behaviors)
                    if (called.name == named)
                        partsOf(model, called, parts, visited);
                break;
            default:
                break;
            }
        }
    }
}

Vector floorOf(const Vector& v)
{
    return {v.x(), 0, v.z()};
}

}  // namespace

KnownObject know(const AgWorld& world, int so)
{
    const auto& instance = world.scene().instance(world.instanceOf(so));
    const auto& model = instance.definition().model();
    KnownObject known;
    known.so = so;
    known.name = world.name(so);
    known.nameWords = agwords::wordsOf(known.name);
    const auto available = world.availableInteractions(so);
    std::set<std::string> used;
    for (const auto& behavior : model.behaviors) {
        if (behaviorType(behavior) != BehaviorType::UserSelectable)
            continue;
        KnownInteraction interaction;
        interaction.name = behavior.name;
        interaction.available = std::find(available.begin(), available.end(), behavior.name) != available.end();
        addWords(interaction.words, behavior.name);
        std::set<std::string> parts;
        std::set<std::string_view> visited;
        partsOf(model, behavior, parts, visited);
        for (const auto& part : parts)
            addWords(interaction.words, part);
        used.insert(parts.begin(), parts.end());
        known.interactions.push_back(std::move(interaction));
    }
    std::vector<std::string> interactionWords;
    for (const auto& interaction : known.interactions)
        interactionWords.insert(interactionWords.end(), interaction.words.begin(), interaction.words.end());
    std::vector<std::string> described;
    addWords(described, known.name, false);
    addWords(described, model.description.name, false);
    addWords(described, model.description.intent, false);
    for (const auto& text : model.description.texts)
        addWords(described, text.text, false);
    for (std::uint32_t p = 0; p < model.parts.size(); ++p) {
        KnownPart part{p, {}};
        addWords(part.words, model.parts[p].name);
        addWords(described, model.parts[p].name, false);
        known.parts.push_back(std::move(part));
    }
    for (auto& word : described)
        if (std::find(interactionWords.begin(), interactionWords.end(), word) == interactionWords.end())
            known.described.push_back(std::move(word));
    return known;
}

Vector partPoint(const AgWorld& world, int so, std::uint32_t part)
{
    const auto instance = world.instanceOf(so);
    const auto& model = world.scene().instance(instance).definition().model();
    for (std::uint32_t g = 0; g < model.gestures.size(); ++g)
        if (model.gestures[g].part == model.parts[part].name)
            return world.scene().gestureTarget({instance, g, Hand::Right}).translation();
    return world.scene().partFrame(instance, part).translation();
}

Vector objectPoint(const AgWorld& world, int so)
{
    const auto instance = world.instanceOf(so);
    const auto& model = world.scene().instance(instance).definition().model();
    if (model.gestures.empty())
        return world.scene().instance(instance).position() + Vector(0, 1600, 0);
    Vector sum = Vector::Zero();
    for (std::uint32_t g = 0; g < model.gestures.size(); ++g)
        sum += world.scene().gestureTarget({instance, g, Hand::Right}).translation();
    return sum / static_cast<double>(model.gestures.size());
}

std::optional<Stand> standNear(const AgWorld& world, int so, const Vector& near)
{
    const auto& instance = world.scene().instance(world.instanceOf(so));
    std::optional<Stand> best;
    double nearest = 0;
    for (const auto& position : instance.definition().model().positions) {
        const Vector point = instance.frame() * toVector(position.point);
        const double distance = floorOf(point - near).norm();
        if (best && distance >= nearest)
            continue;
        Vector facing = floorOf(instance.frame().linear() * toVector(position.direction));
        facing = facing.norm() > 1e-9 ? facing.normalized() : Vector::Zero();
        best = Stand{point, facing};
        nearest = distance;
    }
    return best;
}

}  // namespace somod::runtime::agdialog
