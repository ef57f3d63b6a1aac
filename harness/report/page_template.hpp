// The HTML pages (the class report, a student's page, the speed charts) are mustache templates,
// harness/report/templates/*.html.mustache, built into the grader (page_templates.cpp, made by
// harness/CMakeLists.txt), and filled from a JSON view of what they show. kainjow's mustache
// (Debian's libkainjow-mustache-dev: one header, the mustache spec, HTML escaping by default):
// every value is escaped unless a template asks for it raw with {{{...}}}, which only the frame
// does, for the body the grader rendered itself.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace grader {

std::string_view frame_template();         // the page around a body: title, style, script
std::string_view class_report_template();  // OUT/index.html of a batch
std::string_view student_page_template();  // OUT/students/STUDENT/index.html
std::string_view charts_page_template();   // the charts' index.html
std::string_view gradescope_render_template();  // a render test's output in Gradescope
std::string_view similarity_template();         // OUT/similarity.html: the pairs
std::string_view similarity_pair_template();    // OUT/similarity/EXERCISE/N.html: two files side by side
std::string_view class_speed_template();        // OUT/speed.html: speed against accuracy, a point per student

// `body_template` filled from `view`, inside the frame with `title`. An empty string in the view
// is false in a section ({{#note}}...{{/note}} shows nothing for ""). Throws std::logic_error
// naming the template's error (a broken template is the harness's bug).
std::string render_page(const std::string& title, std::string_view body_template, const nlohmann::json& view);
// `fragment_template` filled from `view`, with no frame around it.
std::string render_fragment(std::string_view fragment_template, const nlohmann::json& view);

}  // namespace grader
