// snowdem: the command-line entry point. Parses the command line with CLI11
// and runs the chosen subcommand.
#include "service/cli/commands.h"
#include "service/cli/option_help.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <malloc.h>

int main(int argc, char** argv) {
    using namespace snowdem::service;
    // Arrays of 1 MiB and more (a bed's particle arrays, neighbour lists) are
    // mapped apart and go back to the system when freed. glibc's default
    // raises this threshold after the first such free, after which a freed
    // list of a rebuild stays in the heap and the peak memory grows by it.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);

    CLI::App app("snowdem: a DEM simulation of snowboards carving on a snow bed, and its batch HTTP service",
                 "snowdem");
    app.set_version_flag("--version", std::string("snowdem ") + SNOWDEM_VERSION);
    app.require_subcommand(1);
    use_house_help(app);
    const std::vector<Command> commands = {add_run_command(app), add_validate_command(app), add_bench_command(app),
                                           add_serve_command(app), add_worker_command(app)};
    for (const Command& command : commands) command.app->group("Commands");
    const auto is_command = [&](const CLI::App* sub) { return sub->get_name() == argv[1]; };
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands(is_command).empty()) {
        std::fprintf(stderr, "%s", usage_failure(&app, CLI::ExtrasError({argv[1]})).c_str());
        return 2;
    }
    if (const auto code = parse_command_line(app, argc, argv)) return *code;
    for (const Command& command : commands) {
        if (!command.app->parsed()) continue;
        const std::string name = command.app->get_name();
        try {
            return command.run();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "snowdem %s: %s\n", name.c_str(), e.what());
            return 1;
        } catch (...) {
            std::fprintf(stderr, "snowdem %s: unknown error\n", name.c_str());
            return 1;
        }
    }
    return 2;  // (require_subcommand: not reached)
}
