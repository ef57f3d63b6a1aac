#include "page_template.hpp"

#include <fmt/format.h>
#include <kainjow/mustache.hpp>

#include <stdexcept>

namespace grader {

namespace {

using kainjow::mustache::data;
using kainjow::mustache::mustache;

data mustache_data(const nlohmann::json& value)
{
    switch (value.type()) {
    case nlohmann::json::value_t::object: {
        data object{data::type::object};
        for (auto const& [key, member] : value.items())
            object.set(key, mustache_data(member));
        return object;
    }
    case nlohmann::json::value_t::array: {
        data list{data::type::list};
        for (nlohmann::json const& element : value)
            list.push_back(mustache_data(element));
        return list;
    }
    case nlohmann::json::value_t::string: {
        std::string const& text = value.get_ref<const std::string&>();
        return text.empty() ? data(false) : data(text);
    }
    case nlohmann::json::value_t::boolean: return data(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return data(fmt::format("{:g}", value.get<double>()));
    default: return data(false);
    }
}

std::string render(std::string_view text, const data& view, const char* which)
{
    mustache page{std::string(text)};
    std::string out = page.is_valid() ? page.render(view) : "";
    if (!page.is_valid())
        throw std::logic_error(std::string("the page template ") + which + ": " + page.error_message());
    return out;
}

}  // namespace

std::string render_fragment(std::string_view fragment_template, const nlohmann::json& view)
{
    return render(fragment_template, mustache_data(view), "of a fragment");
}

std::string render_page(const std::string& title, std::string_view body_template, const nlohmann::json& view)
{
    std::string const body = render(body_template, mustache_data(view), "of the body");
    data frame{data::type::object};
    frame.set("title", title);
    frame.set("body", body);
    return render(frame_template(), frame, "frame");
}

}  // namespace grader
