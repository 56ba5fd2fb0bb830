// EGL context creation (see context.hpp).
#include "context.hpp"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <vector>

#include <volfuse/error.hpp>

namespace volfuse::gl {
namespace {

bool has_extension(const char* list, const char* name) {
    if (!list)
        return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

// The first EGL device that is not Mesa's software device, or EGL_NO_DEVICE_EXT.
EGLDeviceEXT hardware_device() {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!query_devices || !query_string)
        return EGL_NO_DEVICE_EXT;
    EGLint count = 0;
    if (!query_devices(0, nullptr, &count) || count <= 0)
        return EGL_NO_DEVICE_EXT;
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    query_devices(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
        const char* ext = query_string(device, EGL_EXTENSIONS);
        if (!has_extension(ext, "EGL_MESA_device_software"))
            return device;
    }
    return EGL_NO_DEVICE_EXT;
}

// llvmpipe's SIMD width in 32-bit lanes from its GL_RENDERER ("... 256 bits)"), else 0.
int simd_lanes(const std::string& renderer) {
    const std::size_t end = renderer.rfind(" bits)");
    if (end == std::string::npos)
        return 0;
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(renderer[begin - 1])))
        --begin;
    if (begin == end || end - begin > 4)
        return 0;
    return std::stoi(renderer.substr(begin, end - begin)) / 32;
}

} // namespace

GlContext& GlContext::instance() {
    static GlContext context;
    return context;
}

GlContext::GlContext() {
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client_ext)
        throw GlError("EGL: no client extensions (is libEGL from libglvnd/Mesa installed?)");
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display)
        throw GlError("EGL: eglGetPlatformDisplayEXT is missing (EGL_EXT_platform_base)");

    const char* forced = std::getenv("VOLFUSE_EGL_PLATFORM");
    const std::string force = forced ? forced : "";
    EGLDisplay display = EGL_NO_DISPLAY;
    if (force != "surfaceless" && has_extension(client_ext, "EGL_EXT_platform_device")) {
        EGLDeviceEXT device = hardware_device();
        if (device != EGL_NO_DEVICE_EXT) {
            display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
            platform_ = "device";
        }
    }
    if (display == EGL_NO_DISPLAY && force != "device") {
        if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
            throw GlError("EGL: no hardware EGL device and no EGL_MESA_platform_surfaceless "
                          "(install Mesa's libegl-mesa0 for software rendering)");
        display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        platform_ = "surfaceless";
    }
    if (display == EGL_NO_DISPLAY)
        throw GlError("EGL: no display for platform '" + (force.empty() ? "any" : force) + "'");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        throw GlError("EGL: eglInitialize failed on the " + platform_ + " platform");
    display_ = display;
    if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
        throw GlError("EGL: EGL_KHR_surfaceless_context is missing");
    if (!eglBindAPI(EGL_OPENGL_API))
        throw GlError("EGL: the desktop OpenGL API is not available");

    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint num_configs = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &num_configs) || num_configs < 1)
        throw GlError("EGL: no config with desktop OpenGL rendering");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      4,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT)
        throw GlError("EGL: could not create an OpenGL 4.5 core context on the " + platform_ +
                      " platform (the driver offers less; volfuse needs GL 4.5 core)");
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw GlError("EGL: eglMakeCurrent failed");
    if (epoxy_gl_version() < 45)
        throw GlError("OpenGL 4.5 core is required; the context reports " +
                      std::to_string(epoxy_gl_version() / 10) + "." +
                      std::to_string(epoxy_gl_version() % 10));
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (llvmpipe())
        llvmpipe_lanes_ = simd_lanes(renderer_);
    version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) {
        GLint kib = 0;
        glGetIntegerv(GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX, &kib);
        dedicated_memory_ = std::uint64_t(kib) * 1024;
    }
}

GlContext::~GlContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_)
            eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
}

} // namespace volfuse::gl
