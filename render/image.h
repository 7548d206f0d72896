#pragma once
// An RGBA8 image in memory, rows top-down (as PNG stores them).
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace snowdem::render {

using Rgba = std::array<std::uint8_t, 4>;

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< (height x width x 4), row 0 at the top

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

    /// Pixel at column x, row y (0 = top).
    Rgba at(int x, int y) const;
    void set(int x, int y, const Rgba& c);
    /// Alpha-blends c (its alpha as coverage) over the pixel; out-of-range is ignored.
    void blend(int x, int y, const Rgba& c);
    /// Fills the rectangle [x0, x1) x [y0, y1), clipped, blending by c's alpha.
    void fill_rect(int x0, int y0, int x1, int y1, const Rgba& c);
};

/// Copies a bottom-up RGBA buffer (GL's row order) into a top-down Image.
Image image_from_bottom_up(const std::uint8_t* rgba, int width, int height);

/// Writes the image as a PNG of encode_png's default encoding (lossless; alpha
/// dropped: frames are opaque).
/// Throws std::runtime_error naming the path when it cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace snowdem::render
