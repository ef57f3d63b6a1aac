#include "headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <stdexcept>
#include <vector>

namespace grader {

namespace {

class EglContext : public HeadlessContext {
public:
    ~EglContext() override
    {
        if (display_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT)
                eglDestroyContext(display_, context_);
            eglTerminate(display_);
        }
    }

    // Throws with EGL's answer when this platform gives no 3.3 core context.
    void open(EGLenum platform, void* native_display, std::string name)
    {
        backend_ = std::move(name);
        display_ = eglGetPlatformDisplay(platform, native_display, nullptr);
        if (display_ == EGL_NO_DISPLAY)
            throw std::runtime_error("no display (EGL error 0x" + hex(eglGetError()) + ")");
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display_, &major, &minor))
            throw std::runtime_error("eglInitialize failed (0x" + hex(eglGetError()) + ")");
        if (!eglBindAPI(EGL_OPENGL_API))
            throw std::runtime_error("no desktop OpenGL API");
        EGLint const attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
        if (context_ == EGL_NO_CONTEXT)
            throw std::runtime_error("no 3.3 core context (0x" + hex(eglGetError()) + ")");
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw std::runtime_error("cannot make the context current without a surface (0x" + hex(eglGetError()) + ")");
        std::string const missing = gl.load([](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
        if (!missing.empty())
            throw std::runtime_error("missing GL functions: " + missing);
    }

private:
    static std::string hex(EGLint code)
    {
        char text[16];
        std::snprintf(text, sizeof text, "%04x", unsigned(code));
        return text;
    }
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

std::unique_ptr<HeadlessContext> egl_surfaceless()
{
    auto context = std::make_unique<EglContext>();
    context->open(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "EGL surfaceless");
    return context;
}

std::unique_ptr<HeadlessContext> egl_device()
{
    auto const query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!query_devices)
        throw std::runtime_error("no EGL_EXT_device_enumeration");
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (!query_devices(8, devices, &count) || count == 0)
        throw std::runtime_error("no EGL device");
    std::string errors;
    for (EGLint k = 0; k < count; ++k) {
        try {
            auto context = std::make_unique<EglContext>();
            context->open(EGL_PLATFORM_DEVICE_EXT, devices[k], "EGL device");
            return context;
        } catch (std::exception const& e) {
            errors += std::string(errors.empty() ? "" : "; ") + e.what();
        }
    }
    throw std::runtime_error(errors);
}

// OSMesa is loaded only when used: linking it costs every start of the program 60 ms.
class OsmesaContext : public HeadlessContext {
public:
    OsmesaContext()
    {
        backend_ = "OSMesa";
        library_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
        if (!library_)
            throw std::runtime_error(std::string("cannot load libOSMesa.so.8: ") + dlerror());
        auto const create = reinterpret_cast<decltype(&OSMesaCreateContextAttribs)>(dlsym(library_, "OSMesaCreateContextAttribs"));
        auto const make_current = reinterpret_cast<decltype(&OSMesaMakeCurrent)>(dlsym(library_, "OSMesaMakeCurrent"));
        get_proc_ = reinterpret_cast<decltype(&OSMesaGetProcAddress)>(dlsym(library_, "OSMesaGetProcAddress"));
        destroy_ = reinterpret_cast<decltype(&OSMesaDestroyContext)>(dlsym(library_, "OSMesaDestroyContext"));
        if (!create || !make_current || !get_proc_ || !destroy_)
            throw std::runtime_error("libOSMesa lacks OSMesaCreateContextAttribs");
        int const attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        context_ = create(attributes, nullptr);
        if (!context_)
            throw std::runtime_error("no 3.3 core context");
        if (!make_current(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1))  // rendering goes to framebuffers
            throw std::runtime_error("OSMesaMakeCurrent failed");
        auto const get = get_proc_;
        std::string const missing = gl.load([get](const char* name) { return reinterpret_cast<void*>(get(name)); });
        if (!missing.empty())
            throw std::runtime_error("missing GL functions: " + missing);
    }
    ~OsmesaContext() override
    {
        if (context_)
            destroy_(context_);
    }

private:
    void* library_ = nullptr;
    OSMesaContext context_ = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc_ = nullptr;
    decltype(&OSMesaDestroyContext) destroy_ = nullptr;
    unsigned char pixel_[4] = {};
};

std::unique_ptr<HeadlessContext> osmesa() { return std::make_unique<OsmesaContext>(); }

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create()
{
    struct Backend {
        const char* name;
        std::unique_ptr<HeadlessContext> (*open)();
    };
    std::vector<Backend> backends = {{"egl-surfaceless", egl_surfaceless}, {"egl-device", egl_device}, {"osmesa", osmesa}};
    if (char const* forced = std::getenv("GRADER_GL_BACKEND"); forced && *forced) {
        backends.erase(std::remove_if(backends.begin(), backends.end(),
                                      [&](Backend const& b) { return b.name != std::string(forced); }),
                       backends.end());
        if (backends.empty())
            throw std::runtime_error(std::string("GRADER_GL_BACKEND=") + forced +
                                     ": unknown backend (egl-surfaceless, egl-device, osmesa)");
    }
    std::string answers;
    for (Backend const& backend : backends) {
        try {
            return backend.open();
        } catch (std::exception const& e) {
            answers += std::string(answers.empty() ? "" : "; ") + backend.name + ": " + e.what();
        }
    }
    throw std::runtime_error("no OpenGL 3.3 core context: " + answers);
}

std::string HeadlessContext::renderer() const
{
    return reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
}

std::string HeadlessContext::version() const
{
    return reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
}

}  // namespace grader
