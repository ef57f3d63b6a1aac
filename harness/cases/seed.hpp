// Inputs drawn per student: some tests add to their fixed cases a few drawn from a seed, so
// that answers cannot be hard-coded. The seed is the grader's (`grade --seed TEXT`, batch: the
// student's name); the test program gets it as --seed=N, and the reference is run again with the
// same seed for those tests. Seed 0, the default, is what the build's reference observations
// (and a student kit's prebuilt ones) were made with.
//
// The draw is splitmix64 and plain arithmetic, no <random> distribution (those differ between
// standard libraries): the same seed draws the same cases in the grader, in the test program and
// in the reference, on any machine. Draw the values of one expression in braces, vec3{x(), y(),
// z()}, which fix the order of the calls; in parentheses the compiler chooses it.
#pragma once

#include "cases/sent_cases.hpp"

#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace grader::cases {

void set_seed(std::uint64_t seed);  // before the first tests() call of the process: every exercise's
// One exercise's own seed, which its draws and its tests take instead (the grader's: each exercise
// drawn from its own files, so that an exercise whose files did not change draws what it drew,
// and its results can be kept: batch/, --reuse). Before any thread reads the seeds.
void set_exercise_seed(const std::string& exercise, std::uint64_t seed);
std::uint64_t seed(const std::string& exercise);
std::uint64_t seed_of(const std::string& text);  // FNV-1a; "" gives 0

// splitmix64: every draw of the harness (a test's, a speed test's blocks) is this generator's.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t state) : state_(state) {}
    std::uint64_t next()
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t state_;
};

// The draws of one test: independent of the other tests' draws. `test` is "EXERCISE.TEST ...": the
// draw takes its exercise's seed.
class Draw {
public:
    explicit Draw(const std::string& test);
    double uniform(double low, double high);
    int integer(int low, int high);  // low to high, both included
    std::uint64_t next();

private:
    SplitMix64 random_;
};

// What build() gives, made once per seed and kept (the catalog asks before the grader has set
// the student's). One store per instantiation: each case file's own.
template <class Test, class Build>
const std::vector<Test>& once_per_seed(const std::string& exercise, Build build)
{
    static std::mutex made_lock;
    static std::map<std::uint64_t, std::vector<Test>> made;
    std::lock_guard<std::mutex> const hold(made_lock);
    auto [it, is_new] = made.try_emplace(seed(exercise));
    if (is_new)
        it->second = build();
    return it->second;
}

// Moves every test under any seed but 0, vary(test, draw) with draw = Draw(exercise.test moved):
// its cases by a drawn symmetry that keeps what each is there to test and changes its answer
// (cases/variation.hpp), a render's scene by a small drawn amount. So answers hard-coded for the
// public cases, or replayed from the public observations or reference_images/, are wrong in every
// test; the reference is run again on the moved cases at grading time (grade/grade_submission.cpp).
// Seed 0 keeps the cases: those of the build's reference observations and of reference_images/
// (a student kit grades against them).
template <class Test, class Vary>
void move_for_seed(const std::string& exercise, std::vector<Test>& tests, Vary vary)
{
    if (seed(exercise) == 0)
        return;
    for (Test& test : tests) {
        Draw draw(exercise + "." + test.name + " moved");
        vary(test, draw);
    }
}

// A list of tests as build() makes it, or as the grader sent it (cases/sent_cases.hpp), and kept
// for the grader when it asks (the reference's program).
template <class Test, class Build>
std::vector<Test> made_or_received(Build build)
{
    std::string const list = typeid(Test).name();
    if constexpr (sendable<Test>::value) {
        if (cases_received())
            return received(list).get<std::vector<Test>>();
        std::vector<Test> tests = build();
        if (recording_cases())
            record(list, tests);
        return tests;
    } else {
        if (cases_received())
            throw std::logic_error("the cases of " + list + " cannot be sent (no to_json)");
        return build();
    }
}

// The tests of a case file, made once per seed: make()'s, moved.
template <class Test, class Make, class Vary>
const std::vector<Test>& tests_for_seed(const std::string& exercise, Make make, Vary vary)
{
    return once_per_seed<Test>(exercise, [&] {
        return made_or_received<Test>([&] {
            std::vector<Test> tests = make();
            move_for_seed(exercise, tests, vary);
            return tests;
        });
    });
}

// The same, and drawn() added to the list `cases` of the test named `seeded` once the fixed cases
// are moved: cases drawn anew for each student (seed 0 draws some too: a student's own runs meet
// cases that no kit shows).
template <class Test, class Make, class Vary, class List, class Drawn>
const std::vector<Test>& tests_for_seed(const std::string& exercise, Make make, Vary vary, const std::string& seeded,
                                        List Test::*cases, Drawn drawn)
{
    return once_per_seed<Test>(exercise, [&] {
        return made_or_received<Test>([&] {
            std::vector<Test> tests = make();
            move_for_seed(exercise, tests, vary);
            for (Test& test : tests)
                if (test.name == seeded)
                    for (auto const& c : drawn())
                        (test.*cases).push_back(c);
            return tests;
        });
    });
}

}  // namespace grader::cases
