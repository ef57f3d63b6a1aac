#include "strict_json.hpp"

namespace grader {

StrictJson::StrictJson(const nlohmann::json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path))
{
}

bool StrictJson::has(const char* key) const { return value_.is_object() && value_.contains(key); }

StrictJson StrictJson::operator[](const char* key) const
{
    std::string const inner = path_.empty() ? key : path_ + "." + key;
    if (!value_.is_object())
        fail(std::string("expected an object holding \"") + key + "\", found " + value_.type_name());
    auto const it = value_.find(key);
    if (it == value_.end())
        StrictJson(value_, file_, inner).fail("missing");
    return StrictJson(*it, file_, inner);
}

std::vector<StrictJson> StrictJson::elements(const char* key) const
{
    StrictJson const array = (*this)[key];
    if (!array.value_.is_array())
        array.fail(std::string("expected an array, found ") + array.value_.type_name());
    std::vector<StrictJson> all;
    for (std::size_t k = 0; k < array.value_.size(); ++k)
        all.emplace_back(array.value_[k], file_, array.path_ + "[" + std::to_string(k) + "]");
    return all;
}

void StrictJson::fail(const std::string& what) const
{
    throw JsonShapeError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
}

}  // namespace grader
