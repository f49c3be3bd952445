#include "somod/runtime/user.h"

#include <algorithm>
#include <cctype>

namespace somod::runtime {

SmartObjUser::SmartObjUser(std::string name) : details_(std::make_unique<Details>())
{
    details_->name = std::move(name);
}

std::string SmartObjUser::lowerCase(std::string_view text)
{
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower;
}

void SmartObjUser::addProperty(std::string_view text)
{
    details_->properties.push_back(lowerCase(text));
}

void SmartObjUser::removeProperty(std::string_view text)
{
    auto& properties = details_->properties;
    const auto it = std::find(properties.begin(), properties.end(), lowerCase(text));
    if (it != properties.end())
        properties.erase(it);
}

std::size_t SmartObjUser::countProperty(std::string_view text) const
{
    const auto& properties = details_->properties;
    return static_cast<std::size_t>(std::count(properties.begin(), properties.end(), lowerCase(text)));
}

void SmartObjUser::attachTo(const Attachment& attachment, const World& world)
{
    attachment_ = attachment;
    details_->lastPartFrame = world.partFrame(attachment.instance, attachment.part);
}

void SmartObjUser::ride(const World& world)
{
    if (!attachment_)
        return;
    const Affine now = world.partFrame(attachment_->instance, attachment_->part);
    const Affine motion = now * details_->lastPartFrame.inverse();
    details_->lastPartFrame = now;
    const Vector position = motion * this->position();
    const Vector facing = motion.linear() * Vector(std::sin(yaw()), 0, std::cos(yaw()));
    setPose(position, yawOf(facing, yaw()));
}

}  // namespace somod::runtime
