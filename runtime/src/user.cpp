#include "somod/runtime/user.h"

#include <algorithm>
#include <cctype>

namespace somod::runtime {

std::string SmartObjUser::lowerCase(std::string_view text)
{
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower;
}

void SmartObjUser::addProperty(std::string_view text)
{
    properties_.push_back(lowerCase(text));
}

void SmartObjUser::removeProperty(std::string_view text)
{
    const auto it = std::find(properties_.begin(), properties_.end(), lowerCase(text));
    if (it != properties_.end())
        properties_.erase(it);
}

std::size_t SmartObjUser::countProperty(std::string_view text) const
{
    return static_cast<std::size_t>(std::count(properties_.begin(), properties_.end(), lowerCase(text)));
}

void SmartObjUser::attachTo(const Attachment& attachment, const World& world)
{
    attachment_ = attachment;
    lastPartFrame_ = world.partFrame(attachment.instance, attachment.part);
}

void SmartObjUser::ride(const World& world)
{
    if (!attachment_)
        return;
    const Affine now = world.partFrame(attachment_->instance, attachment_->part);
    const Affine motion = now * lastPartFrame_.inverse();
    lastPartFrame_ = now;
    const Vector position = motion * this->position();
    const Vector facing = motion.linear() * Vector(std::sin(yaw()), 0, std::cos(yaw()));
    setPose(position, yawOf(facing, yaw()));
}

}  // namespace somod::runtime
