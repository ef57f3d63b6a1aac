// grader.json mutated at random, many times: every mutation loads, or is refused with a
// RubricError naming the file, never another exception or a crash. The mutations are drawn
// from a fixed seed (the failing one is printed with its text), as an instructor's slip would
// make them: a key removed or renamed, a value of another type or far out of range, a key
// written twice, the text cut short or with bytes in it, objects nested deep.
#include "rubric/rubric.hpp"

#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>
#include <string>
#include <vector>

namespace grader {
namespace {

using json = nlohmann::json;

// A node of the document, drawn at random: its parent's pointer and its key (or index).
json::json_pointer random_node(const json& root, std::mt19937& draw)
{
    json::json_pointer at;
    json const* node = &root;
    while (node->is_structured() && !node->empty() && draw() % 4 != 0) {
        std::size_t const k = draw() % node->size();
        if (node->is_object()) {
            auto it = node->begin();
            std::advance(it, k);
            at /= it.key();
            node = &it.value();
        } else {
            at /= k;
            node = &(*node)[k];
        }
    }
    return at;
}

json strange_value(std::mt19937& draw)
{
    switch (draw() % 12) {
    case 0: return nullptr;
    case 1: return true;
    case 2: return -1;
    case 3: return 0;
    case 4: return 1e308;
    case 5: return -1e308;
    case 6: return 4.9e-324;
    case 7: return "";
    case 8: return std::string(5000, 'x');
    case 9: return json::array({1, "two", nullptr});
    case 10: return json::object({{"unknown", 1}});
    default: return 18446744073709551615ull;
    }
}

std::string mutated(const std::string& text, const json& rubric, std::mt19937& draw)
{
    switch (draw() % 6) {
    case 0: {  // a value replaced
        json copy = rubric;
        json::json_pointer const at = random_node(copy, draw);
        copy[at] = strange_value(draw);
        return copy.dump(2);
    }
    case 1: {  // a key removed
        json copy = rubric;
        json::json_pointer const at = random_node(copy, draw);
        if (at.empty())
            return "{}";
        json& parent = copy[at.parent_pointer()];
        if (parent.is_object())
            parent.erase(at.back());
        else
            parent.erase(std::stoul(at.back()));
        return copy.dump(2);
    }
    case 2: {  // a key written twice, the second time with a strange value
        std::size_t const at = text.find("\": ", draw() % text.size());
        if (at == std::string::npos)
            return text;
        std::size_t const key = text.rfind('"', at - 1);
        std::size_t const line_end = text.find('\n', at);
        return text.substr(0, line_end) + "\n" + text.substr(key, at + 3 - key) + strange_value(draw).dump() + "," +
               text.substr(line_end);
    }
    case 3:  // cut short
        return text.substr(0, draw() % text.size());
    case 4: {  // bytes in it
        std::string t = text;
        for (int k = 0; k < 3; ++k)
            t[draw() % t.size()] = char(draw() % 256);
        return t;
    }
    default: {  // nested deep
        json copy = rubric;
        json deep = 1;
        for (int k = 0; k < int(draw() % 3000); ++k)
            deep = json::array({deep});
        copy[random_node(copy, draw)] = deep;
        return copy.dump();
    }
    }
}

TEST(RubricFuzz, EveryMutationLoadsOrIsRefusedNamingTheFile)
{
    std::string const text = testing::read_file(testing::repository() / "grader.json");
    json const rubric = json::parse(text);
    std::mt19937 draw(20261223);
    int refused = 0, loaded = 0;
    for (int round = 0; round < 1500; ++round) {
        std::string const candidate = mutated(text, rubric, draw);
        try {
            Rubric const r = parse_rubric(candidate, "fuzzed/rubric-under-test.json");
            ++loaded;
            for (RubricExercise const& e : r.exercises)  // what loads is in range
                for (RubricTest const& t : e.tests)
                    ASSERT_TRUE(t.points >= 0 && t.points <= 1000) << round << ": " << t.points << "\n" << candidate;
        } catch (RubricError const& e) {
            ++refused;
            std::string const message = e.what();
            ASSERT_EQ(message.rfind("rubric-under-test.json", 0), 0u) << round << ": the message names the file: " << message;
            ASSERT_LT(message.size(), 400u) << round << ": a message of a line or two, whatever the value: " << message;
        } catch (std::exception const& e) {
            FAIL() << round << ": not a RubricError: " << e.what() << "\n" << candidate.substr(0, 2000);
        }
    }
    EXPECT_GT(refused, 500);  // the mutations do make mistakes, and some still load
    EXPECT_GT(loaded, 50);
}

// Through the command: a refused rubric is a usage error (2) with one line naming it.
TEST(RubricFuzz, TheCommandSaysWhichRubricIsWrong)
{
    std::string const text = testing::read_file(testing::repository() / "grader.json");
    json const rubric = json::parse(text);
    std::mt19937 draw(7);
    std::filesystem::path const folder = testing::fresh_folder("rubric-fuzz");
    for (int round = 0; round < 12; ++round) {
        std::filesystem::path const file = folder / ("grader-" + std::to_string(round) + ".json");
        testing::write_file(file, mutated(text, rubric, draw));
        testing::GraderRun const run = testing::run_grader({"list", "--rubric", file.string()});
        ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 2) << round << ": exit " << run.exit_code << "\n" << run.output;
        if (run.exit_code == 2)
            EXPECT_NE(run.output.find(file.filename().string()), std::string::npos) << run.output;
    }
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace grader
