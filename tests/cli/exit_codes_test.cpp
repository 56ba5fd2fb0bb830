// The CLI's one rule from exception to exit code and message (apps/volfuse/exit_codes.hpp,
// docs/errors.md), class by class: what each kind of failure prints and returns.
#include <filesystem>
#include <gtest/gtest.h>
#include <new>
#include <sstream>
#include <stdexcept>

#include <volfuse/error.hpp>

#include "exit_codes.hpp"

namespace volfuse::cli {
namespace {

struct Reported {
    int code = -1;
    std::string message;
};

template <class E> Reported report(const E& error) {
    std::ostringstream err;
    Reported r;
    try {
        throw error;
    } catch (...) {
        r.code = report_current_exception(err);
    }
    r.message = err.str();
    return r;
}

TEST(ExitCodes, InputErrorsAndLimitsOfTheSceneExitOne) {
    const Reported input = report(InputError("s.json", "camera.fov: expected a number"));
    EXPECT_EQ(input.code, 1);
    EXPECT_EQ(input.message, "volfuse: s.json: camera.fov: expected a number\n");
    const Reported gpu = report(GpuMemoryError("s.json: image.size", "the GPU ran out of memory"));
    EXPECT_EQ(gpu.code, 1);
    EXPECT_EQ(gpu.message, "volfuse: s.json: image.size: the GPU ran out of memory\n");
    const Reported host = report(std::bad_alloc());
    EXPECT_EQ(host.code, 1);
    EXPECT_EQ(host.message.rfind("volfuse: out of memory: the scene needs more host memory", 0), 0u)
        << host.message;
    const Reported file = report(std::filesystem::filesystem_error(
        "cannot open", "out/x.png", std::make_error_code(std::errc::permission_denied)));
    EXPECT_EQ(file.code, 1);
    EXPECT_NE(file.message.find("out/x.png"), std::string::npos) << file.message;
}

TEST(ExitCodes, UsageExitsTwo) {
    const Reported r = report(UsageError("give a SCENE file or --demo"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.message, "volfuse: give a SCENE file or --demo\n");
}

TEST(ExitCodes, OpenGlFailuresExitThree) {
    const Reported r = report(GlError("EGL: eglInitialize failed"));
    EXPECT_EQ(r.code, 3);
    EXPECT_EQ(r.message, "volfuse: OpenGL: EGL: eglInitialize failed\n");
}

// A broken invariant is no input error: "internal error", exit 4, asking for a report.
TEST(ExitCodes, InternalErrorsExitFour) {
    for (const Reported& r : {report(std::logic_error("Foo::bar(): lost a fragment")),
                              report(std::invalid_argument("Image: negative size")), report(42)}) {
        EXPECT_EQ(r.code, 4) << r.message;
        EXPECT_EQ(r.message.rfind("volfuse: internal error: ", 0), 0u) << r.message;
        EXPECT_NE(r.message.find("please report it"), std::string::npos) << r.message;
    }
}

} // namespace
} // namespace volfuse::cli
