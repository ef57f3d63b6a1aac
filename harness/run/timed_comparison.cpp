#include "timed_comparison.hpp"

#include "batch/content_key.hpp"
#include "observation/timed_protocol.hpp"
#include "process/process.hpp"
#include "run/disk_use.hpp"
#include "run/seconds_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <unistd.h>

namespace grader {

namespace {

constexpr std::size_t answer_cap = std::size_t(256) << 20;
// The student's answers, against the reference's largest so far (its warm-ups come first): an
// answer many times larger is no answer to the same inputs, and held in the grader's memory
// (red team 31: 256 MiB answers, twice over, made the grader hold 570 MB).
constexpr std::size_t times_the_reference = 16, least_answer_cap = std::size_t(16) << 20;
constexpr int answer_pipe_bytes = 1 << 20;  // the most an unprivileged process may ask (pipe-max-size)
constexpr int drawn_rounds_before_giving_up = 3;  // before the early stop of a hopeless program

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0 : values[values.size() / 2];
}

// Why an exchange with one program did not complete.
struct Failure {
    TestRun::Outcome outcome = TestRun::Outcome::error;
    std::string reason;
};

// One of the two programs, and what it sent that was not read yet.
struct Side {
    Child child;
    std::string name;  // "your program", "the reference"
    std::string* output = nullptr;  // where its printed output goes (up to output_cap), or nowhere
    std::size_t output_cap = 0, printed = 0;

    void drain_output()
    {
        char buffer[65536];
        ssize_t const n = read(child.output_fd(), buffer, sizeof buffer);
        if (n <= 0)
            return;
        printed += std::size_t(n);
        if (output && output->size() < output_cap)
            output->append(buffer, std::min(output_cap - output->size(), std::size_t(n)));
    }
};

// The disk the student's program fills (run/disk_use.hpp), read while either program answers:
// a thread of its own may write while the reference's block runs.
struct DiskWatch {
    DiskUse use;
    std::uintmax_t cap_bytes = 0;
    Child* program = nullptr;
    Clock::time_point last = Clock::now();

    std::optional<Failure> check()
    {
        if (!use.watching() || seconds_since(last) < DiskUse::check_every_seconds)
            return std::nullopt;
        last = Clock::now();
        if (use.bytes(program->program_pid()) <= cap_bytes)
            return std::nullopt;
        return Failure{TestRun::Outcome::error, "your program wrote more than " + std::to_string(cap_bytes >> 20) +
                                                    " MiB to disk (the scratch limit) and was stopped"};
    }
};

class Exchange {
public:
    Exchange(Side& side, Side& other, const TimeBounds& bounds, DiskWatch& disk)
        : side_(side), other_(other), bounds_(bounds), disk_(disk)
    {
        cpu_start_ = side.child.cpu_seconds();
        waiting_start_ = side.child.waiting_seconds() + this_thread_waiting_seconds();
        other_cpu_start_ = other.child.cpu_seconds();
    }

    // Sends the command and reads the whole answer, of at most `cap` bytes; nullopt when it came.
    std::optional<Failure> run(const timed::Command& command, std::string& answer, std::size_t cap)
    {
        ssize_t const sent = write(side_.child.command_fd(), &command, sizeof command);
        if (sent != ssize_t(sizeof command))
            return ended("did not take the grader's command");
        std::string size_bytes;
        if (auto failure = receive(sizeof(std::uint64_t), size_bytes))
            return failure;
        std::uint64_t size = 0;
        std::memcpy(&size, size_bytes.data(), sizeof size);
        if (size > cap)
            return Failure{TestRun::Outcome::error,
                           side_.name + " announced an answer of " + std::to_string(size) + " bytes, more than the " +
                               std::to_string(cap) + " it may send (" + std::to_string(times_the_reference) +
                               " times the reference's largest, at least " + std::to_string(least_answer_cap >> 20) +
                               " MiB): far more outputs than the reference's for the same inputs, or not the test program's answer"};
        if (auto failure = receive(std::size_t(size), answer))
            return failure;
        seconds = side_.child.cpu_seconds() - cpu_start_;
        other_seconds = other_.child.cpu_seconds() - other_cpu_start_;
        return std::nullopt;
    }

    double seconds = 0, other_seconds = 0;

private:
    Failure ended(const std::string& what)
    {
        std::optional<ExitStatus> const status = side_.child.try_wait();
        return Failure{TestRun::Outcome::crashed,
                       side_.name + " " + what + (status ? " (" + status->describe() + ")" : "")};
    }

