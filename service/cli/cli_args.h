#pragma once
// A small command-line parser: positionals, `--name value` options and
// `--flag` switches, with clear errors for unknown or malformed options.
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace snowdem::service {

/// Bad command-line input; the CLI prints it and exits 2.
struct UsageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

class CliArgs {
public:
    /// `options` take a value, `flags` do not; anything else starting with -- is an error.
    CliArgs(const std::vector<std::string>& args, const std::set<std::string>& options,
            const std::set<std::string>& flags);

    const std::vector<std::string>& positionals() const { return positionals_; }
    bool has(const std::string& name) const;
    std::string get(const std::string& name, const std::string& fallback) const;
    /// Integer option within [lo, hi].
    long get_long(const std::string& name, long fallback, long lo, long hi) const;
    /// Number option within [lo, hi].
    double get_double(const std::string& name, double fallback, double lo, double hi) const;

private:
    std::vector<std::string> positionals_;
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
};

}  // namespace snowdem::service
