// Reading back a JSON document that the grader wrote (a report, a batch's summary), strictly:
// every key asked for must be there with its type, else the error names the file and the key's
// path ("report.json: exercises[2].tests[0].score: missing"). Never a silent default: a key
// renamed on one side is a load error, not a 0.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace grader {

struct JsonShapeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class StrictJson {
public:
    StrictJson(const nlohmann::json& value, std::string file, std::string path = "");

    bool has(const char* key) const;
    StrictJson operator[](const char* key) const;           // a member, which must be there
    std::vector<StrictJson> elements(const char* key) const;  // the elements of a member that is an array
    template <class T>
    T get(const char* key) const
    {
        return (*this)[key].as<T>();
    }
    template <class T>
    T as() const
    {
        try {
            return value_.get<T>();
        } catch (nlohmann::json::exception const&) {
            fail("expected " + expected<T>() + ", found " + value_.type_name());
        }
    }
    [[noreturn]] void fail(const std::string& what) const;
    const std::string& path() const { return path_; }

private:
    template <class T>
    static std::string expected()
    {
        if constexpr (std::is_same_v<T, bool>)
            return "a boolean";
        else if constexpr (std::is_arithmetic_v<T>)
            return "a number";
        else if constexpr (std::is_same_v<T, std::string>)
            return "a string";
        else
            return "an array";
    }
    const nlohmann::json& value_;
    std::string file_, path_;
};

}  // namespace grader
