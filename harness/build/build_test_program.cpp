#include "build_test_program.hpp"

#include "build/build_cache.hpp"

#include "batch/content_key.hpp"
#include "build/handed_in_file.hpp"
#include "files/text_files.hpp"
#include "files/whole_file.hpp"
#include "process/process.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <ctime>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grader {

namespace {

namespace fs = std::filesystem;

constexpr double compile_wall_seconds = 60;
// When every compile happens, as the file knows it (__DATE__, __TIME__, __TIMESTAMP__): an object
// is made of its file's bytes, not of the minute it was compiled in (red team 28: a file right
// only before a deadline, kept right in the cache).
constexpr std::time_t compile_time = 946684800;  // 2000-01-01 00:00 UTC
constexpr std::size_t compiler_memory = std::size_t(2) << 30;
constexpr std::size_t compiler_output_cap = 256 << 10;
constexpr std::size_t log_cap = 16 << 10;
constexpr std::size_t compiler_scratch = std::size_t(256) << 20;  // its temporary files
// each file the compiler writes (an object, the test program: under 1 MiB for every exercise), and
// so the disk a build takes: red team 10's `.fill 250000000` wrote 478 MB to the host's disk
constexpr std::size_t object_size_cap = std::size_t(32) << 20;

// The compiler and the linker, run by the shell's `script`, in the build folder, the only one
// they may write: they see the system, the harness's public files and that folder, so a student's
// #include reaches nothing else.
SpawnOptions compiler_command(const Toolchain& toolchain, const std::string& script, const fs::path& build,
                              const std::vector<fs::path>& inside, const Confinement& confinement)
{
    SpawnOptions options;
    options.argv = {"/bin/sh", "-c", script};
    options.environment = compiler_environment(toolchain);
    options.limits.memory_bytes = compiler_memory;
    options.limits.cpu_seconds = compile_wall_seconds;
    options.limits.file_bytes = object_size_cap;
    View view;
    view.writable = build;
    view.writable_inside = inside;
    view.starts_in_writable = true;
    view.sees_processes = false;
    view.scratch_bytes = compiler_scratch;
    view.runs_student_code = false;
    confine(options, confinement, view);
    return options;
}

// A folder's name no compile can guess (128 bits).
std::string unguessable_name()
{
    static std::random_device entropy;
    static std::mutex drawing;
    std::lock_guard<std::mutex> const one_at_a_time(drawing);
    return fmt::format("{:08x}{:08x}{:08x}{:08x}", entropy(), entropy(), entropy(), entropy());
}

// A part of a key, its length first: parts that meet differently make different keys.
std::string sized(const std::string& part) { return std::to_string(part.size()) + ":" + part; }

// A word for the shell: the grader's paths and flags, quoted (no student's text is ever one).
std::string quoted(const std::string& word) { return "'" + replace_all(word, "'", "'\\''") + "'"; }

std::string command_line(const std::vector<std::string>& words)
{
    std::string line;
    for (std::string const& word : words)
        line += (line.empty() ? "" : " ") + quoted(word);
    return line;
}

// The first `cap` bytes of a file the compiler wrote, through no link.
std::string start_of(const fs::path& path, std::size_t cap) { return read_start(path, cap).value_or(""); }

// The text as the compiler reads its tokens: each line splice (a backslash, then spaces, then a
// line end, which g++ takes for one) removed.
std::string without_line_splices(const std::string& text)
{
    std::string joined;
    joined.reserve(text.size());
    for (std::size_t at = 0; at < text.size(); ++at) {
        if (text[at] == '\\') {
            std::size_t end = at + 1;
            while (end < text.size() && (text[end] == ' ' || text[end] == '\t' || text[end] == '\f' ||
                                         text[end] == '\v' || text[end] == '\r'))
                ++end;
            if (end < text.size() && text[end] == '\n') {
                at = end;
                continue;
            }
        }
        joined += text[at];
    }
    return joined;
}

// Whether a directive that changes how what follows compiles (#define, #undef, #pragma, _Pragma)
// comes before an #include: a header of <string>'s that the file includes itself (<cctype>,
// <cstdio>...) is then compiled under it with the quick prelude, and was not with the whole one,
// which had included it already (red team 49's open question: a macro of libstdc++'s own, such
// as _GLIBCXX_ASSERTIONS, or a #pragma pack, would reach those headers in one case only).
bool changes_what_it_includes(const std::string& text)
{
    bool changed = false;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        std::size_t at = line.find_first_not_of(" \t");
        bool const directive = at != std::string::npos && (line.compare(at, 1, "#") == 0 || line.compare(at, 2, "%:") == 0);
        if (directive) {
            at = line.find_first_not_of(" \t", at + (line[at] == '#' ? 1 : 2));
            std::string const word = at == std::string::npos ? "" : line.substr(at, line.find_first_of(" \t<\"(", at) - at);
            if (word == "define" || word == "undef" || word == "pragma")
                changed = true;
            else if (changed && (word == "include" || word == "include_next" || word == "import"))
                return true;
        }
        if (line.find("_Pragma") != std::string::npos)
            changed = true;
    }
    return false;
}

