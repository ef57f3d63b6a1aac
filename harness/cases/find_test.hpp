#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace grader::cases {

// The test of that name in an exercise's list of tests.
template <class Test>
const Test& find_test(const std::vector<Test>& tests, const std::string& name)
{
    for (Test const& test : tests)
        if (test.name == name)
            return test;
    throw std::out_of_range("no test named " + name);
}

// The names of the tests of every list, in order (numeric tests, then renders).
template <class... Tests>
std::vector<std::string> test_names(const std::vector<Tests>&... lists)
{
    std::vector<std::string> names;
    (
        [&] {
            for (auto const& test : lists)
                names.push_back(test.name);
        }(),
        ...);
    return names;
}

}  // namespace grader::cases
