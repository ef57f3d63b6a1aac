#include "rubric.hpp"

#include "catalog/catalog.hpp"
#include "files/whole_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

namespace grader {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string type_name(const json& j)
{
    if (j.is_number())
        return "a number";
    if (j.is_string())
        return "a string";
    if (j.is_boolean())
        return "a boolean";
    if (j.is_null())
        return "null";
    if (j.is_array())
        return "an array";
    return "an object";
}

std::string join(const std::vector<std::string>& words)
{
    std::string all;
    for (std::string const& w : words)
        all += (all.empty() ? "" : ", ") + w;
    return all;
}

// Reads one JSON object, checking its keys and the types of its values; every message names
// the file and the key path.
class Reader {
public:
    Reader(const json& object, std::string path, std::string file, std::vector<std::string> allowed)
        : object_(object), path_(std::move(path)), file_(std::move(file))
    {
        if (!object_.is_object())
            fail(path_, "expected an object, found " + type_name(object_));
        for (auto const& [key, value] : object_.items())
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
                fail(child(key), "unknown key; allowed here: " + join(allowed));
    }

    [[noreturn]] void fail(const std::string& path, const std::string& message) const
    {
        throw RubricError(file_ + ": " + (path.empty() ? "" : path + ": ") + message);
    }
    std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    bool has(const std::string& key) const { return object_.contains(key); }
    const json& at(const std::string& key) const { return object_.at(key); }
    const std::string& file() const { return file_; }

