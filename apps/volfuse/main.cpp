// volfuse: the command-line tool. Subcommands render, info, diff, bench, bsp and dch live in
// cmd_*.cpp; --version in version.cpp.
// Exit codes (exit_codes.hpp, docs/errors.md): 0 ok, 1 bad input or a limit of the scene,
// 2 usage (the command line itself), 3 OpenGL: no context or a driver failure, 4 internal
// error. Every message on stderr begins with "volfuse: ".
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
    using namespace volfuse::cli;
    CLI::App app{"volfuse: fused rendering of many overlapping volumes on OpenGL 4.5", "volfuse"};
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text,
                         "Print the version, the git revision it was built from and the OpenGL "
                         "device (when a context can be made), then exit");
    const std::vector<Command> commands = {add_render_command(app), add_info_command(app),
                                           add_diff_command(app),   add_bench_command(app),
                                           add_bsp_command(app),    add_dch_command(app)};
    app.footer(example("volfuse render --demo -o demo.png") +
               "\nRun 'volfuse COMMAND --help' for a command's options and example.\n");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0)
            return app.exit(e); // --help, --version: print on stdout
        std::cerr << "volfuse: " << e.what()
                  << "\nRun 'volfuse --help' or 'volfuse COMMAND "
                     "--help' for usage.\n";
        return kExitUsage;
    }
    try {
        for (const Command& c : commands)
            if (c.app->parsed())
                return c.run();
        return kExitUsage; // unreachable: require_subcommand(1)
    } catch (...) {
        return report_current_exception(std::cerr);
    }
}
