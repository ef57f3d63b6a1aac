#include "results.hpp"

namespace grader {

namespace {

constexpr Status statuses[] = {Status::passed, Status::failed, Status::error, Status::timeout, Status::crashed};
constexpr ExerciseStatus exercise_statuses[] = {ExerciseStatus::graded, ExerciseStatus::missing,
                                                ExerciseStatus::compile_error, ExerciseStatus::link_error,
                                                ExerciseStatus::harness_error};

template <class Enum, std::size_t n>
std::optional<Enum> named(const Enum (&all)[n], const std::string& name)
{
    for (Enum value : all)
        if (name == to_string(value))
            return value;
    return std::nullopt;
}

}  // namespace

const char* to_string(Status status)
{
    switch (status) {
    case Status::passed: return "passed";
    case Status::failed: return "failed";
    case Status::error: return "error";
    case Status::timeout: return "timeout";
    case Status::crashed: return "crashed";
    }
    return "error";
}

const char* to_string(ExerciseStatus status)
{
    switch (status) {
    case ExerciseStatus::graded: return "graded";
    case ExerciseStatus::missing: return "missing";
    case ExerciseStatus::compile_error: return "compile_error";
    case ExerciseStatus::link_error: return "link_error";
    case ExerciseStatus::harness_error: return "harness_error";
    }
    return "harness_error";
}

std::optional<Status> status_named(const std::string& name) { return named(statuses, name); }
std::optional<ExerciseStatus> exercise_status_named(const std::string& name) { return named(exercise_statuses, name); }

bool did_not_build(ExerciseStatus status)
{
    return status == ExerciseStatus::compile_error || status == ExerciseStatus::link_error ||
           status == ExerciseStatus::harness_error;
}

}  // namespace grader
