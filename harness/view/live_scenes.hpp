// The scenes `grader view` can draw itself, live, as the camera orbits: an exercise whose render
// tests are a Scene drawn by the harness's render.vert/render.frag around the student's shaders
// offers them from its folder (grader_exercise(... VIEW FILE), a file that makes a LiveScenes
// object at load time). The viewer shows every other exercise that renders from the images the
// grader writes.
#pragma once

#include "scenes/scene.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace grader {

struct LiveScene {
    std::string name;  // the render test's
    Scene scene;
};

struct LiveScenes {
    std::string exercise;
    std::vector<std::string> student_files;  // the student's shaders the scenes' programs include: NAME.glsl
    std::vector<LiveScene> (*scenes)();
};

// Registers an exercise's live scenes (one static object of this type in its VIEW file).
struct OfferLiveScenes {
    explicit OfferLiveScenes(LiveScenes scenes);
};

const LiveScenes* find_live_scenes(std::string_view exercise);  // nullptr: the viewer shows the grader's images

}  // namespace grader
