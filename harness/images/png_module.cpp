// The image module: libpng's simplified API behind two C functions (png_module.hpp).
#include "png_module.hpp"

#include <png.h>

#include <cstring>

namespace {

constexpr png_uint_32 largest_side = 1 << 14;  // no image the grader reads or writes is larger

png_image fresh_image()
{
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    return image;
}

}  // namespace

extern "C" bool grader_png_read(const char* path, int* width, int* height, std::vector<std::uint8_t>* rgba,
                                std::string* error)
{
    png_image image = fresh_image();
    if (!png_image_begin_read_from_file(&image, path)) {
        *error = std::string(path) + ": " + image.message;
        return false;
    }
    if (image.width > largest_side || image.height > largest_side) {
        png_image_free(&image);
        *error = std::string(path) + ": an image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                 " pixels, larger than any the grader reads";
        return false;
    }
    image.format = PNG_FORMAT_RGBA;  // grey, palette and RGB alike, alpha 255 where the file has none
    rgba->resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, rgba->data(), 0, nullptr)) {
        *error = std::string(path) + ": " + image.message;
        return false;
    }
    *width = int(image.width);
    *height = int(image.height);
    return true;
}

extern "C" bool grader_png_write(const char* path, int width, int height, const std::uint8_t* rgba, std::string* error)
{
    png_image image = fresh_image();
    image.width = png_uint_32(width);
    image.height = png_uint_32(height);
    image.format = PNG_FORMAT_RGBA;
    // speed over size: a grading writes some 70 small images (0.47 ms each rather than 0.74, 11 %
    // more bytes, the 66 of a submission of the class benchmark written again both ways)
    image.flags |= PNG_IMAGE_FLAG_FAST;
    if (!png_image_write_to_file(&image, path, 0, rgba, 0, nullptr)) {
        *error = std::string(path) + ": " + image.message;
        return false;
    }
    return true;
}
