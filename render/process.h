#pragma once
// Running the external tools we drive (gnuplot, ffmpeg) without a shell:
// arguments are passed as they are, so paths need no quoting.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::render {

/// The executable `name` as found on PATH, or nothing.
std::optional<std::filesystem::path> find_executable(const std::string& name);

struct ProcessResult {
    int exit_code = -1;   ///< the child's exit status; -1 if it could not start or was killed
    std::string output;   ///< its stdout and stderr together (at most the last 8 KiB)
};

/// Runs argv[0] (looked up on PATH) with the other arguments, waits for it.
ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace snowdem::render
