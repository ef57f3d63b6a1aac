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

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace grader::cases {

void set_seed(std::uint64_t seed);  // before the first tests() call of the process
std::uint64_t seed();
std::uint64_t seed_of(const std::string& text);  // FNV-1a; "" gives 0

// The draws of one test: independent of the other tests' draws.
class Draw {
public:
    explicit Draw(const std::string& test);
    double uniform(double low, double high);
    int integer(int low, int high);  // low to high, both included
    std::uint64_t next();

private:
    std::uint64_t state_;
};

// What build() gives, made once per seed and kept (the catalog asks before the grader has set
// the student's). One store per instantiation: each case file's own.
template <class Test, class Build>
const std::vector<Test>& once_per_seed(Build build)
{
    static std::mutex made_lock;
    static std::map<std::uint64_t, std::vector<Test>> made;
    std::lock_guard<std::mutex> const hold(made_lock);
    auto [it, is_new] = made.try_emplace(seed());
    if (is_new)
        it->second = build();
    return it->second;
}

// The tests of a case file, made once per seed: make() gives the fixed cases, drawn() those
// added to the list `cases` of the test named `seeded` (Test::cases when not given).
template <class Test, class List, class Make, class Drawn>
const std::vector<Test>& tests_for_seed(Make make, const std::string& seeded, List Test::*cases, Drawn drawn)
{
    return once_per_seed<Test>([&] {
        std::vector<Test> tests = make();
        for (Test& test : tests)
            if (test.name == seeded)
                for (auto const& c : drawn())
                    (test.*cases).push_back(c);
        return tests;
    });
}

template <class Test, class Make, class Drawn>
const std::vector<Test>& tests_for_seed(Make make, const std::string& seeded, Drawn drawn)
{
    return tests_for_seed<Test>(make, seeded, &Test::cases, drawn);
}

// The render tests of a case file, made once per seed. Seed 0 keeps make()'s scenes, those of the
// committed reference_images/ (a student kit grades against them). Any other seed moves every
// scene by a small amount, vary(test, draw) with draw = Draw(exercise.test), so that an image
// replayed from reference_images/ is wrong; the exercise lists its renders among its seeded
// tests, and the reference renders the moved scenes again at grading time.
template <class Test, class Make, class Vary>
const std::vector<Test>& renders_for_seed(const std::string& exercise, Make make, Vary vary)
{
    return once_per_seed<Test>([&] {
        std::vector<Test> tests = make();
        if (seed() != 0)
            for (Test& test : tests) {
                Draw draw(exercise + "." + test.name);
                vary(test, draw);
            }
        return tests;
    });
}

}  // namespace grader::cases
