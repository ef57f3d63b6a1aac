#include "catalog.hpp"

namespace grader {

std::vector<ExerciseSpec> declared_exercises();  // exercise_registry.cpp, made by CMake

const std::vector<ExerciseSpec>& catalog()
{
    static std::vector<ExerciseSpec> const exercises = declared_exercises();
    return exercises;
}

const ExerciseSpec* find_exercise(std::string_view name)
{
    for (ExerciseSpec const& spec : catalog())
        if (spec.name == name)
            return &spec;
    return nullptr;
}

std::string known_exercise_names()
{
    std::string names;
    for (ExerciseSpec const& spec : catalog())
        names += (names.empty() ? "" : ", ") + spec.name;
    return names;
}

}  // namespace grader
