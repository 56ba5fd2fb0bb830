// Running the built volfuse binary from tests (its path is the VOLFUSE_CLI definition).
#pragma once

#include <filesystem>
#include <string>

namespace volfuse::testing {

struct CliResult {
    int exit_code = -1;
    std::string output; // stdout and stderr together
};

// Runs `command` through the shell, stdout and stderr together.
CliResult run_shell(const std::string& command);

// Runs `volfuse ARGS` through the shell (arguments are not quoted: tests pass plain paths);
// `env`, when not empty, goes before the command ("NAME=value ...").
CliResult run_cli(const std::string& args, const std::string& env = "");

// An empty folder output_dir()/cli_test-NAME, made anew.
std::filesystem::path scratch_dir(const std::string& name);

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace volfuse::testing
