#pragma once
// How `snowdem ... --help` lists an option (its value's name beside the flag,
// then what it means, its unit, its allowed values and its default), and the
// checks whose text that list shows.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace snowdem::service {

/// "--threads N    OpenMP threads in all [1 to 256; default: all cores (16)]".
class HelpFormatter : public CLI::Formatter {
public:
    std::string make_option_opts(const CLI::Option* opt) const override;
    std::string make_option_desc(const CLI::Option* opt) const override;
};

/// A number in [lo, hi], shown as "lo to hi"; NaN and infinities are refused.
CLI::Validator within(double lo, double hi);
/// One of `names`, shown as "a or b".
CLI::Validator one_of(const std::vector<std::string>& names);
/// A check that the file exists, shown in --help by the option's name alone.
CLI::Validator existing_file();

}  // namespace snowdem::service
