#pragma once
// How `snowdem ... --help` and the bench programs' --help list an option (its
// value's name beside the flag, then what it means, its unit, its allowed
// values and its default), the checks whose text that list shows, and how a
// bad command line is answered.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

/// "--threads N    OpenMP threads in all [1 to 256; default: all cores (16)]".
class HelpFormatter : public CLI::Formatter {
public:
    std::string make_option_opts(const CLI::Option* opt) const override;
    std::string make_option_desc(const CLI::Option* opt) const override;
};

/// HelpFormatter on `app` (and the commands added to it later), every option's
/// default captured for --help, parse failures answered by usage_failure.
/// Call before adding options.
void use_house_help(CLI::App& app);

/// A parse error's text for stderr: what was wrong, the failing command's
/// usage line and where its options are listed.
std::string usage_failure(const CLI::App* app, const CLI::Error& e);

/// Parses the command line: nothing when the program goes on; else its exit
/// code, 0 after --help or --version (their text on stdout), 2 after an
/// unknown option or a bad value (usage_failure on stderr).
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

/// A number in [lo, hi], shown as "lo to hi"; NaN and infinities are refused.
CLI::Validator within(double lo, double hi);
/// One of `names`, shown as "a or b".
CLI::Validator one_of(const std::vector<std::string>& names);
/// A check that the file exists, shown in --help by the option's name alone.
CLI::Validator existing_file();

}  // namespace snowdem::service
