#include "similarity/similarity.hpp"

#include "similarity/compared_text.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace grader {

namespace {

constexpr std::size_t pairs_kept_below = 20;  // below the threshold, the most similar pairs kept for the report

// The own shares of texts indexed as sim saw them, with the stub at `stub` (or -1).
struct OwnShares {
    const SimPercentages& sim;
    int stub;
    double stub_share(int x) const { return stub < 0 ? 0 : sim.of(x, stub); }
    double own_tokens(int x) const { return sim.tokens[x] * (1 - stub_share(x)); }
    double own(int x, int y) const
    {
        double const s = stub_share(x);
        return s >= 1 ? 0 : std::max(0.0, sim.of(x, y) - s) / (1 - s);
    }
    double similarity(int x, int y) const { return std::max(own(x, y), own(y, x)); }
};

}  // namespace

FileSimilarity compare_file(const SimilarityInput& input, const SimOptions& options)
{
    FileSimilarity result;
    result.exercise = input.exercise;
    result.file = input.file;
    result.handed_in = input.handed_in.size();

    // the distinct texts, then the stub and the reference
    std::vector<std::string> texts;
    std::map<std::string, int> index_of;
    std::vector<std::vector<std::string>> students_of;
    for (HandedInText const& h : input.handed_in) {
        if (h.text.size() > most_compared_bytes) {
            result.too_large.push_back(h.student);
            continue;
        }
        if (too_repetitive(h.text)) {
            result.too_repetitive.push_back(h.student);
            continue;
        }
        auto const [it, added] = index_of.try_emplace(h.text, int(texts.size()));
        if (added) {
            texts.push_back(h.text);
            students_of.emplace_back();
        }
        students_of[it->second].push_back(h.student);
    }
    result.distinct = texts.size();
    int const distinct = int(texts.size());
    int const stub = input.stub.empty() ? -1 : int(texts.size());
    if (stub >= 0)
        texts.push_back(input.stub);
    int const reference = input.reference ? int(texts.size()) : -1;
    if (input.reference)
        texts.push_back(*input.reference);
    for (int x = 0; x < distinct; ++x)
        for (std::string const& student : students_of[x])
            result.text_of_student[student] = x;
    result.stub = stub;
    result.reference = reference;
    if (distinct == 0)
        return result;
    std::vector<std::string> as_read;  // as sim is to read them
    for (std::string const& text : texts)
        as_read.push_back(as_compared(text));
    try {
        result.sim = sim_percentages(sim_language_of(input.file), as_read, options);
    } catch (std::runtime_error const& e) {
        result.problem = e.what();
        return result;
    }
    result.texts = std::move(texts);
    OwnShares const shares{result.sim, stub};
    std::vector<bool> compared(distinct);
    for (int x = 0; x < distinct; ++x) {
        compared[x] = shares.own_tokens(x) >= least_own_tokens;
        if (compared[x])
            result.compared += students_of[x].size();
    }

    std::set<std::string> near;
    if (reference >= 0)
        for (int x = 0; x < distinct; ++x)
            if (compared[x])
                if (double const s = shares.similarity(x, reference); s >= input.threshold)
                    for (std::string const& student : students_of[x]) {
                        result.near_reference.push_back({student, s});
                        near.insert(student);
                    }

    auto const add = [&](const std::string& a, const std::string& b, double similarity, double a_in_b, double b_in_a) {
        SimilarPair pair{a, b, similarity, a_in_b, b_in_a,
                         similarity >= input.threshold && near.count(a) && near.count(b)};
        if (pair.b < pair.a) {
            std::swap(pair.a, pair.b);
            std::swap(pair.a_in_b, pair.b_in_a);
        }
        result.pairs.push_back(pair);
    };
    for (int x = 0; x < distinct; ++x) {
        if (!compared[x])
            continue;
        std::vector<std::string> const& group = students_of[x];
        for (std::size_t i = 0; i < group.size(); ++i)  // the same text handed in by several
            for (std::size_t j = i + 1; j < group.size(); ++j)
                add(group[i], group[j], 1, 1, 1);
        for (int y = x + 1; y < distinct; ++y)
            if (compared[y])
                if (double const s = shares.similarity(x, y); s > 0)
                    for (std::string const& a : group)
                        for (std::string const& b : students_of[y])
                            add(a, b, s, shares.own(x, y), shares.own(y, x));
    }

    auto const by_similarity = [](const auto& p, const auto& q) {
        return p.similarity != q.similarity ? p.similarity > q.similarity : std::tie(p.a, p.b) < std::tie(q.a, q.b);
    };
    std::sort(result.pairs.begin(), result.pairs.end(), by_similarity);
    std::size_t const above = std::count_if(result.pairs.begin(), result.pairs.end(),
                                            [&](const SimilarPair& p) { return p.similarity >= input.threshold; });
    result.pairs.resize(std::min(result.pairs.size(), above + pairs_kept_below));
    std::sort(result.near_reference.begin(), result.near_reference.end(), [](const auto& p, const auto& q) {
        return p.similarity != q.similarity ? p.similarity > q.similarity : p.student < q.student;
    });
    return result;
}

}  // namespace grader
