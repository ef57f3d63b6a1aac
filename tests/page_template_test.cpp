// The HTML pages' templates (report/page_template.hpp): each one renders, a value is escaped, an
// empty string is false in a section; and the CSV writer quotes as RFC 4180 says.
#include "files/csv.hpp"
#include "report/page_template.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

TEST(PageTemplate, EveryTemplateRendersAnEmptyView)
{
    for (std::string_view page : {class_report_template(), student_page_template(), charts_page_template()}) {
        std::string const html = render_page("a title", page, nlohmann::json::object());
        EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u) << html.substr(0, 80);
        EXPECT_NE(html.find("<title>a title</title>"), std::string::npos);
    }
}

TEST(PageTemplate, ValuesAreEscapedAndEmptyStringsAreFalse)
{
    std::string const html = render_page("<b>", "[{{text}}]{{#empty}}shown{{/empty}}{{^empty}}hidden{{/empty}}{{#n}}{{n}}{{/n}}",
                                         {{"text", "<script>&\"'"}, {"empty", ""}, {"n", 2.5}});
    EXPECT_NE(html.find("<title>&lt;b&gt;</title>"), std::string::npos);
    EXPECT_NE(html.find("[&lt;script&gt;&amp;&quot;&apos;]hidden2.5"), std::string::npos) << html;
}

TEST(PageTemplate, ABrokenTemplateIsTheHarnesssError)
{
    EXPECT_THROW(render_page("t", "{{#open}} never closed", nlohmann::json::object()), std::logic_error);
}

TEST(Csv, QuotesWhatNeedsItAndDoublesQuotes)
{
    EXPECT_EQ(csv_field("plain"), "plain");
    EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
    EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(csv_row({"x", "1,5", ""}), "x,\"1,5\",\n");
    EXPECT_EQ(csv_field("-C2-C3"), "'-C2-C3") << "a formula is text (red team 11: a student's folder name)";
    EXPECT_EQ(csv_field("=HYPERLINK(\"x\")"), "\"'=HYPERLINK(\"\"x\"\")\"");
    EXPECT_EQ(csv_field("@SUM(A1)"), "'@SUM(A1)");
    EXPECT_EQ(csv_field("-0.5"), "-0.5") << "a number stays a number";
    EXPECT_EQ(csv_field("+3"), "+3");
}

}  // namespace
}  // namespace grader
