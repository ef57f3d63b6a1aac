#include "sent_cases.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace grader::cases {

namespace {
bool recording = false;
nlohmann::json recorded = nlohmann::json::object();
bool has_received = false;
nlohmann::json received_lists;
}  // namespace

void record_cases() { recording = true; }
bool recording_cases() { return recording; }
void record(const std::string& list, nlohmann::json cases) { recorded[list] = std::move(cases); }

void write_recorded_cases(const std::string& file)
{
    std::vector<std::uint8_t> const bytes = nlohmann::json::to_cbor(recorded);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out.flush())
        throw std::runtime_error("cannot write the drawn cases to " + file);
}

void receive_cases(const std::string& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw std::runtime_error("cannot read the cases sent by the grader: " + file);
    std::vector<std::uint8_t> const bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    received_lists = nlohmann::json::from_cbor(bytes);
    has_received = true;
}

bool cases_received() { return has_received; }

const nlohmann::json& received(const std::string& list)
{
    auto const it = received_lists.find(list);
    if (it == received_lists.end())
        throw std::runtime_error("the grader sent no cases of " + list);
    return *it;
}

}  // namespace grader::cases
