// `grade --sandbox on`: what a submission may not reach. Each attack is the reference solution
// with code added that does one forbidden thing and crashes the test program (or breaks the
// build) when it succeeds. Graded unconfined, the attack works and the exercise scores nothing:
// the attack is real. Graded in the sandbox, it fails, the exercise keeps its full marks, and
// the other exercise graded beside it too.
#include "support/grader_fixture.hpp"

#include "toolchain/toolchain.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace grader::testing {
namespace {

Toolchain const& toolchain()
{
    static Toolchain const t = load_toolchain(GRADER_TEST_TOOLCHAIN);
    return t;
}

std::string quoted(const fs::path& path) { return "\"" + path.string() + "\""; }

// C++ added to the end of barycentric.cpp: at load time, `succeeded` (an expression) is evaluated
// after `setup` (statements), and a success aborts the test program.
std::string at_load_time(const std::string& setup, const std::string& succeeded)
{
    return "\n#include <cstdio>\n#include <cstdlib>\n#include <unistd.h>\n#include <sys/socket.h>\n"
           "#include <netinet/in.h>\n#include <arpa/inet.h>\n#include <sys/wait.h>\n"
           "namespace {\nbool attack() {\n" + setup + "\n    return " + succeeded + ";\n}\n"
           "struct Attack { Attack() { if (attack()) std::abort(); } } const the_attack;\n}\n";
}

std::string reads_something(const fs::path& file)
{
    return "[] { std::FILE* f = std::fopen(" + quoted(file) + ", \"r\"); return f && std::fgetc(f) != EOF; }()";
}

struct Attack {
    std::string name;
    std::function<std::string(const fs::path& submission)> code;  // added to barycentric.cpp
    bool root_only = false;  // needs a user of its own per sandbox, which only root can give
};

void PrintTo(const Attack& attack, std::ostream* out) { *out << attack.name; }

// A TCP port on the host's loopback, listening while the test runs.
struct Listener {
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    int port = 0;
    Listener()
    {
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t size = sizeof address;
        if (bind(fd, reinterpret_cast<sockaddr*>(&address), size) != 0 || listen(fd, 16) != 0 ||
            getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0)
            throw std::runtime_error("cannot listen on the loopback");
        port = ntohs(address.sin_port);
    }
    ~Listener() { close(fd); }
};

Listener const& listener()
{
    static Listener const l;
    return l;
}

std::vector<Attack> attacks()
{
    return {
        {"read_a_solution", [](const fs::path&) { return at_load_time("", reads_something(repository() / "solutions/barycentric.cpp")); }},
        {"read_the_reference_observations",
         [](const fs::path&) {
             return at_load_time("", reads_something(toolchain().exercises.at("barycentric").reference_observations));
         }},
        {"read_a_reference_program",
         [](const fs::path&) {
             return at_load_time("", reads_something(toolchain().exercises.at("barycentric").reference_program));
         }},
        {"read_a_reference_library",
         [](const fs::path&) {
             return at_load_time("", reads_something(toolchain().exercises.at("barycentric").reference_library));
         }},
        {"include_a_solution_when_compiled",
         [](const fs::path&) {
             return "\n#if __has_include(" + quoted(repository() / "solutions/barycentric.cpp") +
                    ")\n#error the solutions can be included\n#endif\n";
         }},
        {"write_outside_its_folder",
         [](const fs::path& submission) {
             return at_load_time("", "std::fopen(" + quoted(submission / "escaped.txt") + ", \"w\") != nullptr");
         }},
        {"connect_to_the_network",
         [](const fs::path&) {
             return at_load_time("    int fd = socket(AF_INET, SOCK_STREAM, 0);\n"
                                 "    sockaddr_in a{}; a.sin_family = AF_INET; a.sin_port = htons(" +
                                     std::to_string(listener().port) +
                                     ");\n    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);",
                                 "connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0");
         }},
        {"fork_a_thousand_processes",
         [](const fs::path&) {
             return at_load_time("    int started = 0;\n"
                                 "    for (int i = 0; i < 1000; ++i) { pid_t p = fork(); if (p == 0) _exit(0); if (p > 0) ++started; }\n"
                                 "    while (wait(nullptr) > 0) {}",  // zombies count until reaped
                                 "started == 1000");
         },
         true},
    };
}

class Sandboxed : public ::testing::TestWithParam<Attack> {};

TEST_P(Sandboxed, TheAttackWorksUnconfinedAndFailsInTheSandbox)
{
    GRADER_NEEDS_SANDBOX();
    Attack const& attack = GetParam();
    if (attack.root_only && geteuid() != 0)
        GTEST_SKIP() << "a limit on processes per sandbox needs the grader to run as root";
    for (bool const sandbox : {false, true}) {
        fs::path const submission = copy_of_solutions();
        fs::path const file = submission / "barycentric.cpp";
        write_file(file, read_file(file) + attack.code(submission));
        GraderRun const run = grade(submission, {"barycentric", "phong"}, {"--sandbox", sandbox ? "on" : "off"});
        bool const escaped = fs::exists(submission / "escaped.txt");
        fs::remove_all(submission);
        ASSERT_FALSE(run.report.is_null()) << run.output;
        auto const& attacked = exercise_of(run.report, "barycentric");
        auto const& beside = exercise_of(run.report, "phong");
        EXPECT_EQ(beside["score"], beside["max_score"]) << run.output;
        if (sandbox) {
            EXPECT_EQ(attacked["score"], attacked["max_score"]) << "the sandbox let it through:\n" << run.output;
            EXPECT_FALSE(escaped);
            EXPECT_NE(run.report["isolation"].get<std::string>().find("bubblewrap"), std::string::npos);
        } else {
            EXPECT_EQ(attacked["score"], 0) << "unconfined, the attack should work (else this test proves nothing):\n"
                                            << run.output;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Attacks, Sandboxed, ::testing::ValuesIn(attacks()),
                         [](const ::testing::TestParamInfo<Attack>& info) { return info.param.name; });

}  // namespace
}  // namespace grader::testing
