// svg.hpp: a small deterministic SVG writer for scan-plot — fixed-point coordinates, fixed
// colour palettes, "nice" axis ticks with exact decimal labels, axes and a scale bar.
//
// Determinism: every number written goes through append_px (rounded to 1/100 px with
// llround, trailing zeros dropped) or decimal_label (integer arithmetic), never printf or
// iostreams, so the same drawing gives the same bytes on any machine and locale.
// Output is standalone SVG 1.1 (valid XML, xmllint --noout passes), no scripts, no external
// resources; text uses the generic "sans-serif" family.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace scanpath::plot {

// Coordinate text: v rounded to 0.01, "-0" folded to "0", trailing zeros dropped ("12.5").
void append_px(std::string& out, double v);
std::string px(double v);

// XML text/attribute escaping of & < > " '.
std::string xml_escape(std::string_view s);

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};
std::string hex(Rgb c);         // "#rrggbb"
Rgb path_colour(std::size_t i); // categorical, 8 colours, no red/blue/grey (those mark
                                // features and ∞-parts)
Rgb height_ramp(double t);      // t in [0,1] (clamped): blue → cyan → green → yellow → red
Rgb scale(Rgb c, double f);     // c × f per channel, clamped to [0,255]

inline const Rgb kUpper{214, 39, 40}; // upper (convex) feature points
inline const Rgb kLower{31, 63, 191}; // lower (concave) feature points
inline const Rgb kInf{150, 150, 150}; // ∞-parts
inline const Rgb kAxis{51, 51, 51};

// Decimal text of mant × 10^exp10 without floating point ("-0.25", "1200").
std::string decimal_label(long long mant, int exp10);

struct Tick {
    double value;
    std::string label;
};
// 1-2-5 steps, about `target` ticks within [lo, hi] (inclusive, with a relative epsilon).
std::vector<Tick> nice_ticks(double lo, double hi, int target);
// The nice (1-2-5 × 10^k) length nearest below `approx`; label in decimal_label form.
Tick nice_length(double approx);

// A rectangle of the page showing data range [x0,x1] × [y0,y1] (y up).
struct Frame {
    double left = 0, top = 0, width = 0, height = 0;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    double sx(double x) const { return left + (x - x0) / (x1 - x0) * width; }
    double sy(double y) const { return top + (y1 - y) / (y1 - y0) * height; }
};

class Svg {
public:
    Svg(double width, double height, std::string_view title);
    std::string& raw() { return s_; }
    void text(double x, double y, std::string_view t, double size = 12,
              std::string_view anchor = "start", std::string_view extra = "");
    void line(double x1, double y1, double x2, double y2, Rgb c, double w,
              std::string_view extra = "");
    void rect(double x, double y, double w, double h, std::string_view fill,
              std::string_view extra = "");
    void circle(double x, double y, double r, Rgb fill, std::string_view extra = "");
    void open_group(std::string_view attrs);
    void close_group();
    // Axes around a frame: box, ticks and labels on the left and bottom, light grid lines.
    void axes(const Frame& f, std::string_view xlabel, std::string_view ylabel, bool grid = true);
    // Scale bar of a nice length ~ 1/5 of the frame width, bottom right inside the frame.
    void scale_bar(const Frame& f, std::string_view units);
    // Legend row: swatches (colour + label) from (x, y) to the right.
    struct Entry {
        Rgb colour;
        std::string label;
        bool dot = false; // a marker dot rather than a line swatch
    };
    void legend(double x, double y, const std::vector<Entry>& entries);
    std::string finish();

private:
    std::string s_;
};

} // namespace scanpath::plot
