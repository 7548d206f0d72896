#pragma once
// Properties both codec fuzz targets check on every input, beyond "no crash,
// no sanitizer report": the decoder never falls back to its internal-error
// path (an exception escaping a field rule), every error names a pointer that
// is valid RFC 6901 and a non-empty message, and a decoded study survives
// encode -> decode unchanged (the codec's round-trip promise).
#include "schema/scenario_codec.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace snowdem::fuzz {

[[noreturn]] inline void fail(const std::string& what, const std::string& detail) {
    std::fprintf(stderr, "fuzz property broken: %s\n%s\n", what.c_str(), detail.c_str());
    std::abort();
}

inline void check_decoded(const schema::Decoded<solver::Study>& d) {
    for (const auto& e : d.errors) {
        if (e.message.rfind("internal error", 0) == 0) fail("decoder threw", e.pointer + ": " + e.message);
        if (e.message.empty()) fail("empty error message", e.pointer);
        if (!e.pointer.empty() && e.pointer[0] != '/') fail("pointer not RFC 6901", e.pointer);
        // the problem document is JSON: messages must serialise (valid UTF-8)
        try {
            (void)nlohmann::json(e.message).dump();
            (void)nlohmann::json(e.pointer).dump();
        } catch (const std::exception& ex) {
            fail("error text is not valid UTF-8", ex.what());
        }
    }
    if (!d.ok()) return;
    const nlohmann::json once = schema::encode_study(*d.value);
    const auto again = schema::decode_study(once);
    if (!again.ok()) fail("encode_study output does not decode", once.dump() + "\n" + schema::format_errors(again.errors));
    const nlohmann::json twice = schema::encode_study(*again.value);
    if (once != twice) fail("round trip changed the study", once.dump() + "\n" + twice.dump());
}

}  // namespace snowdem::fuzz
