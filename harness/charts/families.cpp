#include "families.hpp"

#include "catalog/catalog.hpp"
#include "charts/noise.hpp"

#include <algorithm>

namespace grader {

void add_problems(Chart& chart, const Measurement& measurement)
{
    if (!measurement.reference_problem.empty())
        chart.notes.push_back("the reference could not be measured: " + measurement.reference_problem);
    if (!measurement.student_problem.empty())
        chart.notes.push_back("your code could not be measured: " + measurement.student_problem);
}

std::vector<Chart> ChartFamily::charts(Measurer& measurer) const
{
    std::vector<Chart> all;
    for (Part const& part : parts) {
        std::vector<Chart> made = part.make(measurer);
        for (Chart& chart : made) {
            chart.family = name;  // as the exercise declares it (ExerciseSpec::charts), which --family names
            chart.exercise = part.exercise;
            mark_noise(chart);
        }
        all.insert(all.end(), made.begin(), made.end());
    }
    return all;
}

std::vector<std::string> ChartFamily::exercises() const
{
    std::vector<std::string> names;
    for (Part const& part : parts)
        if (std::find(names.begin(), names.end(), part.exercise) == names.end())
            names.push_back(part.exercise);
    return names;
}

const std::vector<ChartFamily>& chart_families()
{
    static std::vector<ChartFamily> const families = [] {
        std::vector<ChartFamily> found;
        for (ExerciseSpec const& exercise : catalog())
            for (ChartMaker const& maker : exercise.charts) {
                auto family = std::find_if(found.begin(), found.end(),
                                           [&](const ChartFamily& f) { return f.name == maker.family; });
                if (family == found.end())
                    family = found.insert(found.end(), ChartFamily{maker.family, {}});
                family->parts.push_back({exercise.name, maker.charts});
            }
        return found;
    }();
    return families;
}

}  // namespace grader
