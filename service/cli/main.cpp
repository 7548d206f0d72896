// snowdem: the command-line entry point. Dispatches to a subcommand.
#include "service/cli/commands.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <malloc.h>

namespace {

constexpr const char* kUsage =
    "usage: snowdem <command> [options]\n"
    "commands:\n"
    "  run STUDY.json --out DIR [--threads N] [--bed-cache DIR] [--frames] [--vtk-every S]\n"
    "                          run a study (several boards on the same snow bed)\n"
    "  bench [--particles N] [--steps S] [--threads T]\n"
    "                          time stepping of a settled bed\n"
    "  serve [--listen 127.0.0.1:8080] [--db snowdem.db] [--workers N] [--bed-cache DIR] [--token-file F]\n"
    "                          HTTP API and in-process workers\n"
    "  worker --db snowdem.db [--bed-cache DIR] [--id NAME] [--threads N]\n"
    "                          a worker process on the same store\n";

}  // namespace

int main(int argc, char** argv) {
    using namespace snowdem::service;
    // Arrays of 1 MiB and more (a bed's particle arrays, neighbour lists) are
    // mapped apart and go back to the system when freed. glibc's default
    // raises this threshold after the first such free, after which a freed
    // list of a rebuild stays in the heap and the peak memory grows by it.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string command = argv[1];
    const Args args(argv + 2, argv + argc);
    try {
        if (command == "run") return cmd_run(args);
        if (command == "bench") return cmd_bench(args);
        if (command == "serve") return cmd_serve(args);
        if (command == "worker") return cmd_worker(args);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "snowdem %s: %s\n", command.c_str(), e.what());
        return 1;
    } catch (...) {
        std::fprintf(stderr, "snowdem %s: unknown error\n", command.c_str());
        return 1;
    }
    std::fprintf(stderr, "snowdem: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
}
