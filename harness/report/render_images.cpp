#include "reports.hpp"

#include "files/clear_way.hpp"

namespace grader {

void write_render_images(Report& report, const PngFiles& png, const std::filesystem::path& folder)
{
    for (ExerciseResult& exercise : report.exercises)
        for (TestResult& test : exercise.tests) {
            if (!test.render)
                continue;
            RenderOutcome& render = *test.render;
            std::filesystem::path const base = folder / exercise.name / test.name;
            render.student_path = base.string() + ".student.png";
            render.reference_path = base.string() + ".reference.png";
            render.difference_path = base.string() + ".difference.png";
            for (std::string const& path : {render.student_path, render.reference_path, render.difference_path})
                clear_way(folder, path);  // nothing a submission left in the folder is written through
            png.write(render.student_path, render.student);
            png.write(render.reference_path, render.reference);
            png.write(render.difference_path, render.comparison.difference);
        }
}

}  // namespace grader
