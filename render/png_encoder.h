#pragma once
// PNG encoding with its choices named: the row filter, the deflate level and,
// for an image of at most 256 colours, a palette. Every choice is lossless:
// the decoded pixels are the image's.
#include "render/image.h"

#include <string>

namespace snowdem::render {

/// PNG row filters (PNG spec. 9.2); `adaptive` picks, per row, the filter
/// whose residuals have the smallest sum of magnitudes (the spec.'s heuristic).
enum class PngFilter { none = 0, sub = 1, up = 2, average = 3, paeth = 4, adaptive = 5 };

/// The defaults are the frames' encoding: on a default run's frames (about
/// 1200 colours) deflate level 6 without a row filter is the smallest PNG at
/// today's encoding time (docs/notes/frame-storage.md, tests/bench/frame_storage).
struct PngEncoding {
    int zlib_level = 6;                  ///< deflate effort, 0..9
    PngFilter filter = PngFilter::none;
    bool palette = true;                 ///< colour type 3 when the image holds <= 256 colours
};

/// The image's RGB as a PNG file's bytes (alpha dropped: frames are opaque).
std::string encode_png(const Image& image, const PngEncoding& encoding = {});

/// The colours of an image's RGB, up to `limit` + 1 (enough to tell "more than limit").
int count_colours(const Image& image, int limit = 256);

}  // namespace snowdem::render
