#include "overlay.h"

#include "colormap.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snowdem::render {

namespace {
constexpr Rgba kPanel{16, 20, 28, 170};
constexpr Rgba kText{240, 244, 250, 255};
constexpr int kLineHeight = 12;  // stb_easy_font glyphs are 7 px tall; 12 px a line

struct EasyFontVertex {
    float x, y, z;
    unsigned char colour[4];
};
}  // namespace

void draw_text(Image& image, int x, int y, const std::string& text, int scale, const Rgba& colour) {
    static thread_local std::vector<EasyFontVertex> quads;
    quads.resize(std::max<std::size_t>(64, text.size() * 300 / 4));  // ~270 bytes per char, 4 vertices a quad
    const int n = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, quads.data(),
                                      static_cast<int>(quads.size() * sizeof(EasyFontVertex)));
    for (int q = 0; q < n; ++q) {
        const EasyFontVertex* v = &quads[4 * q];
        float x0 = v[0].x, x1 = v[0].x, y0 = v[0].y, y1 = v[0].y;
        for (int k = 1; k < 4; ++k) {
            x0 = std::min(x0, v[k].x), x1 = std::max(x1, v[k].x);
            y0 = std::min(y0, v[k].y), y1 = std::max(y1, v[k].y);
        }
        image.fill_rect(x + int(std::lround(x0 * scale)), y + int(std::lround(y0 * scale)),
                        x + int(std::lround(x1 * scale)), y + int(std::lround(y1 * scale)), colour);
    }
}

int text_width(const std::string& text, int scale) {
    return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}

void draw_displacement_legend(Image& image, double full_scale_m, int scale) {
    const int bar_w = 14 * scale, bar_h = std::min(130 * scale, image.height / 2);
    const std::string title1 = "snow displacement", title2 = "from the settled bed (mm)";
    const int label_w = text_width(">= 000", scale);
    const int panel_w = std::max({text_width(title1, scale), text_width(title2, scale), bar_w + 6 * scale + label_w}) +
                        8 * scale;
    const int panel_h = bar_h + 2 * kLineHeight * scale + 14 * scale;
    const int px = image.width - panel_w - 8 * scale;
    const int py = (image.height - panel_h) / 2;
    image.fill_rect(px, py, px + panel_w, py + panel_h, kPanel);
    draw_text(image, px + 4 * scale, py + 4 * scale, title1, scale, kText);
    draw_text(image, px + 4 * scale, py + 4 * scale + kLineHeight * scale, title2, scale, kText);

    const int bx = px + 4 * scale, by = py + 2 * kLineHeight * scale + 8 * scale;
    for (int row = 0; row < bar_h; ++row) {
        const double s = 1.0 - double(row) / (bar_h - 1);  // full scale at the top
        image.fill_rect(bx, by + row, bx + bar_w, by + row + 1, displacement_colour(s));
    }
    const double full_mm = full_scale_m * 1000;
    for (int k = 0; k <= 4; ++k) {
        const double s = k / 4.0;
        const int y = by + int(std::lround((1 - s) * (bar_h - 1)));
        image.fill_rect(bx + bar_w, y, bx + bar_w + 3 * scale, y + std::max(1, scale / 2), kText);
        char label[32];
        std::snprintf(label, sizeof label, k == 4 ? ">= %g" : "%g", std::round(s * full_mm * 10) / 10);
        draw_text(image, bx + bar_w + 5 * scale, y - 3 * scale, label, scale, kText);
    }
}

int draw_info_panel(Image& image, const std::vector<std::string>& lines, int scale) {
    int w = 0;
    for (const auto& line : lines) w = std::max(w, text_width(line, scale));
    const int x = 8 * scale, y = 8 * scale;
    image.fill_rect(x, y, x + w + 8 * scale, y + int(lines.size()) * kLineHeight * scale + 6 * scale, kPanel);
    for (std::size_t i = 0; i < lines.size(); ++i)
        draw_text(image, x + 4 * scale, y + 4 * scale + int(i) * kLineHeight * scale, lines[i], scale, kText);
    return y + int(lines.size()) * kLineHeight * scale + 6 * scale;
}

void draw_line(Image& image, double x0, double y0, double x1, double y1, double width, const Rgba& colour) {
    const double dx = x1 - x0, dy = y1 - y0, length2 = dx * dx + dy * dy;
    const double h = width / 2 + 1;
    const int xa = int(std::floor(std::min(x0, x1) - h)), xb = int(std::ceil(std::max(x0, x1) + h));
    const int ya = int(std::floor(std::min(y0, y1) - h)), yb = int(std::ceil(std::max(y0, y1) + h));
    for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
            // distance from the pixel centre to the segment
            const double px = x + 0.5 - x0, py = y + 0.5 - y0;
            const double u = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
            const double d = std::hypot(px - u * dx, py - u * dy);
            const double coverage = std::clamp(width / 2 + 0.5 - d, 0.0, 1.0);
            if (coverage <= 0) continue;
            Rgba c = colour;
            c[3] = static_cast<std::uint8_t>(std::lround(colour[3] * coverage));
            image.blend(x, y, c);
        }
}

void draw_edge_gauge(Image& image, int x, int y, double edge_angle_rad, int scale) {
    const std::string title = "edge, seen from behind";
    const int w = std::max(110 * scale, text_width(title, scale) + 10 * scale), h = 44 * scale;
    image.fill_rect(x, y, x + w, y + h, kPanel);
    draw_text(image, x + 4 * scale, y + 3 * scale, title, scale, kText);
    const double cx = x + w / 2.0, cy = y + 30 * scale, half = 40.0 * scale;
    draw_line(image, x + 6.0 * scale, cy + 3 * scale, x + w - 6.0 * scale, cy + 3 * scale, 1.5 * scale, {150, 160, 175, 255});
    // image y grows downward: +y edge (image left) down for a positive angle
    const double c = std::cos(edge_angle_rad), s = std::sin(edge_angle_rad);
    draw_line(image, cx - half * c, cy + half * s, cx + half * c, cy - half * s, 3.0 * scale, {250, 130, 20, 255});
}

}  // namespace snowdem::render
