// The codec's entry points for decoding: a study file or a run request, as
// text or parsed JSON, decoded field by field (StudyDecoder), then checked
// across fields (check_study); no exception leaves them.
#include "scenario_codec.h"

#include "json_text.h"
#include "study_checks.h"
#include "study_decoder.h"

#include <exception>
#include <optional>
#include <string>

namespace snowdem::schema {

namespace {

using nlohmann::json;
using solver::BoardDesign;
using solver::Study;

template <class F>
Decoded<Study> guarded(F&& decode) {
    try {
        return decode();
    } catch (const std::exception& e) {
        return {std::nullopt, {{"", valid_utf8(std::string("internal error while decoding: ") + e.what())}}};
    } catch (...) {
        return {std::nullopt, {{"", "internal error while decoding"}}};
    }
}

Decoded<Study> finish(Study&& s, StudyDecoder& d, const StudyLayout& at) {
    if (d.errors.empty()) check_study(s, at, d.errors);
    if (!d.errors.empty()) return {std::nullopt, d.errors.take()};
    return {std::move(s), {}};
}

// Parses `text` (syntax errors, duplicate keys, NaN/Infinity are errors), then decodes it.
Decoded<Study> decode_text(std::string_view text, Decoded<Study> (*decode)(const json&)) {
    return guarded([&] {
        ParsedJson parsed = parse_json_text(text);
        if (!parsed.ok()) return Decoded<Study>{std::nullopt, std::move(parsed.errors)};
        return decode(parsed.value);
    });
}

}  // namespace

Decoded<Study> decode_study(const json& doc) {
    return guarded([&] {
        StudyDecoder d;
        Study s;
        const StudyLayout at;
        d.study(doc, at, s, true);
        return finish(std::move(s), d, at);
    });
}

Decoded<Study> decode_study_text(std::string_view text) { return decode_text(text, decode_study); }

Decoded<Study> decode_run_request(const json& doc) {
    return guarded([&] {
        StudyDecoder d;
        Study s;
        s.bed_count = 1;  // a run is one board on one bed: the study's defaults of 4 beds, more until resolved, are not its
        s.compare.max_bed_count = 0;
        const StudyLayout at{"/scenario", true};
        if (!d.expect_object(doc, "")) return Decoded<Study>{std::nullopt, d.errors.take()};
        for (const auto& [key, value] : doc.items()) {
            if (key == "boards")
                d.errors.add("/boards", "unknown key: a run request has one board, at /board");
            else if (key != "board" && key != "scenario")
                d.errors.add(child_pointer("", key), "unknown key; allowed keys here: board, scenario");
        }
        if (doc.contains("scenario")) {
            Study shared = s;
            d.study(doc["scenario"], at, shared, false);
            s = shared;
        }
        BoardDesign b;
        if (!doc.contains("board")) d.errors.add("/board", "is required: the board design to run");
        else d.board(doc["board"], "/board", b);
        s.boards = {b};
        return finish(std::move(s), d, at);
    });
}

Decoded<Study> decode_run_request_text(std::string_view text) { return decode_text(text, decode_run_request); }

}  // namespace snowdem::schema
