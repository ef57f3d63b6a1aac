// The render metric: what a driver changes passes, what a formula changes fails.
#include "images/compare_images.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

Image filled(int size, std::uint8_t value)
{
    return Image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4, value)};
}

void paint(Image& image, int x0, int y0, int x1, int y1, std::uint8_t value)
{
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c)
                image.at(x, y)[c] = value;
}

TEST(CompareImages, IdenticalImagesScoreFullMarks)
{
    Image const a = filled(32, 100);
    ImageComparison const c = compare_images(a, a, ImageTolerance{});
    EXPECT_TRUE(c.identical);
    EXPECT_EQ(c.score, 1);
    EXPECT_EQ(c.failing_pixels, 0);
    EXPECT_EQ(c.max_error, 0);
}

TEST(CompareImages, SmallDifferencesAndOnePixelEdgeShiftsPass)
{
    Image reference = filled(32, 50), student = filled(32, 50);
    paint(reference, 10, 10, 20, 20, 200);
    paint(student, 11, 10, 21, 20, 203);  // shifted by a pixel, 3 levels brighter
    ImageComparison const c = compare_images(student, reference, ImageTolerance{});
    EXPECT_FALSE(c.identical);
    EXPECT_EQ(c.failing_pixels, 0);
    EXPECT_EQ(c.score, 1);
    EXPECT_EQ(c.max_error, 153);
}

TEST(CompareImages, AMissingFeatureFailsAndIsCappedAsABlob)
{
    Image reference = filled(64, 50), student = filled(64, 50);
    paint(reference, 20, 20, 26, 26, 250);  // a highlight of 36 pixels, 0.9 % of the image
    ImageComparison const c = compare_images(student, reference, ImageTolerance{});
    EXPECT_EQ(c.failing_pixels, 36);
    EXPECT_EQ(c.largest_blob, 36);
    EXPECT_LE(c.score, ImageTolerance{}.blob_cap);
    EXPECT_EQ(c.worst_pixel, glm::ivec2(20, 20));
    std::uint8_t const* marked = c.difference.at(22, 22);
    EXPECT_EQ(marked[0], 255);
    EXPECT_EQ(marked[1], 32);
}

TEST(CompareImages, TheFailingFractionMapsLinearlyBetweenTheBounds)
{
    ImageTolerance tolerance;
    tolerance.blob_fraction = 1;  // no cap: scattered failures
    Image reference = filled(100, 50), student = filled(100, 50);
    for (int k = 0; k < 150; ++k)  // 1.5 % of the pixels, isolated from each other
        student.at((k % 30) * 3, (k / 30) * 3 + 50)[0] = 250;
    ImageComparison const c = compare_images(student, reference, tolerance);
    EXPECT_EQ(c.failing_pixels, 150);
    EXPECT_NEAR(c.score, (0.03 - 0.015) / (0.03 - 0.002), 1e-9);
    EXPECT_EQ(c.largest_blob, 1);
}

TEST(CompareImages, ImagesOfDifferentSizesScoreZero)
{
    ImageComparison const c = compare_images(filled(16, 0), filled(32, 0), ImageTolerance{});
    EXPECT_FALSE(c.same_size);
    EXPECT_EQ(c.score, 0);
}

}  // namespace
}  // namespace grader