// Whether the file must be compiled with the whole prelude alone: it names anything the quick
// prelude leaves out (build/student_prelude_quick.hpp), an identifier anywhere in it, qualified or
// not, split by line splices or not, that the whole prelude declares and the quick one does not
// (std::beta, std::to_string, ::tolower, a macro such as EOF); or it pastes tokens (## or %:%:),
// which makes identifiers no scan of the text sees (red team 49: `to##upper`); or it has a
// directive before an #include (changes_what_it_includes); or the build lists nothing. With the
// quick prelude, a name of its own might be called in place of the library's (red team 34b: a
// helper `beta` of the student's, called as `beta(1.0, 1.0)` under `using namespace std`, which
// g++ resolves to std::beta).
bool needs_the_whole_prelude(const std::string& file, const Toolchain& toolchain)
{
    if (!toolchain.quick_prelude_leaves_out)
        return true;
    std::string const text = without_line_splices(file);
    if (text.find("##") != std::string::npos || text.find("%:%:") != std::string::npos || changes_what_it_includes(text))
        return true;
    std::set<std::string> const& names = *toolchain.quick_prelude_leaves_out;
    auto const word_character = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (std::size_t at = 0; at < text.size();) {
        if (!word_character(text[at])) {
            ++at;
            continue;
        }
        std::size_t end = at;
        while (end < text.size() && word_character(text[end]))
            ++end;
        if (names.count(text.substr(at, end - at)))
            return true;
        at = end;
    }
    return false;
}

struct Step {
    bool ok;
    std::string output;
    double seconds;
    bool timed_out = false;
    ExitStatus status;
};

// The shell's exit code when the compiler failed on the k-th file it compiled: this plus k.
constexpr int first_compile_failure = 101;

// What the compiler said, with the reason when a file it wrote outgrew its bound (red team 10).
std::string with_size_note(std::string output, bool stopped_for_size = false)
{
    if (stopped_for_size || output.find("File size limit exceeded") != std::string::npos)
        output += "\n(a file the compiler writes, an object or the test program, may not exceed " +
                  std::to_string(object_size_cap >> 20) + " MiB)";
    return output;
}

Step run_step(const SpawnOptions& options)
{
    CommandResult const r = run_command(options, compile_wall_seconds, compiler_output_cap);
    std::string output = r.output;
    if (r.timed_out)
        output += "\n(the compiler took more than " + std::to_string(int(compile_wall_seconds)) + " s and was stopped)";
    else if (r.status.signaled)
        output += "\n(the compiler was " + r.status.describe() + ")";
    return {r.succeeded(), with_size_note(output, r.status.signaled && r.status.code == SIGXFSZ), r.wall_seconds,
            r.timed_out, r.status};
}

// A file's name in the compiler's messages: its path in the submission (never a folder of the server's).
std::string as_handed_in(const fs::path& file, const fs::path& source_dir)
{
    return file.lexically_relative(source_dir).string();
}

