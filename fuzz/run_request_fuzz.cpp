// libFuzzer: the POST /v1/runs body through schema::decode_run_request_text,
// then the round-trip properties of codec_fuzz_checks.h.
#include "codec_fuzz_checks.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto decoded = snowdem::schema::decode_run_request_text(text);
    snowdem::fuzz::check_decoded(decoded);
    if (decoded.ok() && decoded.value->boards.size() != 1)
        snowdem::fuzz::fail("a run request decoded to a study without exactly one board", std::string(text));
    return 0;
}
