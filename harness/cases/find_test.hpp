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

template <class Test>
std::vector<std::string> test_names(const std::vector<Test>& tests)
{
    std::vector<std::string> names;
    for (Test const& test : tests)
        names.push_back(test.name);
    return names;
}

}  // namespace grader::cases
