// The GL layer on the driver at hand: a 4.5 core context, shader errors that name the
// file and line, #include expansion, and the variant cache.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include <volfuse/error.hpp>

#include "gl/context.hpp"
#include "gl/program.hpp"
#include "gl/shader_source.hpp"

namespace volfuse::gl {
namespace {

TEST(GlLayer, ContextIsOpenGL45Core) {
    GlContext& context = GlContext::instance();
    std::cout << "GL_RENDERER: " << context.renderer() << ", GL_VERSION: " << context.version()
              << ", EGL platform: " << context.platform() << "\n";
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 45);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(GlLayer, IncludesExpandWithLineDirectives) {
    const AssembledShader s = assemble_shader("raycast/raycast.frag", {"NUM_VOLUMES 2"});
    EXPECT_EQ(s.text.rfind("#version 450 core\n#define NUM_VOLUMES 2\n", 0), 0u);
    EXPECT_NE(s.text.find("vec3 shade(vec4 shading"), std::string::npos);
    // Assembled line 3 is the first line of raycast.frag (after #version and one #define).
    EXPECT_EQ(s.describe_log("0:3(12): error: bad\n"), "raycast/raycast.frag:1: error: bad\n");
    EXPECT_EQ(s.describe_log("0(2) : error C0000: x\n"), "<defines>:2: error C0000: x\n");
    // The include's first line follows the #include line of raycast.frag.
    std::size_t shading_line = 0;
    for (std::size_t i = 0; i < s.origins.size(); ++i)
        if (s.origins[i].file == "common/shading.glsl" && s.origins[i].line == 1)
            shading_line = i + 1;
    ASSERT_GT(shading_line, 3u);
    EXPECT_EQ(s.describe_log("0:" + std::to_string(shading_line) + "(1): error: y\n"),
              "common/shading.glsl:1: error: y\n");
}

TEST(GlLayer, CompileErrorNamesShaderAndLine) {
    GlContext::instance();
    const std::string dir = ::testing::TempDir() + "volfuse_shaders";
    std::filesystem::create_directories(dir + "/t");
    std::ofstream(dir + "/t/ok.vert") << "void main() { gl_Position = vec4(0.0); }\n";
    std::ofstream(dir + "/t/bad.frag") << "out vec4 c;\n"
                                          "void main() {\n"
                                          "    c = vec4(undeclared_thing);\n"
                                          "}\n";
    setenv("VOLFUSE_SHADER_DIR", dir.c_str(), 1);
    ProgramCache cache;
    try {
        cache.get({"t/ok.vert", "t/bad.frag", {}});
        ADD_FAILURE() << "the broken shader compiled";
    } catch (const GlError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("t/bad.frag:3"), std::string::npos) << what;
    }
    unsetenv("VOLFUSE_SHADER_DIR");
}

TEST(GlLayer, VariantsAreCompiledOnceAndCounted) {
    GlContext::instance();
    ProgramCache cache;
    const ProgramKey a{"raycast/ray_bounds.vert", "raycast/ray_bounds.frag", {"PERSPECTIVE 1"}};
    const ProgramKey b{"raycast/ray_bounds.vert", "raycast/ray_bounds.frag", {"PERSPECTIVE 0"}};
    const GLuint pa = cache.get(a);
    const GLuint pb = cache.get(b);
    EXPECT_NE(pa, pb);
    EXPECT_EQ(cache.get(a), pa);
    EXPECT_EQ(cache.compiled(), 2u);
    cache.use(pa);
    cache.use(pa);
    cache.use(pb);
    EXPECT_EQ(cache.switches(), 2u);
}

} // namespace
} // namespace volfuse::gl
