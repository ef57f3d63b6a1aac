// The image module: OpenImageIO behind two C functions (png_module.hpp).
#include "png_module.hpp"

#include <OpenImageIO/imageio.h>

extern "C" bool grader_png_read(const char* path, int* width, int* height, std::vector<std::uint8_t>* rgba,
                                std::string* error)
{
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
        *error = OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec const& spec = input->spec();
    *width = spec.width;
    *height = spec.height;
    int const channels = spec.nchannels;
    std::vector<std::uint8_t> pixels(std::size_t(spec.width) * spec.height * channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
        *error = input->geterror();
        return false;
    }
    rgba->resize(std::size_t(spec.width) * spec.height * 4);
    for (std::size_t p = 0; p < std::size_t(spec.width) * spec.height; ++p) {
        std::uint8_t const* s = &pixels[p * channels];
        std::uint8_t* d = &(*rgba)[p * 4];
        if (channels >= 3) {
            d[0] = s[0], d[1] = s[1], d[2] = s[2];
            d[3] = channels >= 4 ? s[3] : 255;
        } else {  // grey, with or without alpha
            d[0] = d[1] = d[2] = s[0];
            d[3] = channels == 2 ? s[1] : 255;
        }
    }
    return true;
}

extern "C" bool grader_png_write(const char* path, int width, int height, const std::uint8_t* rgba, std::string* error)
{
    auto output = OIIO::ImageOutput::create(path);
    if (!output) {
        *error = OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec const spec(width, height, 4, OIIO::TypeDesc::UINT8);
    if (!output->open(path, spec) || !output->write_image(OIIO::TypeDesc::UINT8, rgba) || !output->close()) {
        *error = output->geterror();
        return false;
    }
    return true;
}
