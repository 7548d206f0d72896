#include "image.h"

#include "render/png_encoder.h"

#include <algorithm>
#include <cstring>
#include <fstream>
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

void write_png(const Image& image, const std::filesystem::path& path) {
    const std::string png = encode_png(image);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(png.data(), static_cast<std::streamsize>(png.size()));
    if (!out.flush()) throw std::runtime_error("cannot write PNG " + path.string());
}

}  // namespace snowdem::render