    // Reads `size` bytes into `into`, straight from the pipe and never past them (what follows is
    // the next answer's), its room growing with what came (an answer announced as 256 MiB and never
    // sent costs nothing). The bounds are read from the kernel every few milliseconds, not for each
    // read: a block's megabyte is many reads. What `into` held is written over, not cleared (a
    // string zeroes the room it grows by, and the block's megabytes are then written twice).
    std::optional<Failure> receive(std::size_t size, std::string& into)
    {
        std::size_t filled = 0;
        into.resize(std::min(into.size(), size));
        auto const start = Clock::now();
        auto checked = start - std::chrono::seconds(1);
        while (filled < size) {
            if (seconds_since(checked) >= check_every_seconds) {
                checked = Clock::now();
                if (auto failure = past_a_bound(start))
                    return failure;
            }
            pollfd fds[3] = {{side_.child.observation_fd(), POLLIN, 0},
                             {side_.child.output_fd(), POLLIN, 0},
                             {other_.child.output_fd(), POLLIN, 0}};
            int const ready = poll(fds, 3, 50);
            if (ready < 0 && errno != EINTR)
                return ended("could not be read");
            if (fds[1].revents)
                side_.drain_output();
            if (fds[2].revents)
                other_.drain_output();
            if (side_.output && side_.printed > side_.output_cap)
                return Failure{TestRun::Outcome::error, "printed more than " + std::to_string(side_.output_cap >> 10) +
                                                            " KiB (the output limit) and was stopped"};
            if (fds[0].revents) {
                if (into.size() == filled)  // room as the bytes come, never all that was announced at once
                    into.resize(std::min(size, std::max(2 * filled, std::size_t(1) << 20)));
                ssize_t const n = read(side_.child.observation_fd(), into.data() + filled, into.size() - filled);
                if (n <= 0)
                    return ended("stopped in the middle of a block");
                filled += std::size_t(n);
            }
        }
        return std::nullopt;
    }

    // The bounds of one block, from its CPU time and its wall-clock time since `start`.
    std::optional<Failure> past_a_bound(Clock::time_point start)
    {
        double const cpu = side_.child.cpu_seconds() - cpu_start_, wall = seconds_since(start);
        double const own = wall - (side_.child.waiting_seconds() + this_thread_waiting_seconds() - waiting_start_);
        if (cpu > bounds_.cpu_seconds)
            return Failure{TestRun::Outcome::timeout, "timeout: a block used more than " +
                                                          seconds_text(bounds_.cpu_seconds) + " of CPU time"};
        if (own > bounds_.own_seconds)
            return Failure{TestRun::Outcome::timeout, "timeout: " + side_.name + " did not answer within " +
                                                          seconds_text(own) + ", having used " + seconds_text(cpu) +
                                                          " of CPU time"};
        if (wall > bounds_.wall_seconds)  // CPU time is the machine's load-free measure: only a stall ends here
            return Failure{TestRun::Outcome::timeout, "timeout: " + side_.name + " was stalled for " +
                                                          seconds_text(wall) + " in one block"};
        return disk_.check();
    }

    static constexpr double check_every_seconds = 0.005;

    Side& side_;
    Side& other_;
    TimeBounds const bounds_;
    DiskWatch& disk_;
    double cpu_start_ = 0, waiting_start_ = 0, other_cpu_start_ = 0;
};

// The CPU both programs are timed on: the same one, so that they are timed on the same core,
// whatever the machine does to each of its cores (a virtual machine's host may slow one down and
// count it as the program's time). The last one the grader may use; -1 where none is known.
int shared_cpu()
{
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof allowed, &allowed) != 0)
        return -1;
    for (int cpu = CPU_SETSIZE - 1; cpu >= 0; --cpu)
        if (CPU_ISSET(cpu, &allowed))
            return cpu;
    return -1;
}

// Waits until the kernel can say which process runs each program (under bubblewrap, a moment).
bool programs_known(Side& a, Side& b)
{
    auto const start = Clock::now();
    while (a.child.program_pid() == 0 || b.child.program_pid() == 0) {
        if (seconds_since(start) > 10 || a.child.try_wait() || b.child.try_wait())
            return false;
        usleep(1000);
    }
    return true;
}

}  // namespace