    // A number within [minimum, maximum] (above the minimum when it is exclusive).
    double number(const std::string& key, double fallback, double minimum, double maximum, bool exclusive = false) const
    {
        if (!has(key))
            return fallback;
        json const& value = at(key);
        auto const shown = [](const json& j) {
            double const x = j.is_number() ? j.get<double>() : 0;
            if (j.is_number() && x == std::floor(x) && std::abs(x) < 1e15)
                return std::to_string(static_cast<long long>(x));
            std::string const text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
            return text.size() <= 60 ? text : text.substr(0, 40) + "... (" + std::to_string(text.size()) + " characters)";
        };
        if (!value.is_number())
            fail(child(key), "expected a number, found " + type_name(value) + " " + shown(value));
        double const x = value.get<double>();
        if (exclusive ? x <= minimum : x < minimum)
            fail(child(key), "must be " + std::string(exclusive ? "greater than " : "at least ") + shown(minimum) +
                                 ", found " + shown(value));
        if (x > maximum)
            fail(child(key), "must be at most " + shown(maximum) + ", found " + shown(value));
        return x;
    }
    std::string string(const std::string& key, const std::string& fallback = "") const
    {
        if (!has(key))
            return fallback;
        if (!at(key).is_string())
            fail(child(key), "expected a string, found " + type_name(at(key)));
        return at(key).get<std::string>();
    }
    const json& required_object(const std::string& key) const
    {
        if (!has(key))
            fail(path_, "missing key \"" + key + "\"");
        if (!at(key).is_object())
            fail(child(key), "expected an object, found " + type_name(at(key)));
        return at(key);
    }

private:
    const json& object_;
    std::string path_, file_;
};

Limits read_limits(const Reader& parent, const std::string& key, Limits limits)
{
    if (!parent.has(key))
        return limits;
    Reader const r(parent.at(key), parent.child(key), parent.file(), {"time_s", "memory_mb", "output_kb", "scratch_mb"});
    limits.time_s = r.number("time_s", limits.time_s, 0, 600, true);
    limits.memory_mb = int(r.number("memory_mb", limits.memory_mb, 16, 65536));
    limits.output_kb = int(r.number("output_kb", limits.output_kb, 1, 1 << 20));
    limits.scratch_mb = int(r.number("scratch_mb", limits.scratch_mb, 1, 65536));
    return limits;
}

ImageTolerance read_image_tolerance(const Reader& parent, ImageTolerance tolerance)
{
    if (!parent.has("image"))
        return tolerance;
    Reader const r(parent.at("image"), parent.child("image"), parent.file(),
                   {"pixel_threshold", "full_marks_below", "zero_marks_above", "blob_fraction", "blob_cap"});
    tolerance.pixel_threshold = int(r.number("pixel_threshold", tolerance.pixel_threshold, 0, 255));
    tolerance.full_marks_below = r.number("full_marks_below", tolerance.full_marks_below, 0, 1);
    tolerance.zero_marks_above = r.number("zero_marks_above", tolerance.zero_marks_above, 0, 1, true);
    tolerance.blob_fraction = r.number("blob_fraction", tolerance.blob_fraction, 0, 1);
    tolerance.blob_cap = r.number("blob_cap", tolerance.blob_cap, 0, 1);
    if (tolerance.full_marks_below >= tolerance.zero_marks_above)
        r.fail(r.child("full_marks_below"), "must be less than zero_marks_above");
    return tolerance;
}

SpeedBounds read_speed(const Reader& parent)
{
    SpeedBounds speed;
    if (!parent.has("speed"))
        return speed;
    Reader const r(parent.at("speed"), parent.child("speed"), parent.file(), {"full_marks_at", "zero_marks_at", "block_time_s"});
    speed.full_marks_at = r.number("full_marks_at", speed.full_marks_at, 0, 1000, true);
    speed.zero_marks_at = r.number("zero_marks_at", speed.zero_marks_at, 0, 1000, true);
    if (speed.full_marks_at >= speed.zero_marks_at)
        r.fail(r.child("full_marks_at"), "must be less than zero_marks_at");
    if (r.has("block_time_s"))
        speed.block_time_s = r.number("block_time_s", 1, 0.01, 3600);
    return speed;
}

Visibility read_visibility(const Reader& r, Visibility fallback)
{
    if (!r.has("visibility"))
        return fallback;
    std::string const value = r.string("visibility");
    for (Visibility v : {Visibility::visible, Visibility::hidden, Visibility::after_due_date, Visibility::after_published})
        if (value == to_string(v))
            return v;
    r.fail(r.child("visibility"),
           "unknown visibility \"" + value + "\"; use visible, hidden, after_due_date or after_published");
}

std::pair<int, int> line_and_column(const std::string& text, std::size_t byte)
{
    int line = 1, column = 1;
    for (std::size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
        if (text[k] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

}  // namespace

double RubricExercise::max_score() const
{
    double total = 0;
    for (RubricTest const& test : tests)
        total += test.points;
    return total;
}

const RubricExercise* Rubric::find(const std::string& name) const
{
    for (RubricExercise const& exercise : exercises)
        if (exercise.name == name)
            return &exercise;
    return nullptr;
}

double Rubric::max_score() const
{
    double total = 0;
    for (RubricExercise const& exercise : exercises)
        total += exercise.max_score();
    return total;
}

namespace {

// JSON's parser keeps the last of two equal keys; a rubric that gives one twice is refused,
// naming the key's path (the parser's callback sees the keys before their values).
json::parser_callback_t refuse_duplicate_keys(const std::string& file)
{
    struct Frame {
        std::set<std::string> keys;
        std::string key;  // the one whose value is being read
    };
    auto frames = std::make_shared<std::vector<Frame>>();
    return [frames, file](int, json::parse_event_t event, json& parsed) {
        switch (event) {
        case json::parse_event_t::object_start: frames->emplace_back(); break;
        case json::parse_event_t::object_end: frames->pop_back(); break;
        case json::parse_event_t::key: {
            std::string const key = parsed.get<std::string>();
            std::string path;
            for (Frame const& f : *frames)
                path += (f.key.empty() || &f == &frames->back() ? "" : f.key + ".");
            if (!frames->back().keys.insert(key).second)
                throw RubricError(file + ": " + path + key + ": given twice (JSON keeps only the last; say it once)");
            frames->back().key = key;
            break;
        }
        default: break;
        }
        return true;
    };
}

}  // namespace

Rubric parse_rubric(const std::string& text, const std::filesystem::path& path)
{
    std::string const file = path.filename().string();
    json root;
    try {
        root = json::parse(text, refuse_duplicate_keys(file));
    } catch (json::parse_error const& e) {
        auto const [line, column] = line_and_column(text, e.byte);
        std::string message = e.what();
        if (auto const at = message.find("syntax error"); at != std::string::npos)
            message = message.substr(at);
        throw RubricError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message);
    }

    Reader const top(root, "", file, {"course", "description", "limits", "similarity", "exercises"});
    std::string const course = top.string("course");
    top.string("description");
    Limits const default_limits = read_limits(top, "limits", Limits{});
    json const& exercises = top.required_object("exercises");
    if (exercises.empty())
        top.fail("exercises", "no exercise: name at least one of " + known_exercise_names());

    Rubric rubric;
    rubric.path = path;
    rubric.course = course;
    if (top.has("similarity")) {
        Reader const similarity(top.at("similarity"), "similarity", file, {"report_above"});
        rubric.similarity.report_above = similarity.number("report_above", 0.6, 0, 1, true);
    }
    for (auto const& [name, body] : exercises.items()) {
        std::string const where = "exercises." + name;
        ExerciseSpec const* spec = find_exercise(name);
        if (!spec)
            top.fail(where, "unknown exercise; the harness has " + known_exercise_names());
        Reader const r(body, where, file, {"description", "limits", "visibility", "image", "tests"});
        r.string("description");
        Visibility const exercise_visibility = read_visibility(r, Visibility::visible);
        ImageTolerance const exercise_image = read_image_tolerance(r, ImageTolerance{});

        RubricExercise exercise;
        exercise.name = name;
        exercise.limits = read_limits(r, "limits", default_limits);
        json const& tests = r.required_object("tests");
        if (tests.empty())
            r.fail(r.child("tests"), "no test: name at least one of " + join(spec->tests));
        for (auto const& [test_name, test_body] : tests.items()) {
            std::string const test_where = where + ".tests." + test_name;
            if (std::find(spec->tests.begin(), spec->tests.end(), test_name) == spec->tests.end())
                r.fail(test_where, "unknown test; " + name + " has " + join(spec->tests));
            Reader const t(test_body, test_where, file, {"points", "tolerance", "image", "speed", "description", "visibility"});
            if (!t.has("points"))
                t.fail(test_where, "missing key \"points\"");
            RubricTest test;
            test.name = test_name;
            test.points = t.number("points", 0, 0, 1000);
            if (t.has("tolerance"))
                test.tolerance = t.number("tolerance", 0, 0, 1e6, true);
            test.description = t.string("description");
            test.visibility = read_visibility(t, exercise_visibility);
            test.image = read_image_tolerance(t, exercise_image);
            test.speed = read_speed(t);
            test.timed = t.has("speed");
            exercise.tests.push_back(test);
        }
        rubric.exercises.push_back(exercise);
    }
    return rubric;
}

Rubric load_rubric(const std::filesystem::path& path)
{
    constexpr std::uintmax_t largest_rubric = 1 << 20;
    std::error_code ec;
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
        throw RubricError(path.string() + ": not a file (a rubric is a JSON file: grader.json)");
    if (std::uintmax_t const size = fs::file_size(path, ec); !ec && size > largest_rubric)
        throw RubricError(path.string() + ": " + std::to_string(size) + " bytes; a rubric has at most 1 MiB");
    std::optional<std::string> const text = read_whole_file(path);
    if (!text)
        throw RubricError(path.string() + ": cannot read the rubric");
    return parse_rubric(*text, path);
}

}  // namespace grader
