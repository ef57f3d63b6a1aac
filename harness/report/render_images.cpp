#include "reports.hpp"

#include "files/clear_way.hpp"

#include <array>
#include <vector>

namespace grader {

namespace fs = std::filesystem;

void point_at_images(ExerciseResult& exercise, const fs::path& folder)
{
    for (TestResult& test : exercise.tests)
        if (test.render) {
            std::string const base = (folder / exercise.name / test.name).string();
            test.render->student_path = base + ".student.png";
            test.render->reference_path = base + ".reference.png";
            test.render->difference_path = base + ".difference.png";
        }
}

void write_render_images(Report& report, const PngFiles& png, const fs::path& folder)
{
    for (ExerciseResult& exercise : report.exercises) {
        std::vector<std::array<std::string, 3>> earlier_paths;  // where the earlier report put them
        for (TestResult const& test : exercise.tests)
            if (test.render)
                earlier_paths.push_back({test.render->student_path, test.render->reference_path,
                                         test.render->difference_path});
        point_at_images(exercise, folder);
        std::size_t renders = 0;
        for (TestResult& test : exercise.tests) {
            if (!test.render)
                continue;
            RenderOutcome& render = *test.render;
            std::array<std::string, 3> const& earlier = earlier_paths[renders++];
            std::string const now[3] = {render.student_path, render.reference_path, render.difference_path};
            if (exercise.kept) {  // its earlier images, where its report says they are (has_its_images)
                for (int k = 0; k < 3; ++k)
                    if (fs::weakly_canonical(earlier[k]) != fs::weakly_canonical(now[k])) {
                        clear_way(folder, now[k]);
                        fs::copy_file(earlier[k], now[k]);
                    }
                continue;
            }
            for (std::string const& path : now)
                clear_way(folder, path);  // nothing a submission left in the folder is written through
            png.write(render.student_path, render.student);
            png.write(render.reference_path, render.reference);
            png.write(render.difference_path, render.comparison.difference);
        }
    }
}

bool has_its_images(const ExerciseResult& exercise)
{
    for (TestResult const& test : exercise.tests)
        if (test.render)
            for (std::string const& path : {test.render->student_path, test.render->reference_path, test.render->difference_path}) {
                std::error_code ec;
                if (path.empty() || !fs::is_regular_file(fs::symlink_status(path, ec)))
                    return false;
            }
    return true;
}

}  // namespace grader
