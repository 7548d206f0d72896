#include "image.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace snowdem::render {

Rgba Image::at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, const Rgba& c) {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    std::memcpy(&rgba[i], c.data(), 4);
}

void Image::blend(int x, int y, const Rgba& c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    const int a = c[3];
    for (int k = 0; k < 3; ++k) rgba[i + k] = static_cast<std::uint8_t>((c[k] * a + rgba[i + k] * (255 - a) + 127) / 255);
    rgba[i + 3] = 255;
}

void Image::fill_rect(int x0, int y0, int x1, int y1, const Rgba& c) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, width), y1 = std::min(y1, height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) blend(x, y, c);
}

Image image_from_bottom_up(const std::uint8_t* rgba, int width, int height) {
    Image image(width, height);
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(&image.rgba[static_cast<std::size_t>(y) * row], rgba + static_cast<std::size_t>(height - 1 - y) * row, row);
    return image;
}

namespace {
/// stb's defaults (level 8, best of five filters per row) take ~0.15 s for
/// 1280x720; the "sub" filter at level 2 takes ~0.06 s for files <1 % larger.
void tune_png_encoder() {
    static std::once_flag once;
    std::call_once(once, [] {
        stbi_write_png_compression_level = 2;
        stbi_write_force_png_filter = 1;
    });
}
}  // namespace

void write_png(const Image& image, const std::filesystem::path& path) {
    tune_png_encoder();
    // RGB: a quarter smaller and faster to deflate than RGBA.
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);
    if (!stbi_write_png(path.c_str(), image.width, image.height, 3, rgb.data(), image.width * 3))
        throw std::runtime_error("cannot write PNG " + path.string());
}

}  // namespace snowdem::render