std::string contents(const fs::path& path)
{
    return read_whole_file(path).value_or("");
}

// The submission's copy of the exercise's header, when it differs from the harness's: it is not
// used, which explains a "not declared" error for a helper declared there.
std::optional<std::string> header_note(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir)
{
    std::string const name = exercise.name + ".hpp";
    fs::path const theirs = source_dir / name, ours = toolchain.repository / "exercises" / name;
    // theirs read as a handed-in file: regular, through no link, at most 1 MiB (red team 11: a
    // sparse header of 5 GB cost the grader 8 GB)
    HandedInFile const handed_in = read_handed_in_file(source_dir, name);
    if (!handed_in.problem.empty() || !fs::is_regular_file(ours) || handed_in.text == contents(ours))
        return std::nullopt;
    return theirs.string() + " differs from the harness's copy and is not used: the grader compiles against " +
           ours.string() + " (declare your helpers in " + exercise.source_file() + ")";
}

std::string cap(std::string text)
{
    if (text.size() > log_cap)
        text = text.substr(0, log_cap) + "\n... (output cut at " + std::to_string(log_cap >> 10) + " KiB)";
    return text;
}

// The build's end: its log (capped), the diagnostics read from it, and the failure, if any.
BuildResult& finished(BuildResult& result, const std::string& log, BuildResult::Failure failure = BuildResult::Failure::none,
                      std::string message = "")
{
    result.log = cap(log);
    result.diagnostics = parse_diagnostics(result.log);
    result.failure = failure;
    result.message = std::move(message);
    return result;
}

}  // namespace

std::vector<std::string> const& first_compile_flags(const Toolchain& toolchain, const std::string& source_text)
{
    return needs_the_whole_prelude(source_text, toolchain) ? toolchain.whole_library_compile_flags
                                                                           : toolchain.compile_flags;
}

std::vector<std::string> compiler_environment(const Toolchain& toolchain)
{
    std::vector<std::string> environment = minimal_environment();
    environment.push_back("SOURCE_DATE_EPOCH=" + std::to_string(compile_time));  // __DATE__, __TIME__
    environment.push_back(malloc_in_huge_pages);  // gold's link faults in a third fewer pages
    if (!toolchain.compiler_preload.empty())  // cc1plus in a third fewer (build/huge_page_mappings.cpp)
        environment.push_back("LD_PRELOAD=" + toolchain.compiler_preload.string());
    return environment;
}

