#include "reference_servers.hpp"

#include "process/served_run_wire.hpp"
#include "run/run_test_program.hpp"

#include <cerrno>
#include <cstring>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

// A socket listening at `path`; -1 and why where it cannot be (a path too long for a socket's address).
int listening_at(const fs::path& path, std::string& why)
{
    std::string const text = path.string();
    std::optional<sockaddr_un> const address = served_run::socket_address(text);
    if (!address) {
        why = "its socket's path " + text + " is too long (" + std::to_string(text.size()) + " bytes, " +
              std::to_string(sizeof address->sun_path - 1) + " at most: a shorter TMPDIR)";
        return -1;
    }
    int const fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (fd < 0 || bind(fd, reinterpret_cast<sockaddr const*>(&*address), sizeof *address) != 0 || listen(fd, 64) != 0) {
        why = "its socket " + text + ": " + std::strerror(errno);
        if (fd >= 0)
            close(fd);
        return -1;
    }
    return fd;
}

}  // namespace

bool has_a_reference_server(const ExerciseSpec& spec)
{
    return spec.renders && (spec.language == Language::glsl || spec.has_render_tests());
}

fs::path reference_server_socket(const fs::path& folder, const std::string& exercise)
{
    return folder / (exercise + ".socket");
}

bool has_a_timed_reference_server(const ExerciseSpec& spec, const ExerciseToolchain& tools)
{
    return has_a_reference_server(spec) && !tools.timed_reference_program.empty() &&
           tools.timed_reference_program == tools.reference_program;
}

fs::path timed_reference_server_socket(const fs::path& folder, const std::string& exercise)
{
    return folder / (exercise + ".timed.socket");
}

ReferenceServers::ReferenceServers(const Toolchain& toolchain, const std::vector<std::string>& exercises)
    : folder_("grader-references")
{
    fs::permissions(folder_.path(), fs::perms::owner_all, fs::perm_options::replace);
    for (std::string const& name : exercises) {
        ExerciseSpec const* const spec = find_exercise(name);
        auto const tools = toolchain.exercises.find(name);
        if (!spec || !has_a_reference_server(*spec) || tools == toolchain.exercises.end() ||
            tools->second.reference_program.empty())
            continue;
        start(name, tools->second.reference_program, reference_server_socket(folder_.path(), name),
              faulting_in_libraries(graphics_environment(), toolchain.loader_audit));
        if (has_a_timed_reference_server(*spec, tools->second))  // loaded as the student's timed program is
            start(name + " (timed)", tools->second.timed_reference_program,
                  timed_reference_server_socket(folder_.path(), name), timed_graphics_environment(graphics_environment()));
    }
}

void ReferenceServers::start(const std::string& name, const fs::path& program, const fs::path& socket,
                             const std::vector<std::string>& environment)
{
    std::string why;
    int const listening = listening_at(socket, why);
    if (listening < 0) {
        problems_.push_back(name + ": " + why);
        return;
    }
    SpawnOptions options;
    options.argv = {program.string(), "--serve-runs"};
    // what is read as a program starts (glibc's tunables, the loader's audit) is the server's
    // for every run; the rest of each run's environment comes with it
    options.environment = minimal_environment();
    options.environment.insert(options.environment.end(), environment.begin(), environment.end());
    options.pass = {{listening, 3}};
    try {
        servers_.push_back(Child::spawn(options));
    } catch (std::exception const& e) {  // a server only saves time
        problems_.push_back(name + ": " + e.what());
    }
    close(listening);  // the server's alone: one gone refuses connections, and its runs are started instead
}

std::string ReferenceServers::described() const
{
    std::string text = "The references' runs under the seeds: " +
                       (servers_.empty() ? std::string("each a program of its own")
                                         : "forked from " + std::to_string(servers_.size()) + " server" +
                                               (servers_.size() == 1 ? "" : "s") + " of their programs");
    if (!problems_.empty())
        text += servers_.empty() ? ": no server could start" : "; no server for";
    for (std::size_t k = 0; k < problems_.size(); ++k)
        text += (k == 0 ? " " : "; ") + problems_[k];
    return text;
}

}  // namespace grader
