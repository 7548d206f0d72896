#include "service/cli/option_help.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace snowdem::service {
namespace {

std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// get_type_name() is the value's name, then ":" and each check's description.
std::string value_name(const CLI::Option* opt) {
    const std::string full = opt->get_type_name();
    return full.substr(0, full.find(':'));
}

std::string checks(const CLI::Option* opt) {
    const std::string full = opt->get_type_name();
    const auto colon = full.find(':');
    return colon == std::string::npos ? "" : full.substr(colon + 1);
}

}  // namespace

void use_house_help(CLI::App& app) {
    app.option_defaults()->always_capture_default();  // every option's help shows its default
    const auto formatter = std::make_shared<HelpFormatter>();
    formatter->label("SUBCOMMAND", "COMMAND");
    formatter->column_width(26);
    app.formatter(formatter);  // the commands added later inherit it
    app.failure_message(usage_failure);
}

std::string usage_failure(const CLI::App* app, const CLI::Error& e) {
    const CLI::App* failed = app;
    std::string name = app->get_name();
    for (const CLI::App* sub : app->get_subcommands()) failed = sub, name += " " + sub->get_name();
    const auto formatter = std::dynamic_pointer_cast<CLI::Formatter>(failed->get_formatter());
    const std::string usage = formatter ? formatter->make_usage(failed, name) : "";
    return name + ": " + e.what() + "\n" + usage + "Run '" + name + " --help' for every option.\n";
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // --help and --version: 0, their text on stdout
        return code == 0 ? 0 : 2;
    }
    return std::nullopt;
}

std::string HelpFormatter::make_option_opts(const CLI::Option* opt) const {
    if (opt->get_type_size() == 0 || !opt->nonpositional()) return "";  // a flag, or named by its value
    const std::string name = value_name(opt);
    return name.empty() ? "" : " " + name;
}

std::string HelpFormatter::make_option_desc(const CLI::Option* opt) const {
    std::vector<std::string> notes;
    if (opt->get_type_size() != 0) {
        if (const std::string c = checks(opt); !c.empty()) notes.push_back(c);
        const std::string env = opt->get_envname().empty() ? "" : "$" + opt->get_envname() + " if set, else ";
        if (opt->get_required())
            notes.push_back("required");
        else if (!opt->get_default_str().empty())
            notes.push_back("default: " + env + opt->get_default_str());
    }
    std::string desc = opt->get_description();
    if (notes.empty()) return desc;
    desc += " [";
    for (std::size_t k = 0; k < notes.size(); ++k) desc += (k ? "; " : "") + notes[k];
    return desc + "]";
}

CLI::Validator within(double lo, double hi) {
    const std::string range = number_text(lo) + " to " + number_text(hi);
    return CLI::Validator(
        [lo, hi, range](std::string& text) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v)) return "'" + text + "' is not a number";
            return v >= lo && v <= hi ? "" : text + " is not in " + range;
        },
        range);
}

CLI::Validator one_of(const std::vector<std::string>& names) {
    std::string list;
    for (std::size_t k = 0; k < names.size(); ++k) list += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
    return CLI::Validator(
        [names, list](std::string& text) -> std::string {
            for (const auto& n : names)
                if (text == n) return "";
            return "'" + text + "' is not " + list;
        },
        list);
}

CLI::Validator existing_file() {
    CLI::Validator check = CLI::ExistingFile;
    check.description("");
    return check;
}

}  // namespace snowdem::service
