// The frame counters spread over cache lines (render/common/stat_counters.hpp): what
// compute workgroups and fragments of many tiles add comes back summed exactly.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "gl/context.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/shader_source.hpp"
#include "render/common/stat_counters.hpp"

namespace volfuse::render {
namespace {

// A shader folder holding the real stat_counters.glsl (and the bindings it includes) and
// fullscreen.vert, and `extra`.
std::string shader_dir(const std::vector<std::pair<std::string, std::string>>& extra) {
    gl::GlContext::instance();
    const std::string dir = ::testing::TempDir() + "volfuse_stat_shaders";
    std::filesystem::create_directories(dir + "/common");
    std::filesystem::create_directories(dir + "/t");
    for (const char* name :
         {"common/stat_counters.glsl", "common/bindings.h", "common/fullscreen.vert"})
        std::ofstream(dir + "/" + name) << gl::shader_source(name);
    for (const auto& [name, text] : extra)
        std::ofstream(dir + "/" + name) << text;
    return dir;
}

TEST(StatCounters, ComputeAndFragmentAddsSumExactly) {
    const std::string dir =
        shader_dir({{"t/count.comp", "#include \"common/stat_counters.glsl\"\n"
                                     "layout(local_size_x = 64) in;\n"
                                     "void main() { add_stat(0u, 1u); add_stat(2u, 3u); }\n"},
                    {"t/count.frag", "#include \"common/stat_counters.glsl\"\n"
                                     "void main() { add_stat(1u, 1u); }\n"}});
    setenv("VOLFUSE_SHADER_DIR", dir.c_str(), 1);
    gl::ProgramCache programs;
    const GLuint compute = programs.get({"", "t/count.comp", {"COMPUTE_STAGE 1"}});
    const GLuint fragment = programs.get({"common/fullscreen.vert", "t/count.frag", {}});
    unsetenv("VOLFUSE_SHADER_DIR");

    StatCounters stats(3);
    stats.clear();
    stats.bind();
    programs.use(compute);
    glDispatchCompute(37, 5, 1); // workgroups over every line, in x and in y
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    // 300 x 200 pixels: 5 x 4 tiles of 64, so several lines take fragments.
    const gl::Framebuffer fbo = gl::create_framebuffer();
    glNamedFramebufferParameteri(fbo.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, 300);
    glNamedFramebufferParameteri(fbo.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, 200);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glViewport(0, 0, 300, 200);
    const gl::VertexArray vao = gl::create_vertex_array();
    glBindVertexArray(vao.id());
    programs.use(fragment);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    const std::vector<std::uint64_t> sums = stats.read();
    ASSERT_EQ(sums.size(), 3u);
    EXPECT_EQ(sums[0], 37u * 5u * 64u);
    EXPECT_EQ(sums[1], 300u * 200u);
    EXPECT_EQ(sums[2], 3u * 37u * 5u * 64u);

    stats.clear();
    EXPECT_EQ(stats.read(), std::vector<std::uint64_t>(3, 0));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
} // namespace volfuse::render
