// libFuzzer: the study document (CLI study file, POST /v1/studies body) through
// schema::decode_study_text, then the round-trip properties of codec_fuzz_checks.h.
#include "codec_fuzz_checks.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    snowdem::fuzz::check_decoded(snowdem::schema::decode_study_text(text));
    return 0;
}
