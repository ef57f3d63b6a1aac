// A student's render against the reference, forgiving what a different driver or a one-pixel
// edge shift changes and punishing what a wrong formula changes (DESIGN.md):
// - identical pixels: full marks;
// - else a pixel passes when it is within pixel_threshold (0-255, every channel) of some pixel
//   of the other image in its 3x3 neighbourhood, both ways (so a thin highlight that is missing,
//   or one that is extra, fails);
// - the fraction of failing pixels maps linearly to the score: 1 at or below
//   full_marks_below, 0 at or above zero_marks_above;
// - when the failing pixels gather in one blob larger than blob_fraction of the image (a
//   missing highlight, a wrong band), the score is at most blob_cap.
#pragma once

#include "image.hpp"

#include <glm/glm.hpp>

namespace grader {

struct ImageTolerance {
    int pixel_threshold = 4;
    double full_marks_below = 0.002;
    double zero_marks_above = 0.03;
    double blob_fraction = 0.005;
    double blob_cap = 0.25;
};

struct ImageComparison {
    bool identical = false;
    bool same_size = true;
    double score = 0;               // 0..1
    int failing_pixels = 0;
    double failing_fraction = 0;
    int largest_blob = 0;           // pixels in the largest 8-connected group of failing pixels
    double mean_error = 0;          // per pixel, the largest channel difference, 0-255
    double rms_error = 0;
    int max_error = 0;
    glm::ivec2 worst_pixel{0};
    Image difference;               // the reference dimmed, failing pixels red, others differing orange
};

ImageComparison compare_images(const Image& student, const Image& reference, const ImageTolerance& tolerance);

}  // namespace grader
