// grader batch's servers of the references' runs (batch/reference_servers.hpp, probes/run_server.hpp):
// a run forked from its server gives what a program of its own gives, bit for bit, is the
// server's child, ends, prints and is killed as a spawned one; without its server (none there,
// gone, another program's) it is a program of the grader's own; and the server answers nobody
// but the grader's user.
#include "batch/reference_servers.hpp"
#include "catalog/catalog.hpp"
#include "process/process.hpp"
#include "process/served_run_wire.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"
#include "run/timed_comparison.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grader {
namespace {

namespace fs = std::filesystem;

const RubricExercise& rubric_exercise(const Rubric& rubric, const std::string& name)
{
    for (RubricExercise const& e : rubric.exercises)
        if (e.name == name)
            return e;
    throw std::runtime_error("no exercise " + name + " in grader.json");
}

std::vector<std::string> untimed_tests(const RubricExercise& exercise)
{
    std::vector<std::string> tests;
    for (RubricTest const& test : exercise.tests)
        if (!test.timed)
            tests.push_back(test.name);
    return tests;
}

// The reference's run under a seed, as grade_submission's redraw_reference makes it.
RunOptions reference_options(const std::string& exercise, const fs::path& scratch)
{
    RunOptions options;
    options.arguments = {"--seed=912837465"};
    if (!find_exercise(exercise)->shader_files.empty())
        options.arguments.push_back("--shaders=" + testing::toolchain().exercises.at(exercise).reference_shaders.string());
    options.environment = faulting_in_libraries(graphics_environment(), testing::toolchain().loader_audit);
    options.view.scratch = scratch;
    return options;
}

pid_t parent_of(pid_t pid)
{
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    std::size_t const after_name = text.rfind(')');
    if (after_name == std::string::npos)
        return 0;
    char state = 0;
    int parent = 0;
    return std::sscanf(text.c_str() + after_name + 1, " %c %d", &state, &parent) == 2 ? pid_t(parent) : 0;
}

fs::path program_of(pid_t pid)
{
    std::error_code ignored;
    return fs::read_symlink("/proc/" + std::to_string(pid) + "/exe", ignored);
}

// A run that waits until it is killed: its observations go to a FIFO that nobody reads.
SpawnOptions waiting_run(const fs::path& program, const fs::path& folder, const fs::path& server)
{
    fs::path const fifo = folder / "nobody-reads";
    fs::remove(fifo);
    EXPECT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    RunOptions options;
    options.view.scratch = folder / "scratch";
    options.server = server;
    return test_program_spawn(program, {"--write-to", fifo.string(), "--all"}, Limits{}, options, 30);
}

TEST(ServedRuns, AReferenceRunForkedFromItsServerGivesWhatAProgramOfItsOwnGives)
{
    Rubric const rubric = load_rubric(testing::repository() / "grader.json");
    std::vector<std::string> const exercises = {"phong", "uv_grid"};  // a GLSL exercise, a C++ one that renders
    ReferenceServers const servers(testing::toolchain(), exercises);
    ASSERT_EQ(servers.size(), 2u);
    EXPECT_EQ(fs::status(servers.folder()).permissions() & fs::perms::all, fs::perms::owner_all)
        << "the servers' folder is the grader's alone";
    fs::path const folder = testing::fresh_folder("served-runs");
    for (std::string const& name : exercises) {
        RubricExercise const& exercise = rubric_exercise(rubric, name);
        std::vector<std::string> const tests = untimed_tests(exercise);
        fs::path const program = testing::toolchain().exercises.at(name).reference_program;
        std::string values[2];
        for (int served = 0; served < 2; ++served) {
            RunOptions options = reference_options(name, folder / name / "scratch");
            if (served)
                options.server = reference_server_socket(servers.folder(), name);
            ProgramRun const run = run_test_program(program, tests, exercise.limits, options);
            std::map<std::string, std::map<int, nlohmann::json>> seen;
            for (std::string const& test : tests) {
                ASSERT_TRUE(run.tests.count(test)) << name << " " << test << "\n" << run.output;
                ASSERT_EQ(run.tests.at(test).outcome, TestRun::Outcome::completed)
                    << name << " " << test << ": " << run.tests.at(test).reason << "\n" << run.output;
                seen[test] = run.tests.at(test).observations.values;
            }
            EXPECT_EQ(run.starts, 1) << run.output;
            EXPECT_EQ(run.served_starts, served) << run.output;
            values[served] = nlohmann::json(seen).dump();
        }
        EXPECT_FALSE(values[0].empty());
        EXPECT_EQ(values[0], values[1]) << name << ": every value and pixel the same, bit for bit";
    }
    fs::remove_all(folder);
}

TEST(ServedRuns, AServedRunIsItsServersChildAndEndsAsASpawnedOneDoes)
{
    ReferenceServers const servers(testing::toolchain(), {"normals"});
    ASSERT_EQ(servers.size(), 1u);
    fs::path const program = testing::toolchain().exercises.at("normals").reference_program;
    fs::path const socket = reference_server_socket(servers.folder(), "normals");
    fs::path const folder = testing::fresh_folder("served-child");

    {  // killed: by its server, which reports the signal
        Child child = Child::spawn(waiting_run(program, folder, socket));
        pid_t const parent = parent_of(child.pid());
        EXPECT_NE(parent, getpid()) << "forked by its server, not started by the grader";
        EXPECT_EQ(fs::canonical(program_of(parent)), fs::canonical(program)) << "its server: the reference's program";
        EXPECT_EQ(fs::canonical(program_of(child.pid())), fs::canonical(program));
        fs::path const cwd = "/proc/" + std::to_string(child.pid()) + "/cwd";
        for (int k = 0; k < 500 && fs::read_symlink(cwd) != folder / "scratch"; ++k)  // once it has begun
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        EXPECT_EQ(fs::read_symlink(cwd), folder / "scratch") << "in the folder it was sent";
        EXPECT_FALSE(child.try_wait()) << "it waits for a reader of its FIFO";
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        EXPECT_FALSE(child.try_wait());
        child.kill_group();
        ExitStatus const status = child.wait();
        EXPECT_TRUE(status.signaled);
        EXPECT_EQ(status.code, SIGKILL) << status.describe();
    }
    {  // ends by itself: its exit code, and what it printed on its stderr, through the grader's pipe
        RunOptions options;
        options.view.scratch = folder / "scratch";
        options.server = socket;
        SpawnOptions const spawn = test_program_spawn(program, {"--cases=" + (folder / "none.cbor").string()}, Limits{},
                                                      options, 30);
        Child child = Child::spawn(spawn);
        EXPECT_NE(parent_of(child.pid()), getpid());
        std::string output;
        char buffer[4096];
        for (ssize_t n; (n = read(child.output_fd(), buffer, sizeof buffer)) > 0;)
            output.append(buffer, std::size_t(n));
        ExitStatus const status = child.wait();
        EXPECT_FALSE(status.signaled) << status.describe();
        EXPECT_EQ(status.code, 2) << output;
        EXPECT_NE(output.find("none.cbor"), std::string::npos) << output;
    }
    {  // in the folder and with the environment it was sent (Mesa's EGL reads EGL_LOG_LEVEL as it logs)
        RunOptions options = reference_options("normals", folder / "its-own-scratch");
        options.environment.push_back("EGL_LOG_LEVEL=debug");
        options.server = socket;
        Rubric const rubric = load_rubric(testing::repository() / "grader.json");
        RubricExercise const& exercise = rubric_exercise(rubric, "normals");
        std::vector<std::string> const tests = untimed_tests(exercise);
        ProgramRun const run = run_test_program(program, tests, exercise.limits, options);
        EXPECT_EQ(run.served_starts, 1);
        EXPECT_NE(run.output.find("libEGL debug"), std::string::npos) << run.output;
    }
    {  // the grader gone (its Child destroyed): the run is killed
        pid_t pid = 0;
        {
            Child child = Child::spawn(waiting_run(program, folder, socket));
            pid = child.pid();
            EXPECT_TRUE(fs::exists("/proc/" + std::to_string(pid)));
        }
        bool gone = false;
        for (int k = 0; k < 200 && !gone; ++k) {
            gone = !fs::exists("/proc/" + std::to_string(pid));
            if (!gone)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        EXPECT_TRUE(gone) << "the run of a Child destroyed is killed and reaped by its server";
    }
    fs::remove_all(folder);
}

TEST(ServedRuns, WithoutItsServerARunIsAProgramOfTheGradersOwn)
{
    fs::path const folder = testing::fresh_folder("unserved");
    fs::path const normals = testing::toolchain().exercises.at("normals").reference_program;
    fs::path const phong = testing::toolchain().exercises.at("phong").reference_program;
    {  // no server there
        Child child = Child::spawn(waiting_run(normals, folder, folder / "no-such.socket"));
        EXPECT_EQ(parent_of(child.pid()), getpid());
    }
    {  // a server of another program: it refuses, and the grader starts the program
        ReferenceServers const servers(testing::toolchain(), {"normals"});
        Child child = Child::spawn(waiting_run(phong, folder, reference_server_socket(servers.folder(), "normals")));
        EXPECT_EQ(parent_of(child.pid()), getpid());
        EXPECT_EQ(fs::canonical(program_of(child.pid())), fs::canonical(phong));
    }
    pid_t server = 0;
    fs::path socket;
    {  // a server gone: connections refused, the program started
        auto servers = std::make_unique<ReferenceServers>(testing::toolchain(), std::vector<std::string>{"normals"});
        socket = reference_server_socket(servers->folder(), "normals");
        {
            Child child = Child::spawn(waiting_run(normals, folder, socket));
            server = parent_of(child.pid());
        }
        ASSERT_NE(server, getpid());
        kill(server, SIGKILL);
        for (int k = 0; k < 200 && parent_of(server) == getpid() && fs::exists("/proc/" + std::to_string(server)); ++k) {
            std::ifstream stat("/proc/" + std::to_string(server) + "/stat");
            std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
            if (text.find(") Z") != std::string::npos)
                break;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        Child child = Child::spawn(waiting_run(normals, folder, socket));
        EXPECT_EQ(parent_of(child.pid()), getpid());
        RunOptions options = reference_options("normals", folder / "scratch");
        options.server = socket;
        Rubric const rubric = load_rubric(testing::repository() / "grader.json");
        RubricExercise const& exercise = rubric_exercise(rubric, "normals");
        ProgramRun const run = run_test_program(normals, untimed_tests(exercise), exercise.limits, options);
        for (auto const& [test, result] : run.tests)
            EXPECT_EQ(result.outcome, TestRun::Outcome::completed) << test << ": " << result.reason;
    }
    fs::remove_all(folder);
}

// parallax's timed reference (its program with the reference's shaders, timed against the
// student's same program) has a server of its own, started as a timed program is (no audit
// module, no tunables); a timed test's reference forked from it is timed as a program of its own
// is: the same code on both sides comes out the same speed, whichever way the reference started.
TEST(ServedRuns, ATimedReferenceForkedFromItsServerIsTimedAsAProgramOfItsOwn)
{
    Rubric const rubric = load_rubric(testing::repository() / "grader.json");
    ReferenceServers const servers(testing::toolchain(), {"parallax", "phong"});
    ASSERT_EQ(servers.size(), 3u) << servers.described() << "\n(parallax's two, phong's one: its tests are untimed)";
    ExerciseToolchain const& tools = testing::toolchain().exercises.at("parallax");
    EXPECT_TRUE(has_a_timed_reference_server(*find_exercise("parallax"), tools));
    EXPECT_FALSE(has_a_timed_reference_server(*find_exercise("normals"), testing::toolchain().exercises.at("normals")))
        << "normals' timed reference is a C++ program of its own, which opens no GL context";
    fs::path const folder = testing::fresh_folder("served-timed");
    RubricExercise const& exercise = rubric_exercise(rubric, "parallax");
    auto const timed = std::find_if(exercise.tests.begin(), exercise.tests.end(), [](const RubricTest& t) { return t.timed; });
    ASSERT_NE(timed, exercise.tests.end());
    auto program = [&](const std::string& scratch) {
        TimedProgram side{tools.timed_reference_program, {}};
        side.options.arguments = {"--shaders=" + tools.reference_shaders.string()};
        side.options.environment = drawn_in_its_own_thread(graphics_environment());
        side.options.view.scratch = folder / scratch;
        return side;
    };
    for (int served = 0; served < 2; ++served) {
        TimedProgram const student = program("student");
        TimedProgram reference = program("reference");
        if (served)
            reference.options.server = timed_reference_server_socket(servers.folder(), "parallax");
        TimedSettings settings;
        settings.rounds = 8;
        std::string output;
        TestRun const run = run_timed_test(student, reference, timed->name, exercise.limits, settings, output);
        ASSERT_EQ(run.outcome, TestRun::Outcome::completed) << run.reason << "\n" << output;
        EXPECT_EQ(run.reference_served, bool(served));
        ASSERT_EQ(run.blocks.size(), 8u);
        std::vector<double> ratios;
        for (TimedBlock const& block : run.blocks) {
            ratios.push_back(block.student_seconds / block.reference_seconds);
            EXPECT_EQ(block.sample, block.reference_sample) << "the same frame, pixel for pixel";
        }
        std::sort(ratios.begin(), ratios.end());
        double const median = ratios[ratios.size() / 2];
        EXPECT_GT(median, 0.5) << (served ? "served" : "spawned");  // the same code on both sides: about 1
        EXPECT_LT(median, 2.0) << (served ? "served" : "spawned");
    }
    fs::remove_all(folder);
}

// A server that cannot start (here its socket's path too long for a socket's address: a long
// TMPDIR) is said, and every run is a program of its own.
TEST(ServedRuns, AServerThatCannotStartIsSaid)
{
    fs::path const deep = testing::fresh_folder(std::string(120, 'd'));
    char const* const before = std::getenv("TMPDIR");
    std::string const kept = before ? before : "";
    setenv("TMPDIR", deep.c_str(), 1);
    ReferenceServers const servers(testing::toolchain(), {"normals", "bresenham", "matrices"});
    if (before)
        setenv("TMPDIR", kept.c_str(), 1);
    else
        unsetenv("TMPDIR");
    EXPECT_EQ(servers.size(), 0u);
    ASSERT_EQ(servers.problems().size(), 1u) << "normals' (bresenham and matrices open no GL context: they have none)";
    EXPECT_NE(servers.problems()[0].find("normals: its socket's path"), std::string::npos) << servers.problems()[0];
    EXPECT_NE(servers.problems()[0].find("too long"), std::string::npos) << servers.problems()[0];
    EXPECT_NE(servers.described().find("each a program of its own: no server could start normals:"), std::string::npos)
        << servers.described();
    fs::remove_all(deep);
}

// Another user's request (here as the sandbox's nobody, through a socket in a folder anyone may
// enter: the batch's folder alone would stop it): the server closes the connection unanswered.
TEST(ServedRuns, AServerAnswersTheGradersUserOnly)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "root only (becoming another user)";
    fs::path const folder = testing::fresh_folder("open-server");
    fs::permissions(folder, fs::perms::all);
    fs::path const socket = folder / "normals.socket";
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strcpy(address.sun_path, socket.c_str());
    int const listening = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    ASSERT_EQ(bind(listening, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(listen(listening, 4), 0);
    chmod(socket.c_str(), 0777);
    SpawnOptions options;
    options.argv = {testing::toolchain().exercises.at("normals").reference_program.string(), "--serve-runs"};
    options.environment = minimal_environment();
    options.pass = {{listening, 3}};
    Child server = Child::spawn(options);
    close(listening);

    served_run::Request request;
    request.argument_count = 1;
    std::string bytes(reinterpret_cast<char*>(&request), sizeof request);
    bytes += options.argv[0] + std::string(1, '\0') + std::string(1, '\0');
    pid_t const other = fork();
    if (other == 0) {
        if (setgid(65534) != 0 || setuid(65534) != 0)
            _exit(3);
        int const fd = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
        if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0)
            _exit(4);
        send(fd, bytes.data(), bytes.size(), 0);
        pollfd ready{fd, POLLIN, 0};
        if (poll(&ready, 1, 10000) != 1)
            _exit(5);
        served_run::Started started;
        ssize_t const n = recv(fd, &started, sizeof started, 0);
        _exit(n == ssize_t(sizeof started) ? 6 : 0);  // closed (or reset: its request unread), nothing said
    }
    int status = 0;
    ASSERT_EQ(waitpid(other, &status, 0), other);
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "3, 4: could not become nobody or connect; 5: no answer; 6: answered";
    fs::remove_all(folder);
}

}  // namespace
}  // namespace grader
