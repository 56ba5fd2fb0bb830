// Running the built volfuse binary from tests (see run_cli.hpp).
#include "run_cli.hpp"

#include <array>
#include <cstdio>
#include <sys/wait.h>

#include "testing.hpp"

namespace volfuse::testing {

CliResult run_shell(const std::string& command) {
    CliResult r;
    std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe)
        return r;
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        r.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

CliResult run_cli(const std::string& args, const std::string& env) {
    return run_shell((env.empty() ? "" : env + " ") + std::string(VOLFUSE_CLI) + " " + args);
}

std::filesystem::path scratch_dir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::absolute(output_dir() / ("cli_test-" + name));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace volfuse::testing
