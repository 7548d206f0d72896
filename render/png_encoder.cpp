#include "render/png_encoder.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace snowdem::render {
namespace {

std::uint32_t rgb_of(const Image& image, std::size_t i) {
    const std::uint8_t* p = &image.rgba[4 * i];
    return std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
}

/// The palette (in order of first use) and each pixel's index, or nothing above 256 colours.
struct Indexed {
    std::vector<std::uint32_t> palette;
    std::vector<std::uint8_t> index;  ///< (height x width)
};
bool index_colours(const Image& image, Indexed& out) {
    std::unordered_map<std::uint32_t, std::uint8_t> slot;
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    out.index.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t c = rgb_of(image, i);
        auto it = slot.find(c);
        if (it == slot.end()) {
            if (out.palette.size() == 256) return false;
            it = slot.emplace(c, static_cast<std::uint8_t>(out.palette.size())).first;
            out.palette.push_back(c);
        }
        out.index[i] = it->second;
    }
    return true;
}

/// Rows packed at `bits` per sample (8 for RGB and most palettes; 1, 2, 4 for small palettes).
std::vector<std::uint8_t> pack_rows(const Indexed& ix, int width, int height, int bits) {
    const std::size_t stride = (static_cast<std::size_t>(width) * bits + 7) / 8;
    std::vector<std::uint8_t> rows(stride * height, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint8_t v = ix.index[static_cast<std::size_t>(y) * width + x];
            const std::size_t bit = static_cast<std::size_t>(x) * bits;
            rows[y * stride + bit / 8] |= static_cast<std::uint8_t>(v << (8 - bits - bit % 8));
        }
    return rows;
}

// Paeth predictor (PNG spec. 9.4).
int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/// One row filtered with `type` into out (without the type byte). `bpp`: bytes a pixel (>= 1).
void filter_row(int type, const std::uint8_t* row, const std::uint8_t* prior, std::size_t n, int bpp, std::uint8_t* out) {
    for (std::size_t i = 0; i < n; ++i) {
        const int a = i >= std::size_t(bpp) ? row[i - bpp] : 0, b = prior ? prior[i] : 0;
        const int c = prior && i >= std::size_t(bpp) ? prior[i - bpp] : 0;
        int pred = 0;
        switch (type) {
            case 1: pred = a; break;
            case 2: pred = b; break;
            case 3: pred = (a + b) / 2; break;
            case 4: pred = paeth(a, b, c); break;
            default: pred = 0;
        }
        out[i] = static_cast<std::uint8_t>(row[i] - pred);
    }
}

/// The filtered scanlines: each row's filter type byte, then its residuals.
std::vector<std::uint8_t> filter_rows(const std::vector<std::uint8_t>& rows, std::size_t stride, int height, int bpp,
                                      PngFilter filter) {
    std::vector<std::uint8_t> out((stride + 1) * height);
    std::vector<std::uint8_t> trial(stride);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = &rows[y * stride];
        const std::uint8_t* prior = y > 0 ? &rows[(y - 1) * stride] : nullptr;
        std::uint8_t* dst = &out[y * (stride + 1)];
        int type = static_cast<int>(filter);
        if (filter == PngFilter::adaptive) {
            long best = -1;
            for (int t = 0; t <= 4; ++t) {
                filter_row(t, row, prior, stride, bpp, trial.data());
                long sum = 0;  // residuals read as signed bytes
                for (std::uint8_t v : trial) sum += v < 128 ? v : 256 - v;
                if (best < 0 || sum < best) best = sum, type = t;
            }
        }
        dst[0] = static_cast<std::uint8_t>(type);
        filter_row(type, row, prior, stride, bpp, dst + 1);
    }
    return out;
}

void put_u32(std::string& s, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>(v >> (8 * k) & 0xff));
}

void put_chunk(std::string& png, const char* type, const std::string& data) {
    put_u32(png, static_cast<std::uint32_t>(data.size()));
    const std::size_t at = png.size();
    png.append(type, 4);
    png += data;
    const auto* p = reinterpret_cast<const Bytef*>(png.data() + at);
    put_u32(png, static_cast<std::uint32_t>(crc32(0L, p, static_cast<uInt>(4 + data.size()))));
}

std::string deflate_all(const std::vector<std::uint8_t>& raw, int level) {
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string out(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, raw.data(), static_cast<uLong>(raw.size()),
                  std::clamp(level, 0, 9)) != Z_OK)
        throw std::runtime_error("PNG: deflate failed");
    out.resize(size);
    return out;
}

}  // namespace

int count_colours(const Image& image, int limit) {
    std::unordered_map<std::uint32_t, int> seen;
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t i = 0; i < n && static_cast<int>(seen.size()) <= limit; ++i) seen.emplace(rgb_of(image, i), 0);
    return static_cast<int>(seen.size());
}

std::string encode_png(const Image& image, const PngEncoding& encoding) {
    const int w = image.width, h = image.height;
    Indexed ix;
    const bool indexed = encoding.palette && index_colours(image, ix);
    int bits = 8, bpp = 3, colour_type = 2;
    std::vector<std::uint8_t> rows;
    if (indexed) {
        const std::size_t n = ix.palette.size();
        bits = n <= 2 ? 1 : n <= 4 ? 2 : n <= 16 ? 4 : 8;
        bpp = 1, colour_type = 3;
        rows = pack_rows(ix, w, h, bits);
    } else {
        rows.resize(static_cast<std::size_t>(w) * h * 3);
        for (std::size_t i = 0, n = rows.size() / 3; i < n; ++i)
            std::copy_n(&image.rgba[4 * i], 3, &rows[3 * i]);
    }
    const std::size_t stride = (static_cast<std::size_t>(w) * bits * (indexed ? 1 : 3) + 7) / 8;
    const std::vector<std::uint8_t> filtered = filter_rows(rows, stride, h, bpp, encoding.filter);

    std::string png("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr;
    put_u32(ihdr, static_cast<std::uint32_t>(w));
    put_u32(ihdr, static_cast<std::uint32_t>(h));
    ihdr += {static_cast<char>(bits), static_cast<char>(colour_type), 0, 0, 0};  // deflate, adaptive filtering, no interlace
    put_chunk(png, "IHDR", ihdr);
    if (indexed) {
        std::string plte;
        for (std::uint32_t c : ix.palette)
            plte += {static_cast<char>(c >> 16), static_cast<char>(c >> 8 & 0xff), static_cast<char>(c & 0xff)};
        put_chunk(png, "PLTE", plte);
    }
    put_chunk(png, "IDAT", deflate_all(filtered, encoding.zlib_level));
    put_chunk(png, "IEND", "");
    return png;
}

}  // namespace snowdem::render