BuildResult build_test_program(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir,
                               const fs::path& exercise_dir, const Confinement& confinement, BuildCache* cache)
{
    BuildResult result;
    fs::path const work_dir = exercise_dir / "build";
    make_grading_folder(work_dir, confinement.group);
    fs::path const source = source_dir / exercise.source_file();
    if (!fs::exists(fs::symlink_status(source))) {
        result.failure = BuildResult::Failure::missing_file;
        result.message = exercise.source_file() + " not found";  // as the submission names it: no folder of the grader's
        return result;
    }
    if (auto note = header_note(toolchain, exercise, source_dir))
        result.notes.push_back(*note);

    // the student's file, and the exercises it builds on: the references', called in a process of
    // their own (probes/prerequisite_wire.hpp), or where there are none (a kit) the student's own
    std::vector<fs::path> libraries;
    std::vector<fs::path> sources = {source};
    for (std::string const& dependency : exercise.depends_on) {
        fs::path const& client = toolchain.exercises.at(dependency).prerequisite_client;
        if (!client.empty() && !toolchain.prerequisite_server.empty()) {
            libraries.push_back(client);
            result.prerequisite_server = toolchain.prerequisite_server;
            result.reference_dependencies.push_back(dependency);
        } else {
            sources.push_back(source_dir / (dependency + ".cpp"));
        }
    }
    // the copies the compiler reads: what was read once is what is compiled (handed_in_file.hpp)
    std::vector<fs::path> copies;
    std::vector<std::string> texts;  // their bytes
    for (fs::path const& file : sources) {
        if (!fs::exists(fs::symlink_status(file))) {
            result.failure = BuildResult::Failure::missing_file;
            result.message = file.filename().string() + " not found (" + exercise.name + " needs it)";
            return result;
        }
        HandedInFile const taken = read_handed_in_file(source_dir, file.lexically_relative(source_dir));
        if (!taken.problem.empty()) {
            result.failure = BuildResult::Failure::missing_file;
            result.message = taken.problem + (file == source ? "" : " (" + exercise.name + " needs it)");
            return result;
        }
        // each in a folder of its own, named at random: its compile reads no other file of the
        // build (a quoted #include looks beside the file first, .incbin in the working folder, and
        // `../` finds no name to guess), so that its name and bytes are all that its object is
        // made of (red team 27: a bresenham.cpp of `#include "scanline.cpp"`, compiled beside
        // the student's scanline.cpp, was kept as the object of those bytes alone)
        fs::path const own_folder = work_dir / unguessable_name();
        make_grading_folder(own_folder, confinement.group);
        copies.push_back(own_folder / file.filename());
        write_text(copies.back(), taken.text);
        texts.push_back(taken.text);
        timespec const when[2] = {{compile_time, 0}, {compile_time, 0}};
        utimensat(AT_FDCWD, copies.back().c_str(), when, 0);
    }

    // One run of the shell: the compiler makes an object of each file that the cache does not hold
    // (each alone, its messages in a log of its own, so that the object and its log can be kept),
    // then the linker links them with the test program and the calls to the references. Each run
    // in a sandbox costs a process or three; a test program the cache holds costs none.
    result.executable = work_dir / ("test_" + exercise.name);
    std::vector<std::string> object_inputs;
    for (std::size_t i = 0; i < copies.size(); ++i)
        object_inputs.push_back("object\n" + sized(copies[i].filename().string()) + "\n" + sized(texts[i]));
    std::vector<std::string> link_arguments;
    for (fs::path const& copy : copies)
        link_arguments.push_back((copy.parent_path() / (copy.stem().string() + ".o")).string());
    link_arguments.push_back(toolchain.exercises.at(exercise.name).probe_library.string());
    for (fs::path const& library : libraries)
        link_arguments.push_back(library.string());
    std::vector<std::string> const& system = toolchain.exercises.at(exercise.name).link_libraries;
    link_arguments.insert(link_arguments.end(), system.begin(), system.end());
    link_arguments.insert(link_arguments.end(), toolchain.link_flags.begin(), toolchain.link_flags.end());
    // the test program's inputs: the objects' (each its source's name and bytes), then the rest of the
    // link, which names no folder of this grading's
    std::string program_inputs = "program\n" + exercise.name;
    for (std::string const& inputs : object_inputs)
        program_inputs += "\n" + sized(inputs);
    program_inputs += "\n" + command_line({link_arguments.begin() + long(copies.size()), link_arguments.end()});
    link_arguments.insert(link_arguments.end(), {"-o", result.executable.string()});

    auto const start = Clock::now();
    auto keep_file = [&](const fs::path& path, const std::string& bytes, fs::perms mode) {
        write_text(path, bytes);
        fs::permissions(path, mode, fs::perm_options::replace);
    };
    if (cache)
        if (std::optional<BuildCache::Made> program = cache->find(program_inputs)) {
            keep_file(result.executable, program->file, fs::perms::owner_all);
            take_back(work_dir, confinement.group);
            result.executable_key = files_key({result.executable});
            result.compile_seconds = seconds_since(start);
            result.from_cache = true;
            return finished(result, program->log);
        }
    std::vector<std::string> logs(copies.size());
    std::vector<std::size_t> compiled;  // the files the compiler makes objects of, in order
    std::string script;
    for (std::size_t i = 0; i < copies.size(); ++i) {
        fs::path const object = link_arguments[i];
        if (std::optional<BuildCache::Made> made = cache ? cache->find(object_inputs[i]) : std::nullopt) {
            keep_file(object, made->file, fs::perms::owner_read | fs::perms::owner_write);
            logs[i] = made->log;
            result.objects_from_cache.push_back(copies[i].filename().string());
            continue;
        }
        // in its own folder; an object that does not depend on that folder (__FILE__ is the file's name)
        auto compile = [&](const std::vector<std::string>& flags) {
            std::vector<std::string> arguments = {toolchain.compiler.string()};
            arguments.insert(arguments.end(), flags.begin(), flags.end());
            arguments.insert(arguments.end(), {"-ffile-prefix-map=" + copies[i].parent_path().string() + "/=",
                                               "-frandom-seed=" + copies[i].filename().string(), "-c",
                                               copies[i].filename().string(), "-o", object.filename().string()});
            return "(cd " + quoted(copies[i].parent_path().string()) + " && exec " + command_line(arguments) + " > " +
                   quoted(object.filename().string() + ".log") + " 2>&1)";
        };
        // with the quick prelude, and where that fails with the whole one (its messages are the
        // log); a file that names a function the quick one leaves out, with the whole one alone
        std::string const whole = compile(toolchain.whole_library_compile_flags);
        script += (needs_the_whole_prelude(texts[i], toolchain) ? whole
                                                                      : compile(toolchain.compile_flags) + " || " + whole) +
                  " || exit " + std::to_string(first_compile_failure + compiled.size()) + "\n";
        compiled.push_back(i);
    }
    std::vector<std::string> link = {toolchain.compiler.string()};
    link.insert(link.end(), link_arguments.begin(), link_arguments.end());
    script += "exec " + command_line(link) + "\n";
    take_back(work_dir, confinement.group);  // what the grader wrote is the compiler's to read
    std::vector<fs::path> own_folders;
    for (std::size_t i : compiled)
        own_folders.push_back(copies[i].parent_path());
    Step build = run_step(compiler_command(toolchain, script, work_dir, own_folders, confinement));
    take_back(work_dir, confinement.group);  // what the compiler wrote is the grader's now: nothing later may change it
    result.compile_seconds = seconds_since(start);

    // paths as the student knows them: the file's name in the submission, no folder of the grader's
    auto as_shown = [&](std::string text) {
        for (std::size_t i = 0; i < sources.size(); ++i) {
            text = replace_all(text, link_arguments[i] + ":", "");  // the linker's "OBJECT:scanline.cpp:function f()"
            text = replace_all(text, link_arguments[i], as_handed_in(sources[i], source_dir));
            text = replace_all(text, copies[i].string(), as_handed_in(sources[i], source_dir));
        }
        return text;
    };
    for (std::size_t i : compiled)
        logs[i] = as_shown(start_of(link_arguments[i] + ".log", compiler_output_cap));
    bool const in_a_compile = !build.ok && !build.timed_out && !build.status.signaled &&
                              build.status.code >= first_compile_failure &&
                              build.status.code < first_compile_failure + int(compiled.size());
    std::size_t const failed = in_a_compile ? compiled[std::size_t(build.status.code - first_compile_failure)]
                                            : copies.size();
    if (build.timed_out)  // stopped at its time: in the first file it had not made an object of, if any
        for (std::size_t i : compiled)
            if (start_of(link_arguments[i], 1).empty())
                return finished(result, logs[i] + as_shown(build.output), BuildResult::Failure::compile_error,
                                sources[i].filename().string() + " does not compile");
    if (failed < copies.size())
        return finished(result, with_size_note(logs[failed]) + as_shown(build.output), BuildResult::Failure::compile_error,
                        sources[failed].filename().string() + " does not compile");
    std::string log;
    for (std::string const& one : logs)
        log += one;
    log += as_shown(build.output);
    if (!build.ok)
        return finished(result, log, BuildResult::Failure::link_error, exercise.source_file() + " does not link");
    result.executable_key = files_key({result.executable});
    if (cache) {
        for (std::size_t i : compiled)
            cache->store(object_inputs[i], {start_of(link_arguments[i], object_size_cap), logs[i]});
        cache->store(program_inputs, {start_of(result.executable, object_size_cap), log});
    }
    return finished(result, log);
}

}  // namespace grader
