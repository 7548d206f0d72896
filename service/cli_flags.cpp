#include "cli_flags.h"

#include <cmath>
#include <stdexcept>

namespace snowdem::service {

CliFlags::CliFlags(const std::vector<std::string>& args, const std::set<std::string>& valued,
                   const std::set<std::string>& switches) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string name = args[i];
        std::optional<std::string> inline_value;
        if (const auto eq = name.find('='); name.rfind("--", 0) == 0 && eq != std::string::npos) {
            inline_value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (valued.count(name)) {
            if (!inline_value && i + 1 >= args.size()) throw std::invalid_argument(name + " needs a value");
            values_[name] = inline_value ? *inline_value : args[++i];
            present_.insert(name);
        } else if (switches.count(name) && !inline_value) {
            present_.insert(name);
        } else {
            throw std::invalid_argument("unknown option '" + args[i] + "'");
        }
    }
}

std::optional<std::string> CliFlags::get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string CliFlags::get_or(const std::string& name, const std::string& fallback) const {
    return get(name).value_or(fallback);
}

double CliFlags::number_or(const std::string& name, double fallback, double min, double max) const {
    const auto v = get(name);
    if (!v) return fallback;
    double x = NAN;
    try {
        std::size_t used = 0;
        x = std::stod(*v, &used);
        if (used != v->size()) x = NAN;
    } catch (...) {
    }
    if (!(x >= min && x <= max))
        throw std::invalid_argument(name + ": '" + *v + "' is not a number from " + std::to_string(min) + " to " +
                                    std::to_string(max));
    return x;
}

int CliFlags::int_or(const std::string& name, int fallback, int min, int max) const {
    const double x = number_or(name, fallback, min, max);
    if (x != std::floor(x)) throw std::invalid_argument(name + ": '" + *get(name) + "' is not an integer");
    return static_cast<int>(x);
}

bool CliFlags::has(const std::string& name) const { return present_.count(name) > 0; }

}  // namespace snowdem::service
