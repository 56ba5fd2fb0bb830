// A headless OpenGL 4.5 core context through EGL.
//
// Platform choice: the EGL device platform on a hardware device (NVIDIA) when one is
// enumerated, else Mesa's surfaceless platform (llvmpipe here). VOLFUSE_EGL_PLATFORM=
// surfaceless|device forces one. The context is made current on the creating thread
// and stays current; there is one per process (GlContext::instance()).
#pragma once

#include <cstdint>
#include <string>

namespace volfuse::gl {

// llvmpipe ends a shader invocation after 65535 loop iterations in all, silently, with
// whatever it has computed (docs/llvmpipe.md): shaders whose loops could pass this budget
// are split or refused there.
inline constexpr std::uint64_t kLlvmpipeLoopBudget = 60000;

class GlContext {
public:
    // Creates the context on first use; throws GlError naming what is missing
    // (no EGL display, no OpenGL API, no 4.5 core context, ...).
    static GlContext& instance();

    const std::string& renderer() const { return renderer_; } // GL_RENDERER
    const std::string& version() const { return version_; }   // GL_VERSION
    const std::string& platform() const { return platform_; } // "device" or "surfaceless"
    // The device's dedicated memory in bytes where the driver reports it
    // (GL_NVX_gpu_memory_info), else 0 (llvmpipe and most others).
    std::uint64_t dedicated_memory() const { return dedicated_memory_; }
    // Mesa's llvmpipe (docs/llvmpipe.md: its limits and costs differ from a GPU's).
    bool llvmpipe() const { return renderer_.find("llvmpipe") != std::string::npos; }
    // llvmpipe's SIMD width in 32-bit lanes, from its GL_RENDERER ("llvmpipe (LLVM 15.0.6,
    // 256 bits)": 8): a compute workgroup of that many invocations runs as one vector, in
    // lockstep. 0 for other drivers or a name that does not say.
    int llvmpipe_lanes() const { return llvmpipe_lanes_; }

    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

private:
    GlContext();
    ~GlContext();
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string renderer_, version_, platform_;
    std::uint64_t dedicated_memory_ = 0;
    int llvmpipe_lanes_ = 0;
};

} // namespace volfuse::gl
