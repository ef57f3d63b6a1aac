#include "shader_program.hpp"

#include "files/whole_file.hpp"
#include "student_shader_check.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace grader {

namespace {

std::string read_text(const std::filesystem::path& path)
{
    std::optional<std::string> text = read_whole_file(path);
    if (!text)
        throw std::runtime_error(path.string() + ": cannot read the shader file");
    return *text;
}

}  // namespace

ShaderSource assemble_shader(const std::string& name, const std::filesystem::path& harness_dir,
                             const std::filesystem::path& student_dir, const std::vector<std::string>& student_files)
{
    static std::regex const include(R"re(^\s*#\s*include\s+"([^"]+)"\s*$)re");
    ShaderSource source;
    source.files.push_back(name);
    source.harness_parts.push_back({name, ""});
    std::istringstream lines(read_text(harness_dir / name));
    int line_number = 0;
    for (std::string line; std::getline(lines, line);) {
        ++line_number;
        std::smatch m;
        // (std::regex recurses once a character: a line longer than an #include can be is none)
        if (line.size() > 1000 || !std::regex_match(line, m, include)) {
            source.text += line + "\n";
            source.harness_parts.front().text += line + "\n";
            continue;
        }
        std::string const file = m[1];
        bool const theirs = std::find(student_files.begin(), student_files.end(), file) != student_files.end();
        std::string const text = read_text((theirs ? student_dir : harness_dir) / file);
        (theirs ? source.student_parts : source.harness_parts).push_back({file, text});
        int const number = int(source.files.size());
        source.files.push_back(file);
        source.text += "#line " + std::to_string(number * lines_per_file + 1) + " " + std::to_string(number) + "\n" + text;
        if (!text.empty() && text.back() != '\n')
            source.text += "\n";
        source.text += "#line " + std::to_string(line_number + 1) + " 0\n";
    }
    return source;
}

std::vector<ShaderMessage> parse_shader_log(const std::string& log, const std::vector<std::string>& files)
{
    static std::regex const mesa(R"(^(\d+):(\d+)\((\d+)\): (error|warning): (.*)$)");
    static std::regex const nvidia(R"(^(\d+)\((\d+)\) : (error|warning) \w+: (.*)$)");
    auto const file_of = [&](int number) {
        return number >= 0 && number < int(files.size()) ? files[number] : "source " + std::to_string(number);
    };
    // the file from the line number when it says one, else from the source number
    auto const located = [&](int number, int line, int column, std::string severity, std::string text) {
        if (line > lines_per_file)
            number = line / lines_per_file, line %= lines_per_file;
        return ShaderMessage{file_of(number), line, column, std::move(severity), std::move(text)};
    };
    std::vector<ShaderMessage> messages;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty())
            continue;
        if (line.size() > 2000)  // (std::regex recurses once a character)
            line.resize(2000);
        std::smatch m;
        if (std::regex_match(line, m, mesa))
            messages.push_back(located(std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), m[4], m[5]));
        else if (std::regex_match(line, m, nvidia))
            messages.push_back(located(std::stoi(m[1]), std::stoi(m[2]), 0, m[3], m[4]));
        else
            messages.push_back({"", 0, 0, line.find("error") != std::string::npos ? "error" : "warning", line});
    }
    return messages;
}

namespace {

// A shader's or a program's info log, added to the build's log and read into messages.
template <class GetLength, class GetLog>
void collect_log(const ShaderSource& source, ProgramBuild& build, GetLength get_length, GetLog get_log)
{
    GLint length = 0;
    get_length(&length);
    if (length <= 1)
        return;
    std::string log(std::size_t(length), '\0');
    get_log(length, log.data());
    log.resize(std::strlen(log.c_str()));
    build.log += log;
    for (ShaderMessage& message : parse_shader_log(log, source.files))
        build.messages.push_back(message);
}

GLuint compile(GL& gl, GLenum kind, const ShaderSource& source, ProgramBuild& build)
{
    GLuint const shader = gl.CreateShader(kind);
    char const* text = source.text.c_str();
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    collect_log(source, build, [&](GLint* n) { gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, n); },
                [&](GLint n, char* text) { gl.GetShaderInfoLog(shader, n, nullptr, text); });
    if (!ok) {
        gl.DeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

ProgramBuild build_program(GL& gl, const ShaderSource& vertex, const ShaderSource& fragment)
{
    ProgramBuild build;
    build.messages = check_student_files({&vertex, &fragment});
    if (!build.messages.empty()) {  // not given to the driver: what it would compile is not the harness's code
        for (ShaderMessage const& m : build.messages)
            build.log += m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column) + ": error: " + m.message + "\n";
        return build;
    }
    GLuint const vs = compile(gl, GL_VERTEX_SHADER, vertex, build);
    GLuint const fs = compile(gl, GL_FRAGMENT_SHADER, fragment, build);
    if (!vs || !fs) {
        if (vs)
            gl.DeleteShader(vs);
        if (fs)
            gl.DeleteShader(fs);
        return build;
    }
    GLuint const program = gl.CreateProgram();
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    gl.LinkProgram(program);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    collect_log(fragment, build, [&](GLint* n) { gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, n); },
                [&](GLint n, char* text) { gl.GetProgramInfoLog(program, n, nullptr, text); });
    if (!ok) {
        gl.DeleteProgram(program);
        return build;
    }
    build.program = program;
    return build;
}

}  // namespace grader
