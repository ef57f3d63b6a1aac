// A build tool: the names that the whole prelude (student_prelude.hpp) declares and the quick one
// (student_prelude_quick.hpp) does not, asked of the compiler itself. A student's file that names
// one of them is compiled with the whole prelude alone (build/build_test_program.cpp): with the
// quick one, a name of its own might be called where g++ would call the library's (red team 34b's
// `beta`; <string>'s `tolower(int)` against a helper `tolower(unsigned)`), or a macro test go the
// other way. The candidates are the identifiers of the whole prelude, preprocessed; a candidate is
// declared in a prelude when a using-declaration of it (std::NAME, ::NAME) or a namespace alias to
// it compiles there; macros are compared by name and expansion (-dM), and a macro of both that
// expands to a name left out is left out too. One name per line, sorted.
//
// Usage: quick_prelude_leaves_out OUT WORK_FOLDER WHOLE.hpp QUICK.hpp COMPILER [FLAGS...]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs the command, in the C locale, with its output (stdout and stderr) in `output`; returns its exit code.
int run(const std::vector<std::string>& command, const fs::path& output)
{
    pid_t const pid = fork();
    if (pid == 0) {
        int const fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0)
            _exit(127);
        dup2(fd, 1);
        dup2(fd, 2);
        setenv("LC_ALL", "C", 1);  // the compiler's messages in English, as they are parsed
        std::vector<char*> argv;
        for (std::string const& word : command)
            argv.push_back(const_cast<char*>(word.c_str()));
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid)
        return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

[[noreturn]] void fail(const std::string& what)
{
    std::cerr << "quick_prelude_leaves_out: " << what << "\n";
    std::exit(1);
}

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The identifiers of preprocessed text, outside its string and character literals and numbers.
std::set<std::string> identifiers(const std::string& text)
{
    std::set<std::string> found;
    for (std::size_t at = 0; at < text.size();) {
        char const c = text[at];
        if (c == '"' || c == '\'') {  // a literal, to its closing quote
            for (++at; at < text.size() && text[at] != c && text[at] != '\n'; ++at)
                if (text[at] == '\\')
                    ++at;
            ++at;
        } else if (std::isdigit(static_cast<unsigned char>(c))) {  // a number, digit separators and all
            while (at < text.size() && (identifier_character(text[at]) || text[at] == '.' || text[at] == '\''))
                ++at;
        } else if (identifier_start(c)) {
            std::size_t end = at;
            while (end < text.size() && identifier_character(text[end]))
                ++end;
            found.insert(text.substr(at, end - at));
            at = end;
        } else {
            ++at;
        }
    }
    return found;
}

std::set<std::string> const keywords = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
    "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
    "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
    "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
    "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
    "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short",
    "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this",
    "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual",
    "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};

// A function template of the whole prelude's alone whose parameters take a class template it alone
// declares (std::swap of two basic_strings): deduction makes no conversion, so an argument of no
// such type (which a file that names none of them cannot make) never makes it a candidate.
bool of_a_left_out_template(const std::string& candidate)
{
    static std::regex const template_of_the_whole(
        R"(candidate( [0-9]+)?: *(\xE2\x80\x98|')template<.*(basic_string|basic_string_view|basic_istream|basic_ostream|basic_ios|basic_streambuf|locale)\b)");
    return std::regex_search(candidate, template_of_the_whole);
}

struct Tool {
    fs::path work;
    std::vector<std::string> compiler;  // the compiler and the students' flags

    // The macros a prelude defines: each name, and what it expands to.
    std::map<std::string, std::string> macros(const fs::path& prelude) const
    {
        std::vector<std::string> command = compiler;
        command.insert(command.end(), {"-dM", "-E", "-x", "c++", prelude.string()});
        fs::path const out = work / (prelude.stem().string() + ".macros");
        if (run(command, out) != 0)
            fail("cannot list the macros of " + prelude.string() + ":\n" + read_file(out));
        std::map<std::string, std::string> defined;
        std::istringstream lines(read_file(out));
        static std::regex const define(R"(^#define ([A-Za-z_][A-Za-z0-9_]*)(\([^)]*\))? ?(.*))");
        std::smatch m;
        for (std::string line; std::getline(lines, line);)
            if (std::regex_search(line, m, define))
                defined[m[1]] = m[3];
        return defined;
    }

    // The probe's log: `names` each on a line of its own, `before` NAME `after`, in the prelude.
    std::string probe(const fs::path& prelude, const std::vector<std::string>& names, const std::string& before,
                      const std::string& after, const std::string& tag) const
    {
        fs::path const file = work / (prelude.stem().string() + "_" + tag + ".cpp");
        {
            std::ofstream out(file);
            for (std::size_t k = 0; k < names.size(); ++k)
                out << "namespace probe_" << k << " { " << before << names[k] << after << " }\n";
        }
        std::vector<std::string> command = compiler;
        command.insert(command.end(), {"-fsyntax-only", "-fmax-errors=0", "-w", "-include", prelude.string(),
                                       file.string()});
        fs::path const out = work / (file.stem().string() + ".log");
        run(command, out);  // fails, for every line that does not compile
        return read_file(out);
    }

