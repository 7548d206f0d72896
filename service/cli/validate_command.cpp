// snowdem validate STUDY.json: the study checked by the schema codec, as
// `run` and POST /v1/studies check it, without building a bed or running.
#include "service/cli/commands.h"
#include "service/cli/option_help.h"
#include "service/cli/shared_options.h"
#include "solver/run_sweep.h"
#include "solver/study_comparison.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace snowdem::service {
namespace {

int validate_study(const std::string& path) {
    const auto decoded = read_study_file(path);
    if (!decoded.ok()) {
        const std::size_t n = decoded.errors.size();
        std::fprintf(stderr, "snowdem validate: %s is not a valid study (%zu error%s):\n", path.c_str(), n,
                     n == 1 ? "" : "s");
        print_study_errors(decoded.errors);
        return 1;
    }
    const solver::Study& s = *decoded.value;
    const std::size_t runs = s.boards.size() * static_cast<std::size_t>(s.bed_count);
    std::printf("valid: %zu boards x %d beds, %zu runs of %g s simulated each, bed %g x %g m, study '%s'\n",
                s.boards.size(), s.bed_count, runs, s.run.duration_s, s.bed.length_m, s.bed.width_m,
                s.name.c_str());
    if (!s.sweep.field.empty())
        std::printf("sweep: %s over %zu values, %g to %g, one board each%s\n", s.sweep.field.c_str(),
                    s.sweep.values.size(), s.sweep.values.front(), s.sweep.values.back(),
                    solver::find_run_sweep_field(s.sweep.field) ? " (the same board, the value in its run)" : "");
    if (solver::until_resolved(s))
        std::printf("until resolved: up to %d beds (%zu runs), %d at a time\n", s.compare.max_bed_count,
                    s.boards.size() * static_cast<std::size_t>(s.compare.max_bed_count), s.compare.bed_step);
    return 0;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "validate", "check a study file against the schema without running it: exit 0 valid, 1 invalid");
    sub->add_option("STUDY", *path, "the study (JSON, schema/scenario.schema.json)")
        ->required()
        ->check(existing_file());
    return {sub, [path] { return validate_study(*path); }};
}

}  // namespace snowdem::service
