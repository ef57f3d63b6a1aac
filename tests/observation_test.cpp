// The protocol between the test program and the grader, and the value codec.
#include "observation/observation_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <unistd.h>

namespace grader {
namespace {

TEST(Codec, FloatsRoundTripExactlyWithNanAndInfinities)
{
    float const values[] = {0.1f, -3.5e-12f, 1e30f, std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
    for (float x : values) {
        float const back = decode_float(json::parse(encode(x).dump()));
        if (std::isnan(x))
            EXPECT_TRUE(std::isnan(back));
        else
            EXPECT_EQ(back, x);
    }
    EXPECT_TRUE(encode(std::optional<glm::vec3>()).is_null()) << "nullopt and NaN must differ";
    EXPECT_EQ(encode(std::optional<float>(std::nanf(""))), "nan");
}

// An image's pixels come as base64 (every byte value, and any length's padding, back as sent);
// a character outside its alphabet, the NUL byte too, is a decode error, not a pixel.
TEST(Codec, ImagesRoundTripAndAnythingButBase64IsRefused)
{
    for (int width : {1, 2, 3, 64}) {
        Image image{width, 1, {}};
        for (int k = 0; k < 4 * width; ++k)
            image.rgba.push_back(std::uint8_t(k * 67 + 13));
        EXPECT_EQ(decode_image(encode(image)).rgba, image.rgba) << width;
    }
    Image all{64, 1, {}};
    for (int k = 0; k < 256; ++k)
        all.rgba.push_back(std::uint8_t(k));
    EXPECT_EQ(decode_image(encode(all)).rgba, all.rgba);
    json j = encode(Image{1, 1, {1, 2, 3, 4}});
    ASSERT_EQ(j["rgba"], "AQIDBA==");
    for (std::string bad : {std::string("AQI*BA=="), std::string("AQI\0BA==", 8), std::string("AQI\xc3" "BA==")}) {
        j["rgba"] = bad;  // the right length: only the character makes it wrong
        EXPECT_THROW(decode_image(j), DecodeError) << bad;
    }
}

TEST(Codec, MatricesAreColumnMajor)
{
    glm::mat4 m(0.0f);
    m[3][0] = 7;  // column 3, row 0
    json const j = encode(m);
    EXPECT_EQ(j[12], 7);
    EXPECT_EQ((decode_mat<4, 4>(j)), m);
    EXPECT_THROW((decode_mat<4, 4>(json::array({1, 2}))), DecodeError);
    EXPECT_THROW(decode_float("seven"), DecodeError);
    EXPECT_THROW((decode_vec<2, int>(json::array({1.5, 2}))), DecodeError);
}

TEST(ObservationStream, WhatTheWriterWritesTheReaderReadsInAnyChunks)
{
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    {
        ObservationWriter out(fds[1]);
        out.begin("a");
        out.value(0, encode(glm::vec3(1, 2, 3)));
        out.value(1, nullptr);
        out.end("a");
        out.begin("b");
        out.error("threw an exception: boom");
        out.end("b");
        out.begin("c");
    }
    close(fds[1]);
    std::string bytes(4096, '\0');
    bytes.resize(std::size_t(read(fds[0], bytes.data(), bytes.size())));
    close(fds[0]);

    ObservationReader reader;
    for (char c : bytes)  // one byte at a time: lines split anywhere
        reader.feed(std::string_view(&c, 1));
    reader.finish();
    auto const& tests = reader.tests();
    EXPECT_TRUE(tests.at("a").ended);
    EXPECT_EQ(tests.at("a").values.at(0), json::array({1.0, 2.0, 3.0}));
    EXPECT_TRUE(tests.at("a").values.at(1).is_null());
    EXPECT_EQ(tests.at("b").error, "threw an exception: boom");
    EXPECT_TRUE(tests.at("c").begun);
    EXPECT_FALSE(tests.at("c").ended);
    EXPECT_EQ(reader.current_test(), "c");
    EXPECT_EQ(reader.begun_count(), 3);
}

TEST(ObservationStream, ForgedOrBrokenLinesAreProblemsOfTheTestInProgress)
{
    ObservationReader reader;
    reader.feed("{\"case\":0,\"value\":1}\n");  // outside any test: ignored
    reader.feed("{\"begin\":\"t\"}\n{\"case\":0,\"value\":1}\n{\"case\":0,\"value\":2}\n{\"end\":\"t\"}\n");
    reader.feed("{\"begin\":\"u\"}\nnot json\n{\"end\":\"u\"}\n");
    reader.feed("{\"begin\":\"v\"}\n{\"end\":\"w\"}\n");
    reader.finish();
    EXPECT_EQ(reader.tests().at("t").protocol_problem, "case 0 was observed twice");
    EXPECT_EQ(reader.tests().at("t").values.at(0), 1) << "the first value stands";
    EXPECT_EQ(reader.tests().at("u").protocol_problem, "the test program wrote an unreadable observation line");
    EXPECT_EQ(reader.tests().at("v").protocol_problem, "the test program ended a test it had not begun");
    EXPECT_FALSE(reader.tests().at("v").ended);
}

// Red team 10: a value nested 500000 deep crashed the grader (its stack, where the value was
// printed). A line nested deeper than the reader takes is the test's problem; strings that hold
// brackets are not nesting.
TEST(ObservationStream, AValueNestedTooDeepIsAProblemOfItsTestNotACrash)
{
    ObservationReader reader;
    std::string const deep = std::string(500000, '[') + "0" + std::string(500000, ']');
    reader.feed("{\"begin\":\"t\"}\n{\"case\":0,\"value\":" + deep + "}\n{\"end\":\"t\"}\n");
    std::string const brackets_in_a_string = "\"" + std::string(100, '[') + "\\\"" + std::string(100, '{') + "\"";
    reader.feed("{\"begin\":\"u\"}\n{\"case\":0,\"value\":[[[1]],{\"a\":" + brackets_in_a_string +
                "}]}\n{\"end\":\"u\"}\n");
    reader.finish();
    EXPECT_EQ(reader.tests().at("t").protocol_problem,
              "the test program wrote an observation nested deeper than 32 levels");
    EXPECT_TRUE(reader.tests().at("t").values.empty());
    EXPECT_EQ(reader.tests().at("u").protocol_problem, "");
    EXPECT_EQ(reader.tests().at("u").values.at(0)[0][0][0], 1);
}

}  // namespace
}  // namespace grader