    // What the probe's log says of each of its lines: its errors, and the candidates listed after
    // them (for a call that matches none: the functions of that name).
    struct Line {
        bool refused = false;
        std::multiset<std::string> candidates;  // as the compiler names them, where they are declared
    };
    static std::vector<Line> lines_of(const std::string& log, const std::string& file, std::size_t count)
    {
        std::vector<Line> lines(count);
        std::string const at = file + ":";
        static std::regex const candidate(R"(note: +candidate( [0-9]+)?:)");
        std::size_t current = count;
        std::istringstream text(log);
        for (std::string line; std::getline(text, line);) {
            if (std::size_t const where = line.find(at); where != std::string::npos && line.find(": error:") != std::string::npos) {
                current = std::size_t(std::atol(line.c_str() + where + at.size())) - 1;
                if (current < count)
                    lines[current].refused = true;
            } else if (current < count && std::regex_search(line, candidate)) {
                lines[current].candidates.insert(line);
            }
        }
        return lines;
    }

    // Which of `names` `before` NAME `after` compiles for in the prelude.
    std::set<std::string> declared(const fs::path& prelude, const std::vector<std::string>& names,
                                   const std::string& before, const std::string& after, const std::string& tag) const
    {
        std::vector<Line> const lines =
            lines_of(probe(prelude, names, before, after, tag), prelude.stem().string() + "_" + tag + ".cpp", names.size());
        std::set<std::string> found;
        for (std::size_t k = 0; k < names.size(); ++k)
            if (!lines[k].refused)
                found.insert(names[k]);
        return found;
    }

    // The functions (or deduction guides) each of `names` offers a call that matches none.
    std::vector<std::multiset<std::string>> candidates(const fs::path& prelude, const std::vector<std::string>& names,
                                                       const std::string& scope, const std::string& tag) const
    {
        std::vector<Line> const lines =
            lines_of(probe(prelude, names, "struct unmatchable {}; void call() { " + scope, "(unmatchable{}); }", tag),
                     prelude.stem().string() + "_" + tag + ".cpp", names.size());
        std::vector<std::multiset<std::string>> all;
        for (Line const& line : lines)
            all.push_back(line.candidates);
        return all;
    }
};

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 6)
        fail("usage: quick_prelude_leaves_out OUT WORK_FOLDER WHOLE.hpp QUICK.hpp COMPILER [FLAGS...]");
    fs::path const out = argv[1], whole = argv[3], quick = argv[4];
    Tool tool{argv[2], std::vector<std::string>(argv + 5, argv + argc)};
    fs::create_directories(tool.work);

    std::vector<std::string> preprocess = tool.compiler;
    preprocess.insert(preprocess.end(), {"-E", "-P", "-x", "c++", whole.string()});
    fs::path const text = tool.work / "whole.ii";
    if (run(preprocess, text) != 0)
        fail("cannot preprocess " + whole.string() + ":\n" + read_file(text));
    std::map<std::string, std::string> const whole_macros = tool.macros(whole), quick_macros = tool.macros(quick);
    std::vector<std::string> candidates;  // a macro is compared as a macro (its expansion would not probe its name)
    for (std::string const& name : identifiers(read_file(text)))
        if (!keywords.count(name) && !whole_macros.count(name) && !quick_macros.count(name))
            candidates.push_back(name);

    // what each prelude declares: in std, in the global namespace, as a namespace of either
    std::set<std::string> left_out;
    std::set<std::string> whole_std;
    for (auto const& [scope, tag] : {std::pair<std::string, std::string>{"std::", "std"}, {"::", "global"}}) {
        std::set<std::string> in_whole = tool.declared(whole, candidates, "using " + scope, ";", tag),
                              in_quick = tool.declared(quick, candidates, "using " + scope, ";", tag);
        for (std::string const& name : tool.declared(whole, candidates, "namespace alias = " + scope, ";", tag + "_namespace"))
            in_whole.insert(name);
        for (std::string const& name : tool.declared(quick, candidates, "namespace alias = " + scope, ";", tag + "_namespace"))
            in_quick.insert(name);
        // declared in both: the same functions? (<string> adds std::remove(const char*) to <algorithm>'s)
        std::vector<std::string> both;
        for (std::string const& name : in_whole)
            if (in_quick.count(name))
                both.push_back(name);
            else
                left_out.insert(name);
        auto const whole_calls = tool.candidates(whole, both, scope, tag + "_calls"),
                   quick_calls = tool.candidates(quick, both, scope, tag + "_calls");
        for (std::size_t k = 0; k < both.size(); ++k)
            for (std::string const& function : whole_calls[k])
                if (!quick_calls[k].count(function) && !of_a_left_out_template(function))
                    left_out.insert(both[k]);
        if (tag == "std")
            whole_std = in_whole;
    }
    for (char const* name : {"vector", "string", "optional", "beta", "to_string"})
        if (!whole_std.count(name))
            fail(std::string("the probe did not find std::") + name + " in " + whole.string() + ": see " + tool.work.string());
    for (char const* name : {"string", "beta", "to_string", "remove"})
        if (!left_out.count(name))
            fail(std::string("the probe did not tell ") + name + " apart in the two preludes: see " + tool.work.string());
    for (auto const& [name, expansion] : whole_macros)
        if (!quick_macros.count(name) || quick_macros.at(name) != expansion)
            left_out.insert(name);
    for (auto const& [name, expansion] : quick_macros)  // (the quick one's own, were there any)
        if (!whole_macros.count(name))
            left_out.insert(name);
    // and a macro of both whose expansion names what is left out (again, for one that names such a macro)
    for (bool more = true; more;) {
        more = false;
        for (auto const& [name, expansion] : quick_macros)
            if (!left_out.count(name))
                for (std::string const& used : identifiers(expansion))
                    if (left_out.count(used)) {
                        more = left_out.insert(name).second;
                        break;
                    }
    }
    std::ofstream file(out);
    for (std::string const& name : left_out)
        file << name << "\n";
    if (!file)
        fail("cannot write " + out.string());
    return 0;
}
