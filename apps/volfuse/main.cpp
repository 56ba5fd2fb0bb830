// volfuse: the command-line tool. Subcommands render, info, diff, bench, bsp and dch live in
// cmd_*.cpp; --version in version.cpp.
// Exit codes: 0 ok, 1 bad input (a file, scene or value the user gave), 2 usage (the command
// line itself), 3 OpenGL failure. Every message on stderr begins with "volfuse: ".
#include <iostream>
#include <vector>

#include <volfuse/error.hpp>

#include "commands.hpp"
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
        return 2;
    }
    try {
        for (const Command& c : commands)
            if (c.app->parsed())
                return c.run();
        return 2; // unreachable: require_subcommand(1)
    } catch (const UsageError& e) {
        std::cerr << "volfuse: " << e.what() << "\n";
        return 2;
    } catch (const volfuse::InputError& e) {
        std::cerr << "volfuse: " << e.what() << "\n";
        return 1;
    } catch (const std::invalid_argument& e) {
        std::cerr << "volfuse: " << e.what() << "\n";
        return 1;
    } catch (const volfuse::GlError& e) {
        std::cerr << "volfuse: OpenGL: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "volfuse: error: " << e.what() << "\n";
        return 1;
    }
}
