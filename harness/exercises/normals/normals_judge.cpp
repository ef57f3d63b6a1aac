#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/normals/normals_cases.hpp"
#include "judge/show.hpp"
#include "judge/speed_score.hpp"
#include "observation/timed_protocol.hpp"

#include <fmt/format.h>

#include <cstring>
#include <map>
#include <set>

namespace grader {

namespace {

using namespace cases::normals;

std::string mesh_text(const TestMesh& mesh)
{
    return fmt::format("{} ({} vertices, {} triangles)", mesh.label, mesh.position.size(), mesh.connectivity.size());
}

std::optional<std::string> check_normals(int k, const TestMesh& mesh, const json& s, const json& r, double tolerance)
{
    auto const vec3s = [](const json& j) { return decode_vector(j, [](const json& v) { return decode_vec<3, float>(v); }); };
    std::vector<glm::vec3> const got = vec3s(s), expected = vec3s(r);
    std::string const head = fmt::format("case {}: vertex_normals on {}\n", k, mesh_text(mesh));
    if (got.size() != expected.size())
        return head + fmt::format("    {} normals, expected {} (one per position)", got.size(), expected.size());
    std::string wrong;
    int count = 0;
    for (std::size_t v = 0; v < got.size(); ++v)
        if (!close(got[v], expected[v], tolerance) && ++count <= 3)
            wrong += fmt::format("    vertex {} at {}: expected {}, got {}\n", v, show(mesh.position[v]), show(expected[v]),
                                 show(got[v]));
    if (count == 0)
        return std::nullopt;
    return head + fmt::format("    {} of {} normals differ\n", count, got.size()) + wrong;
}

std::optional<std::string> check_rings(int k, const TestMesh& mesh, const json& s, const json& r)
{
    if (s == r)
        return std::nullopt;
    std::string message = fmt::format("case {}: one_ring on {}\n", k, mesh_text(mesh));
    if (!s.is_array() || s.size() != r.size())
        return message + fmt::format("    {} lists, expected {} (one per vertex)", s.is_array() ? s.size() : 0, r.size());
    int shown = 0;
    for (std::size_t v = 0; v < r.size() && shown < 3; ++v)
        if (s[v] != r[v]) {
            message += fmt::format("    vertex {}: expected {}, got {}\n", v, r[v].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), s[v].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
            ++shown;
        }
    return message;
}

// The speed test's record of one row (normals_cases.hpp); nullopt when the bytes are no such record.
struct SpeedRow {
    std::uint32_t returned = 0;  // how many normals, or lists, the function returned
    std::vector<glm::vec3> normals;
    std::vector<std::set<std::uint32_t>> rings;  // as sets: the order is the one_ring test's
};

std::optional<SpeedRow> speed_row(Function function, std::string_view record)
{
    if (record.size() % 4 != 0 || record.empty())
        return std::nullopt;
    std::vector<std::uint32_t> const words = timed::elements_of<std::uint32_t>(record);
    SpeedRow row;
    row.returned = words[0];
    std::size_t at = 1;
    if (function == Function::vertex_normals) {
        if ((words.size() - 1) % 3 != 0)
            return std::nullopt;
        for (; at < words.size(); at += 3) {
            glm::vec3 n;
            std::memcpy(&n[0], &words[at], 3 * sizeof(float));
            row.normals.push_back(n);
        }
    } else {
        while (at < words.size()) {
            std::uint32_t const length = words[at++];
            if (length > words.size() - at)
                return std::nullopt;
            row.rings.emplace_back(words.begin() + std::ptrdiff_t(at), words.begin() + std::ptrdiff_t(at + length));
            at += length;
        }
    }
    if (row.normals.size() > speed_columns || row.rings.size() > speed_columns)
        return std::nullopt;
    return row;
}

std::string show_set(const std::set<std::uint32_t>& ring)
{
    std::string text = "{";
    for (std::uint32_t triangle : ring)
        text += (text.size() > 1 ? ", " : "") + std::to_string(triangle);
    return text + "}";
}

// One sampled row of the student's against the reference's on the same mesh: normals within the
// tolerance, rings the same sets of triangles.
std::optional<std::string> check_speed_row(const TimedBlock& block, std::uint32_t row_index, std::string_view yours,
                                           double tolerance)
{
    Function const function = speed_function(block.seed);
    std::size_t const vertices = std::size_t(speed_columns) * block.count;
    auto const reference_record = block.reference_sample.find(row_index);
    std::optional<SpeedRow> const expected =
        reference_record == block.reference_sample.end() ? std::nullopt : speed_row(function, reference_record->second);
    if (!expected)
        throw std::logic_error("the reference's output for this row was not kept");
    std::optional<SpeedRow> const got = speed_row(function, yours);
    std::string const head =
        fmt::format("{} on a height field of {} vertices, {} triangles, row {}: ", name_of(function), vertices,
                    2 * std::size_t(speed_columns - 1) * (block.count - 1), row_index);
    if (!got)
        return head + "the test program's record of the row is not one (was the program's memory overwritten?)";
    if (got->returned != expected->returned)
        return head + fmt::format("{} {} returned, expected {} (one per vertex)", got->returned,
                                  function == Function::vertex_normals ? "normals" : "lists", expected->returned);
    std::size_t const first = std::size_t(row_index) * speed_columns;
    auto const position = [&](std::size_t column) { return show(speed_mesh(block.seed, block.count).position.at(first + column)); };
    for (std::size_t column = 0; column < expected->normals.size(); ++column)
        if (column >= got->normals.size() || !close(got->normals[column], expected->normals[column], tolerance))
            return head + fmt::format("vertex {} at {}: expected the normal {}, got {}", first + column, position(column),
                                      show(expected->normals[column]),
                                      column < got->normals.size() ? show(got->normals[column]) : "none");
    for (std::size_t column = 0; column < expected->rings.size(); ++column)
        if (column >= got->rings.size() || got->rings[column] != expected->rings[column])
            return head + fmt::format("vertex {} at {}: expected the triangles {}, got {} (compared as sets)", first + column,
                                      position(column), show_set(expected->rings[column]),
                                      column < got->rings.size() ? show_set(got->rings[column]) : "none");
    return std::nullopt;
}

// What makes each function slower than the reference's, for the speed test's message.
std::string advice(const std::string& function)
{
    if (function == "one_ring")
        return "the reference appends each triangle to its three vertices' lists in one pass over the triangles; a scan "
               "of every triangle per vertex is quadratic, and a search or a std::set per insertion, or a copy of each "
               "list, costs more than it needs";
    return "the reference adds each usable triangle's unit normal to its three vertices in one pass over the triangles, "
           "then normalises each sum once; a search for each vertex's triangles, or the normals computed again, costs "
           "more than it needs";
}

// Speed counts only for right values: every sampled row must be the reference's.
Verdict judge_speed(const JudgeInput& input)
{
    if (!input.blocks)
        return {false, "the speed test was not timed"};
    double const tolerance = input.tolerance_or(1e-4);
    std::optional<std::string> const wrong =
        first_wrong_output(*input.blocks, [&](const TimedBlock& block, std::uint32_t index, std::string_view output) {
            return check_speed_row(block, index, output, tolerance);
        });
    if (wrong)
        return {false, "speed counts only for right values: " + *wrong};
    std::map<std::string, double> ratios;
    Verdict verdict = score_speed(
        *input.blocks, input.speed,
        fmt::format("rows of {} vertices (a mesh of {} triangles)", speed_columns,
                    2 * std::size_t(speed_columns - 1) * (input.blocks->empty() ? 0 : input.blocks->front().count - 1)),
        [](const TimedBlock& block) { return std::string(name_of(speed_function(block.seed))); }, &ratios);
    if (!verdict.passed)
        for (auto const& [function, ratio] : ratios)
            if (ratio > input.speed.full_marks_at)
                verdict.output += fmt::format("{} took {:.1f}x the reference's time: {}\n", function, ratio, advice(function));
    return verdict;
}

}  // namespace

// A block of the speed test that the student's program did not finish: which function it timed,
// on what, and what makes code that slow.
std::string normals_unfinished_block(const std::string& test, const TimedBlock& block)
{
    if (test != "speed")
        return "";
    std::string const function = name_of(speed_function(block.seed));
    std::size_t const vertices = std::size_t(speed_columns) * block.count,
                      triangles = 2 * std::size_t(speed_columns - 1) * (block.count == 0 ? 0 : block.count - 1);
    std::string const reference =
        block.reference_seconds > 0
            ? fmt::format(", where the reference's takes {:.1f} ms (its fastest block of {} here): yours took over {:.0f}x "
                          "its time", 1000 * block.reference_seconds, function, block.student_seconds / block.reference_seconds)
            : "";
    return fmt::format("The block timed {} on a height field of {} vertices and {} triangles: yours used more than {:g} s "
                       "of CPU time{}. A scan of every triangle per vertex is quadratic ({} x {} = {:.1e} steps here): {}.",
                       function, vertices, triangles, block.student_seconds, reference, vertices, triangles,
                       double(vertices) * double(triangles),
                       function == "one_ring" ? "build the rings in one pass over the triangles, appending each triangle to "
                                                "its three vertices' lists"
                                              : "add each triangle's unit normal to its three vertices in one pass over the "
                                                "triangles, then normalise each sum");
}

Verdict judge_normals(const JudgeInput& input)
{
    for (RenderTest const& render : render_tests())
        if (render.name == input.test)
            return judge_render_image(render.mesh.label + " (" + render.name + "): " + render.shows, input);
    if (input.test == "speed")
        return judge_speed(input);
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(1e-4);
    std::string notes;
    for (TestMesh const& mesh : test.meshes)
        if (inconsistently_oriented(mesh))
            notes += "note: " + mesh.label +
                     " is inconsistently oriented (an edge is traversed the same way by two triangles): its normals "
                     "follow the contract's arithmetic, they cannot all point outwards\n";
    Verdict verdict = judge_each_case(input, int(test.meshes.size()), [&](int k, const json& s, const json& r) {
        return test.function == Function::vertex_normals ? check_normals(k, test.meshes[k], s, r, tolerance)
                                                         : check_rings(k, test.meshes[k], s, r);
    });
    verdict.output = notes + verdict.output;
    return verdict;
}

}  // namespace grader
