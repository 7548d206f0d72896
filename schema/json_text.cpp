#include "json_text.h"

#include "error_list.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace snowdem::schema {

namespace {

using nlohmann::json;

/// "line L, column C" of the byte offset `position` (1-based, as editors count).
std::string location(std::string_view text, std::size_t position) {
    position = std::min(position, text.size());
    const std::string_view before = text.substr(0, position);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t last_newline = before.rfind('\n');
    const std::size_t column = last_newline == std::string_view::npos ? position : position - last_newline - 1;
    return "line " + std::to_string(line) + ", column " + std::to_string(std::max<std::size_t>(column, 1));
}

/// True when the word around `position` reads as NaN or Infinity (any case, any sign).
bool looks_like_nan_or_infinity(std::string_view text, std::size_t position) {
    position = std::min(position, text.size());
    const auto wordy = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '-' || c == '+'; };
    std::size_t start = position;
    while (start > 0 && wordy(text[start - 1])) --start;
    std::size_t end = position;
    while (end < text.size() && wordy(text[end])) ++end;
    std::string word;
    for (char c : text.substr(start, end - start))
        if (c != '-' && c != '+') word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return word.starts_with("nan") || word.starts_with("inf");
}

/// nlohmann's message without its "[json.exception...] parse error at line..: " prefix.
std::string bare_message(const std::string& what) {
    std::string m = what;
    if (m.starts_with("[json.exception.")) {
        const std::size_t close = m.find("] ");
        if (close != std::string::npos) m.erase(0, close + 2);
    }
    if (m.starts_with("parse error")) {
        const std::size_t colon = m.find(": ");
        m = colon == std::string::npos ? "syntax error" : m.substr(colon + 2);
    }
    return m;
}

/// Builds the DOM like nlohmann's own SAX DOM parser, checking as it goes.
class CheckedBuilder : public nlohmann::json_sax<json> {
public:
    CheckedBuilder(std::string_view text, int max_depth) : text_(text), max_depth_(max_depth) {}

    bool null() override { return add(nullptr); }
    bool boolean(bool v) override { return add(v); }
    bool number_integer(number_integer_t v) override { return add(v); }
    bool number_unsigned(number_unsigned_t v) override { return add(v); }
    bool number_float(number_float_t v, const string_t& s) override {
        // parse() itself refuses overflow; keep the guard in case that changes
        if (!std::isfinite(v)) {
            errors_.add(pointer(), s + " is not a finite number");
            return false;
        }
        return add(v);
    }
    bool string(string_t& v) override { return add(std::move(v)); }
    bool binary(binary_t& v) override { return add(json::binary(std::move(v))); }

    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
        Frame& top = frames_.back();
        top.child = k;
        if (top.node->contains(k)) errors_.add(pointer(), "duplicate key \"" + describe_key(k) + "\"");
        return true;
    }

    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
        std::string message = location(text_, position) + ": " + bare_message(ex.what());
        if (ex.id == 406) message = location(text_, position) + ": number out of the range of a double";
        if (looks_like_nan_or_infinity(text_, position)) message += " (NaN and Infinity are not JSON numbers)";
        errors_.add("", std::move(message));
        return false;
    }

    ParsedJson result(bool parsed) {
        ParsedJson out;
        if (!parsed && errors_.empty()) errors_.add("", "not a JSON document");
        out.errors = errors_.take();
        if (out.errors.empty()) out.value = std::move(root_);
        return out;
    }

private:
    struct Frame {
        json* node;
        std::string child;  ///< key or index of the value being parsed inside node
    };

    static std::string describe_key(const std::string& k) {
        return k.size() > 40 ? k.substr(0, 40) + "..." : k;
    }

    std::string pointer() const {
        std::string p;
        for (const Frame& f : frames_) p = child_pointer(p, f.child);
        return p;
    }

    /// Puts `v` where the parser stands; returns where it went.
    json* place(json&& v) {
        if (frames_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& top = frames_.back();
        if (top.node->is_array()) {
            top.child = std::to_string(top.node->size());
            top.node->push_back(std::move(v));
            return &top.node->back();
        }
        json& slot = (*top.node)[top.child];
        slot = std::move(v);
        return &slot;
    }

    template <class V>
    bool add(V&& v) {
        place(json(std::forward<V>(v)));
        return true;
    }

    bool open(json&& container) {
        if (static_cast<int>(frames_.size()) >= max_depth_) {
            errors_.add("", "nesting deeper than " + std::to_string(max_depth_) + " levels at " + pointer());
            return false;
        }
        json* node = place(std::move(container));
        frames_.push_back({node, {}});
        return true;
    }

    bool close() {
        frames_.pop_back();
        return true;
    }

    std::string_view text_;
    int max_depth_;
    json root_;
    std::vector<Frame> frames_;
    ErrorList errors_;
};

}  // namespace

ParsedJson parse_json_text(std::string_view text, int max_depth) {
    try {
        CheckedBuilder builder(text, max_depth);
        const bool parsed = json::sax_parse(text.begin(), text.end(), &builder);
        return builder.result(parsed);
    } catch (const std::exception& e) {  // bad_alloc on a huge document, or a library surprise
        ParsedJson out;
        out.errors.push_back({"", valid_utf8(std::string("could not parse: ") + e.what())});
        return out;
    } catch (...) {
        ParsedJson out;
        out.errors.push_back({"", "could not parse"});
        return out;
    }
}

}  // namespace snowdem::schema