TestRun run_timed_test(const TimedProgram& student, const TimedProgram& reference, const std::string& test,
                       const Limits& limits, const TimedSettings& settings, std::string& output)
{
    TestRun run;
    run.observations.begun = true;
    auto const start = Clock::now();
    if (!student.options.executable_key.empty() && files_key({student.executable}) != student.options.executable_key)
        throw std::runtime_error("the test program " + student.executable.string() + " changed after it was built");
    std::vector<std::string> timed = {"--timed", test};
    int const cpu = shared_cpu();
    auto spawn_options = [&](const TimedProgram& program) {
        std::vector<std::string> arguments = program.options.arguments;
        arguments.insert(arguments.end(), timed.begin(), timed.end());
        SpawnOptions options = test_program_spawn(program.executable, arguments, limits, program.options,
                                                  limits.time_s * 10 + 1);
        return options;
    };
    SpawnOptions const student_options = spawn_options(student);
    Side yours{Child::spawn(student_options), "your program"}, theirs{Child::spawn(spawn_options(reference)), "the reference"};
    run.reference_served = theirs.child.served();
    DiskWatch disk{DiskUse(student.options.confinement.isolation == Isolation::bubblewrap ? std::nullopt : student_options.user,
                           student.options.view.scratch),
                   std::uintmax_t(limits.scratch_mb) << 20, &yours.child};
    for (Side* side : {&yours, &theirs})  // a block's answer in few writes: fewer wake-ups to count
        fcntl(side->child.observation_fd(), F_SETPIPE_SZ, answer_pipe_bytes);
    yours.output = &output;
    yours.output_cap = std::size_t(limits.output_kb) << 10;
    if (!programs_known(yours, theirs)) {
        run.outcome = TestRun::Outcome::crashed;
        run.reason = "before the timed test began: " +
                     (yours.child.try_wait() ? "your program " + yours.child.try_wait()->describe()
                                             : std::string("the grader could not find the programs' processes"));
        return run;
    }

    TimeBounds const bounds = TimeBounds::of(limits.time_s);
    std::random_device entropy;
    std::mt19937_64 draw((std::uint64_t(entropy()) << 32) ^ entropy());
    // the answers' room, kept from one timed test to the next: a fresh buffer's megabytes are page
    // faults as they are first written, most of the grader's cost of reading them (held, the
    // largest answer's size, for the thread's life)
    thread_local std::string answer, reference_answer;  // when the reference goes first: its outputs, until the sample is chosen
    std::vector<std::string_view> records;
    auto fail = [&](const Failure& failure, const std::string& when) {
        run.outcome = failure.outcome;
        run.reason = failure.reason + " (" + when + ")";
        return run;
    };
    // one block of one program; the answer stays in `answer`
    std::size_t largest_reference_answer = 0;
    auto block = [&](Side& side, Side& other, std::uint64_t seed, std::uint32_t count, double& seconds,
                     double& other_seconds) -> std::optional<Failure> {
        Exchange exchange(side, other, bounds, disk);
        bool const student = &side == &yours;
        std::size_t const cap =
            student ? std::min(answer_cap, std::max(least_answer_cap, times_the_reference * largest_reference_answer))
                    : answer_cap;
        if (auto failure = exchange.run({seed, count, 0}, answer, cap))
            return failure;
        if (!student)
            largest_reference_answer = std::max(largest_reference_answer, answer.size());
        if (!timed::split_records(answer, count, records))
            return Failure{TestRun::Outcome::error, side.name + "'s answer is not " + std::to_string(count) +
                                                        " outputs, one for each input: it is not the test program's"};
        seconds = exchange.seconds;
        other_seconds = exchange.other_seconds;
        return std::nullopt;
    };

    // A block's seed is fresh, its lowest bit alternating from round to round: an exercise that
    // times two functions in blocks of their own draws which from it (normals: vertex_normals,
    // one_ring), and gets as many blocks of each, and two warm-ups of each.
    auto seed_of_round = [&](int round) { return (draw() & ~std::uint64_t(1)) | std::uint64_t(round & 1); };
    // The block the student's program did not finish in time, for the judge's message: its inputs, the CPU
    // time it had used, and the reference's fastest block of the same kind (the seed's lowest bit).
    double fastest_reference[2] = {0, 0};
    auto reference_took = [&](std::uint64_t seed, double seconds) {
        double& fastest = fastest_reference[seed & 1];
        fastest = fastest == 0 ? seconds : std::min(fastest, seconds);
    };
    auto unfinished = [&](std::uint64_t seed, std::uint32_t count) {
        TimedBlock block;
        block.seed = seed;
        block.count = count;
        block.student_seconds = bounds.cpu_seconds;
        block.reference_seconds = fastest_reference[seed & 1];
        run.unfinished = block;
    };

    // warm up at the blocks' size, the reference's first: the first blocks of each program pay for
    // its buffers and pages (and a GL program's, for compiling its shaders at the first draw)
    std::uint32_t const count = settings.inputs_per_block;
    auto warm_up = [&](int blocks_of_each_kind) -> std::optional<Failure> {
        double a = 0, b = 0;
        std::vector<std::uint64_t> seeds;
        for (int k = 0; k < 2 * blocks_of_each_kind; ++k)
            seeds.push_back(seed_of_round(k));
        for (std::uint64_t seed : seeds) {
            if (auto failure = block(theirs, yours, seed, count, a, b))
                return failure;
            reference_took(seed, a);
        }
        for (std::uint64_t seed : seeds)
            if (auto failure = block(yours, theirs, seed, count, a, b)) {
                if (failure->outcome == TestRun::Outcome::timeout)
                    unfinished(seed, count);
                return failure;
            }
        return std::nullopt;
    };
    if (auto failure = warm_up(2))  // where they started
        return fail(*failure, "warming up");
    FileLock const turn = settings.take_turn ? settings.take_turn() : FileLock();
    if (cpu >= 0)
        for (Side* side : {&theirs, &yours})
            if (!side->child.run_only_on(cpu))
                return fail(Failure{side->child.try_wait() ? TestRun::Outcome::crashed : TestRun::Outcome::error,
                                    side->name + (side->child.try_wait() ? " ended (" + side->child.try_wait()->describe() + ")"
                                                                         : " could not be moved to the CPU it is timed on")},
                            "warming up");
    if (auto failure = warm_up(1))  // on the CPU they are timed on, their caches its
        return fail(*failure, "warming up");

    std::vector<double> ratios;
    for (int round = 0; int(run.blocks.size()) < settings.rounds; ++round) {
        TimedBlock timed_block;
        timed_block.seed = seed_of_round(round);
        timed_block.count = count;
        bool const yours_first = round % 2 == 0;  // the order alternates: neither gains from going first
        std::set<std::uint32_t> chosen;  // chosen after the student's block
        for (int k = 0; k < 2; ++k) {
            bool const student_turn = (k == 0) == yours_first;
            double seconds = 0, other_seconds = 0;
            if (auto failure = block(student_turn ? yours : theirs, student_turn ? theirs : yours, timed_block.seed,
                                     count, seconds, other_seconds)) {
                if (student_turn && failure->outcome == TestRun::Outcome::timeout)
                    unfinished(timed_block.seed, count);
                return fail(*failure, "block " + std::to_string(run.blocks.size() + 1));
            }
            if (student_turn) {
                timed_block.student_seconds = seconds;
                while (int(chosen.size()) < std::min<int>(settings.sample, int(count)))
                    chosen.insert(std::uint32_t(draw() % count));
                for (std::uint32_t index : chosen)
                    timed_block.sample[index] = std::string(records[index]);
                if (!yours_first && timed::split_records(reference_answer, count, records))
                    for (std::uint32_t index : chosen)
                        timed_block.reference_sample[index] = std::string(records[index]);
            } else {
                timed_block.reference_seconds = seconds;
                timed_block.student_idle_seconds = other_seconds;
                reference_took(timed_block.seed, seconds);
                if (yours_first)
                    for (std::uint32_t index : chosen)
                        timed_block.reference_sample[index] = std::string(records[index]);
                else
                    reference_answer.swap(answer);  // each buffer kept for the next rounds
            }
        }
        ratios.push_back(timed_block.student_seconds / std::max(timed_block.reference_seconds, 1e-9));
        run.blocks.push_back(std::move(timed_block));
        if (settings.wrong_answers && settings.wrong_answers(run.blocks.back()))
            break;  // wrong: the judge scores nothing, whatever the blocks after it
        if (int(ratios.size()) == drawn_rounds_before_giving_up && median(ratios) > settings.hopeless_ratio)
            break;  // hopeless: the judge scores what was measured
        if (settings.settled && int(run.blocks.size()) == settings.settle_after_rounds && settings.settled(run.blocks)) {
            run.settled_early = true;
            break;
        }
    }
    for (Side* side : {&yours, &theirs}) {
        timed::Command const stop{0, 0, 1};
        [[maybe_unused]] ssize_t const sent = write(side->child.command_fd(), &stop, sizeof stop);
    }
    for (Side* side : {&yours, &theirs}) {
        auto const stopping = Clock::now();
        while (!side->child.try_wait() && seconds_since(stopping) < 1)
            usleep(1000);
    }
    run.outcome = TestRun::Outcome::completed;
    run.observations.ended = true;
    for (TimedBlock const& timed_block : run.blocks)
        run.seconds += timed_block.student_seconds;
    run.wall_seconds = seconds_since(start);
    return run;
}

}  // namespace grader
