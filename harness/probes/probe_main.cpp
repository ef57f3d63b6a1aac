// The test program's main: probe [--write-to FILE] [--seed=N | --cases=FILE] [--write-cases=FILE]
// [--NAME=VALUE...] (--all | TEST...)
// Observations go to file descriptor 3 (the grader's pipe) or to FILE. The cases are drawn from
// the seed, or read from FILE, where the reference's program wrote them with --write-cases
// (cases/sent_cases.hpp). Other options --NAME=VALUE are for the exercise's probe (probe::option). probe --timed TEST serves a timed test instead
// (observation/timed_protocol.hpp). probe --serve-runs forks a run of itself for each request on
// the socket it is given (probes/run_server.hpp).
#include "probe.hpp"
#include "run_server.hpp"

#include "cases/seed.hpp"
#include "cases/sent_cases.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <map>

#include <fcntl.h>
#include <unistd.h>

namespace {
std::map<std::string, std::string> options;
}

std::string grader::probe::option(const std::string& name, const std::string& fallback)
{
    auto const it = options.find(name);
    return it == options.end() ? fallback : it->second;
}

__attribute__((weak)) void grader::probe::serve_timed(const std::string& test, timed::Server&)
{
    throw std::runtime_error("this exercise has no timed test " + test);
}

namespace {

int run_probe(int argc, char** argv)
{
    int fd = 3;
    std::vector<std::string> tests;
    std::string timed;
    for (int k = 1; k < argc; ++k) {
        if (std::strcmp(argv[k], "--timed") == 0 && k + 1 < argc) {
            timed = argv[++k];
        } else if (std::strcmp(argv[k], "--write-to") == 0 && k + 1 < argc) {
            fd = open(argv[++k], O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
            if (fd < 0) {
                std::perror(argv[k]);
                return 2;
            }
        } else if (std::strcmp(argv[k], "--all") == 0) {
            tests = grader::probe::all_tests();
        } else if (std::strncmp(argv[k], "--", 2) == 0 && std::strchr(argv[k], '=')) {
            std::string const text = argv[k] + 2;
            options[text.substr(0, text.find('='))] = text.substr(text.find('=') + 1);
        } else {
            tests.emplace_back(argv[k]);
        }
    }

    // before any test's cases are made
    try {
        if (auto const seed = options.find("seed"); seed != options.end())
            grader::cases::set_seed(std::stoull(seed->second));
        if (auto const cases = options.find("cases"); cases != options.end())
            grader::cases::receive_cases(cases->second);
    } catch (std::exception const& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    std::string const write_cases = grader::probe::option("write-cases");
    if (!write_cases.empty())
        grader::cases::record_cases();

    if (!timed.empty()) {
        grader::timed::Server server(4, 3);
        try {
            grader::probe::serve_timed(timed, server);
        } catch (std::exception const& e) {
            std::fprintf(stderr, "%s\n", e.what());
            return 1;
        }
        return 0;
    }

    grader::ObservationWriter out(fd);
    for (std::string const& test : tests) {
        out.begin(test);
        try {
            grader::probe::run_test(test, out);
        } catch (std::bad_alloc const&) {
            out.error("ran out of memory (std::bad_alloc)");
        } catch (std::exception const& e) {
            out.error(std::string("threw an exception: ") + e.what());
        } catch (...) {
            out.error("threw an exception that is not a std::exception");
        }
        out.end(test);
    }
    if (!write_cases.empty()) {
        try {
            grader::probe::all_tests();  // every list of the exercise made, and kept
            grader::cases::write_recorded_cases(write_cases);
        } catch (std::exception const& e) {
            std::fprintf(stderr, "%s\n", e.what());
            return 1;
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 2 && std::strcmp(argv[1], "--serve-runs") == 0)
        return grader::probe::serve_runs(3, run_probe);
    return run_probe(argc, argv);
}
