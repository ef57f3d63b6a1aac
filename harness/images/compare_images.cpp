#include "compare_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace grader {

namespace {

int channel_error(const std::uint8_t* a, const std::uint8_t* b)
{
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Whether the pixel (x, y) of `image` is within threshold of some pixel of `other` around it.
bool matched_nearby(const Image& image, const Image& other, int x, int y, int threshold)
{
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int const qx = x + dx, qy = y + dy;
            if (qx >= 0 && qy >= 0 && qx < other.width && qy < other.height &&
                channel_error(image.at(x, y), other.at(qx, qy)) <= threshold)
                return true;
        }
    return false;
}

int largest_blob(const std::vector<char>& failing, int width, int height)
{
    std::vector<char> seen(failing.size(), 0);
    std::vector<int> stack;
    int largest = 0;
    for (int start = 0; start < width * height; ++start) {
        if (!failing[start] || seen[start])
            continue;
        int size = 0;
        stack = {start};
        seen[start] = 1;
        while (!stack.empty()) {
            int const p = stack.back();
            stack.pop_back();
            ++size;
            int const x = p % width, y = p / width;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int const qx = x + dx, qy = y + dy, q = qy * width + qx;
                    if (qx >= 0 && qy >= 0 && qx < width && qy < height && failing[q] && !seen[q]) {
                        seen[q] = 1;
                        stack.push_back(q);
                    }
                }
        }
        largest = std::max(largest, size);
    }
    return largest;
}

}  // namespace

ImageComparison compare_images(const Image& student, const Image& reference, const ImageTolerance& tolerance)
{
    ImageComparison result;
    if (student.width != reference.width || student.height != reference.height) {
        result.same_size = false;
        result.failing_fraction = 1;
        result.difference = reference;
        return result;
    }
    int const width = reference.width, height = reference.height, count = width * height;
    result.identical = student.rgba == reference.rgba;
    result.difference = Image{width, height, std::vector<std::uint8_t>(std::size_t(count) * 4, 255)};

    std::vector<char> failing(std::size_t(count), 0);
    double sum = 0, sum_squares = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            int const error = channel_error(student.at(x, y), reference.at(x, y));
            sum += error;
            sum_squares += double(error) * error;
            if (error > result.max_error) {
                result.max_error = error;
                result.worst_pixel = {x, y};
            }
            bool const fails = error > tolerance.pixel_threshold &&
                               !(matched_nearby(student, reference, x, y, tolerance.pixel_threshold) &&
                                 matched_nearby(reference, student, x, y, tolerance.pixel_threshold));
            failing[std::size_t(y) * width + x] = fails;
            result.failing_pixels += fails;

            std::uint8_t const* r = reference.at(x, y);
            std::uint8_t* d = result.difference.at(x, y);
            auto const grey = std::uint8_t(20 + (r[0] * 30 + r[1] * 59 + r[2] * 11) / 400);  // dimmed luminance
            d[0] = d[1] = d[2] = grey;
            if (fails) {
                d[0] = 255;
                d[1] = d[2] = 32;
            } else if (error > 0) {
                d[0] = 255;
                d[1] = std::uint8_t(std::min(255, 120 + error * 8));
                d[2] = 0;
            }
        }
    result.mean_error = sum / count;
    result.rms_error = std::sqrt(sum_squares / count);
    result.failing_fraction = double(result.failing_pixels) / count;
    result.largest_blob = largest_blob(failing, width, height);

    if (result.identical) {
        result.score = 1;
        return result;
    }
    double const f = result.failing_fraction, low = tolerance.full_marks_below, high = tolerance.zero_marks_above;
    result.score = f <= low ? 1 : f >= high ? 0 : (high - f) / (high - low);
    if (result.largest_blob > tolerance.blob_fraction * count)
        result.score = std::min(result.score, tolerance.blob_cap);
    return result;
}

}  // namespace grader
