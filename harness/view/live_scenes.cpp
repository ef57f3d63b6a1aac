#include "view/live_scenes.hpp"

#include <algorithm>

namespace grader {
namespace {

std::vector<LiveScenes>& offered()
{
    static std::vector<LiveScenes> all;
    return all;
}

}  // namespace

OfferLiveScenes::OfferLiveScenes(LiveScenes scenes) { offered().push_back(std::move(scenes)); }

const LiveScenes* find_live_scenes(std::string_view exercise)
{
    auto const& all = offered();
    auto const found = std::find_if(all.begin(), all.end(), [&](const LiveScenes& s) { return s.exercise == exercise; });
    return found == all.end() ? nullptr : &*found;
}

}  // namespace grader
