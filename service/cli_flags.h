#pragma once
// A small parser for "--name value" and "--flag" options of the service commands.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace snowdem::service {

class CliFlags {
public:
    /// `valued`: options that take a value; `switches`: options that do not.
    /// Throws std::invalid_argument on an unknown option or a missing value.
    CliFlags(const std::vector<std::string>& args, const std::set<std::string>& valued,
             const std::set<std::string>& switches = {});

    std::optional<std::string> get(const std::string& name) const;
    std::string get_or(const std::string& name, const std::string& fallback) const;
    /// Parsed as a number within [min, max]; throws std::invalid_argument naming the option.
    double number_or(const std::string& name, double fallback, double min, double max) const;
    int int_or(const std::string& name, int fallback, int min, int max) const;
    bool has(const std::string& name) const;

private:
    std::map<std::string, std::string> values_;
    std::set<std::string> present_;
};

}  // namespace snowdem::service
