// grader view phong: the render tests' scenes, drawn live with the student's phong.glsl as the
// camera orbits (harness/view/live_scenes.hpp).
#include "exercises/phong/phong_cases.hpp"
#include "view/live_scenes.hpp"

namespace grader {
namespace {

std::vector<LiveScene> phong_scenes()
{
    std::vector<LiveScene> scenes;
    for (cases::phong::RenderTest const& test : cases::phong::render_tests())
        scenes.push_back({test.name, test.scene});
    return scenes;
}

OfferLiveScenes const phong{{"phong", {"phong.glsl"}, phong_scenes}};

}  // namespace
}  // namespace grader
