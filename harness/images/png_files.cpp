#include "png_files.hpp"

#include "png_module.hpp"

#include <dlfcn.h>
#include <mutex>
#include <stdexcept>

namespace grader {

namespace {

struct Module {
    decltype(&grader_png_read) read = nullptr;
    decltype(&grader_png_write) write = nullptr;
};

const Module& load(const std::filesystem::path& path)
{
    static std::once_flag once;
    static Module module;
    static std::string error;
    std::call_once(once, [&] {
        void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!library) {
            error = std::string("cannot load the image module: ") + dlerror();
            return;
        }
        module.read = reinterpret_cast<decltype(&grader_png_read)>(dlsym(library, "grader_png_read"));
        module.write = reinterpret_cast<decltype(&grader_png_write)>(dlsym(library, "grader_png_write"));
        if (!module.read || !module.write)
            error = path.string() + " is not the grader's image module";
    });
    if (!error.empty())
        throw std::runtime_error(error);
    return module;
}

}  // namespace

Image PngFiles::read(const std::filesystem::path& path) const
{
    Image image;
    std::string error;
    if (!load(module_).read(path.c_str(), &image.width, &image.height, &image.rgba, &error))
        throw std::runtime_error(path.string() + ": " + error);
    return image;
}

void PngFiles::write(const std::filesystem::path& path, const Image& image) const
{
    std::string error;
    if (path.has_parent_path())
        std::filesystem::create_directories(path.parent_path());
    if (!load(module_).write(path.c_str(), image.width, image.height, image.rgba.data(), &error))
        throw std::runtime_error(path.string() + ": " + error);
}

}  // namespace grader
