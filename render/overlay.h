#pragma once
// 2D annotations drawn on the finished image on the CPU: text (stb_easy_font's
// segment font, scaled), the colour legend of the displacement map, and a
// heads-up panel of numbers.
#include "image.h"

#include <string>
#include <vector>

namespace snowdem::render {

/// Draws one line of text with its top-left corner at (x, y) px.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, const Rgba& colour);
/// Width of the text as draw_text draws it (px).
int text_width(const std::string& text, int scale);

/// Vertical colour bar of displacement_colour with ticks in mm, at the right
/// edge, vertically centred.
void draw_displacement_legend(Image& image, double full_scale_m, int scale);

/// A dark translucent panel with one line per entry, top-left. Returns the row
/// just below it (px).
int draw_info_panel(Image& image, const std::vector<std::string>& lines, int scale);

/// The board's cross-section seen from behind (left of the image = the
/// board's +y), tilted by the edge angle over the slope line, in a panel whose
/// top-left corner is (x, y) px: the edge angle at a glance.
void draw_edge_gauge(Image& image, int x, int y, double edge_angle_rad, int scale);

/// An anti-aliased line segment of the given width (px).
void draw_line(Image& image, double x0, double y0, double x1, double y1, double width, const Rgba& colour);

}  // namespace snowdem::render
