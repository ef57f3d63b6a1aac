#include "judge/replayed_renders.hpp"

#include "images/compare_images.hpp"
#include "observation/codec.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace grader {

void refuse_public_renders(std::vector<TestResult>& results, const ReferenceObservations& public_references,
                           const RubricExercise& rubric)
{
    for (TestResult& result : results) {
        auto const test = std::find_if(rubric.tests.begin(), rubric.tests.end(), [&](const RubricTest& t) { return t.name == result.name; });
        auto const reference = public_references.find(result.name);
        if (!result.render || test == rubric.tests.end() || reference == public_references.end())
            continue;
        auto const value = reference->second.values.find(0);
        if (value == reference->second.values.end() || !value->second.is_object() || !value->second.contains("rgba"))
            continue;
        Image const public_image = decode_image(value->second);
        RenderOutcome const& render = *result.render;
        int const to_this_scene = render.comparison.failing_pixels;
        int const to_the_public = compare_images(render.student, public_image, test->image).failing_pixels;
        int const between_scenes = compare_images(render.reference, public_image, test->image).failing_pixels;
        // an honest image differs from the public one where the scenes differ; half as many pixels
        // leave room for another driver's edges
        if (between_scenes == 0 || !render.comparison.same_size || 2 * to_the_public >= to_this_scene)
            continue;
        result.score = 0;
        result.status = Status::failed;
        result.output += fmt::format("this is the public scene's image, not the scene drawn for you: it differs from the "
                                     "public reference in {} pixels and from this scene's in {}\n",
                                     to_the_public, to_this_scene);
    }
}

}  // namespace grader
