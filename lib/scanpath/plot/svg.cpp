#include "scanpath/plot/svg.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::plot {

void append_px(std::string& out, double v) {
    if (!std::isfinite(v))
        v = 0;
    long long c = std::llround(v * 100.0);
    if (c < 0) {
        out += '-';
        c = -c;
    }
    out += std::to_string(c / 100);
    const long long f = c % 100;
    if (f) {
        out += '.';
        out += static_cast<char>('0' + f / 10);
        if (f % 10)
            out += static_cast<char>('0' + f % 10);
    }
}

std::string px(double v) {
    std::string s;
    append_px(s, v);
    return s;
}

std::string xml_escape(std::string_view s) {
    std::string o;
    o.reserve(s.size());
    for (char c : s) {
        switch (c) {
        case '&':
            o += "&amp;";
            break;
        case '<':
            o += "&lt;";
            break;
        case '>':
            o += "&gt;";
            break;
        case '"':
            o += "&quot;";
            break;
        case '\'':
            o += "&apos;";
            break;
        default:
            // Control characters are not allowed in XML 1.0.
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n')
                o += ' ';
            else
                o += c;
        }
    }
    return o;
}

std::string hex(Rgb c) {
    static const char* d = "0123456789abcdef";
    std::string s = "#";
    for (std::uint8_t v : {c.r, c.g, c.b}) {
        s += d[v >> 4];
        s += d[v & 15];
    }
    return s;
}

Rgb path_colour(std::size_t i) {
    static const Rgb p[8] = {{44, 160, 44},   {255, 127, 14}, {148, 103, 189}, {140, 86, 75},
                             {227, 119, 194}, {23, 190, 207}, {188, 189, 34},  {0, 110, 100}};
    return p[i % 8];
}

Rgb height_ramp(double t) {
    if (!(t >= 0))
        t = 0;
    if (t > 1)
        t = 1;
    static const Rgb stop[5] = {
        {48, 18, 160}, {30, 150, 230}, {60, 190, 90}, {240, 220, 50}, {215, 40, 30}};
    const double u = t * 4;
    const int k = std::min(3, static_cast<int>(u));
    const double f = u - k;
    auto mix = [&](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
    };
    return {mix(stop[k].r, stop[k + 1].r), mix(stop[k].g, stop[k + 1].g),
            mix(stop[k].b, stop[k + 1].b)};
}

Rgb scale(Rgb c, double f) {
    auto s = [&](std::uint8_t v) {
        const long r = std::lround(v * f);
        return static_cast<std::uint8_t>(r < 0 ? 0 : r > 255 ? 255 : r);
    };
    return {s(c.r), s(c.g), s(c.b)};
}

std::string decimal_label(long long mant, int e) {
    std::string s;
    if (mant < 0) {
        s += '-';
        mant = -mant;
    }
    std::string d = std::to_string(mant);
    if (mant == 0)
        return "0";
    if (e >= 0) {
        s += d + std::string(static_cast<std::size_t>(e), '0');
        return s;
    }
    const std::size_t k = static_cast<std::size_t>(-e);
    if (d.size() <= k)
        d = std::string(k - d.size() + 1, '0') + d;
    std::string ip = d.substr(0, d.size() - k), fp = d.substr(d.size() - k);
    while (!fp.empty() && fp.back() == '0')
        fp.pop_back();
    s += ip;
    if (!fp.empty())
        s += "." + fp;
    return s;
}

namespace {

// step = m × 10^e, m ∈ {1, 2, 5}, nearest to raw from above.
void nice_step(double raw, int& m, int& e) {
    if (!(raw > 0) || !std::isfinite(raw)) {
        m = 1;
        e = 0;
        return;
    }
    e = static_cast<int>(std::floor(std::log10(raw)));
    const double f = raw / std::pow(10.0, e);
    if (f <= 1.0000001) {
        m = 1;
    } else if (f <= 2.0000001) {
        m = 2;
    } else if (f <= 5.0000001) {
        m = 5;
    } else {
        m = 1;
        ++e;
    }
}

} // namespace

std::vector<Tick> nice_ticks(double lo, double hi, int target) {
    std::vector<Tick> t;
    if (!(hi > lo))
        hi = lo + 1;
    int m = 1, e = 0;
    nice_step((hi - lo) / std::max(1, target), m, e);
    const double step = m * std::pow(10.0, e);
    const double eps = (hi - lo) * 1e-9;
    const auto k0 = static_cast<long long>(std::ceil((lo - eps) / step));
    const auto k1 = static_cast<long long>(std::floor((hi + eps) / step));
    for (long long k = k0; k <= k1 && t.size() < 100; ++k)
        t.push_back({static_cast<double>(k) * step, decimal_label(k * m, e)});
    return t;
}

Tick nice_length(double approx) {
    if (!(approx > 0) || !std::isfinite(approx))
        return {1, "1"};
    int e = static_cast<int>(std::floor(std::log10(approx)));
    const double f = approx / std::pow(10.0, e);
    const int m = f >= 5 ? 5 : f >= 2 ? 2 : 1;
    return {m * std::pow(10.0, e), decimal_label(m, e)};
}

Svg::Svg(double width, double height, std::string_view title) {
    s_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    s_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + px(width) +
          "\" height=\"" + px(height) + "\" viewBox=\"0 0 " + px(width) + " " + px(height) +
          "\" font-family=\"sans-serif\">\n";
    s_ += "<title>" + xml_escape(title) + "</title>\n";
    s_ += "<rect x=\"0\" y=\"0\" width=\"" + px(width) + "\" height=\"" + px(height) +
          "\" fill=\"#ffffff\"/>\n";
}

void Svg::text(double x, double y, std::string_view t, double size, std::string_view anchor,
               std::string_view extra) {
    s_ += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" font-size=\"" + px(size) + "\"";
    if (anchor != "start")
        s_ += " text-anchor=\"" + std::string(anchor) + "\"";
    if (!extra.empty())
        s_ += " " + std::string(extra);
    s_ += ">" + xml_escape(t) + "</text>\n";
}

void Svg::line(double x1, double y1, double x2, double y2, Rgb c, double w,
               std::string_view extra) {
    s_ += "<line x1=\"" + px(x1) + "\" y1=\"" + px(y1) + "\" x2=\"" + px(x2) + "\" y2=\"" + px(y2) +
          "\" stroke=\"" + hex(c) + "\" stroke-width=\"" + px(w) + "\"";
    if (!extra.empty())
        s_ += " " + std::string(extra);
    s_ += "/>\n";
}

void Svg::rect(double x, double y, double w, double h, std::string_view fill,
               std::string_view extra) {
    s_ += "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(w) + "\" height=\"" +
          px(h) + "\" fill=\"" + std::string(fill) + "\"";
    if (!extra.empty())
        s_ += " " + std::string(extra);
    s_ += "/>\n";
}

void Svg::circle(double x, double y, double r, Rgb fill, std::string_view extra) {
    s_ += "<circle cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" r=\"" + px(r) + "\" fill=\"" +
          hex(fill) + "\"";
    if (!extra.empty())
        s_ += " " + std::string(extra);
    s_ += "/>\n";
}

void Svg::open_group(std::string_view attrs) {
    s_ += "<g " + std::string(attrs) + ">\n";
}
void Svg::close_group() {
    s_ += "</g>\n";
}

void Svg::axes(const Frame& f, std::string_view xlabel, std::string_view ylabel, bool grid) {
    const Rgb grid_c{230, 230, 230};
    const auto xt = nice_ticks(f.x0, f.x1, std::max(2, static_cast<int>(f.width / 90)));
    const auto yt = nice_ticks(f.y0, f.y1, std::max(2, static_cast<int>(f.height / 60)));
    open_group("class=\"axes\"");
    if (grid) {
        for (const auto& t : xt)
            line(f.sx(t.value), f.top, f.sx(t.value), f.top + f.height, grid_c, 0.5);
        for (const auto& t : yt)
            line(f.left, f.sy(t.value), f.left + f.width, f.sy(t.value), grid_c, 0.5);
    }
    s_ += "<rect x=\"" + px(f.left) + "\" y=\"" + px(f.top) + "\" width=\"" + px(f.width) +
          "\" height=\"" + px(f.height) + "\" fill=\"none\" stroke=\"" + hex(kAxis) +
          "\" stroke-width=\"1\"/>\n";
    for (const auto& t : xt) {
        const double x = f.sx(t.value), y = f.top + f.height;
        line(x, y, x, y + 5, kAxis, 1);
        text(x, y + 17, t.label, 11, "middle");
    }
    for (const auto& t : yt) {
        const double y = f.sy(t.value);
        line(f.left - 5, y, f.left, y, kAxis, 1);
        text(f.left - 8, y + 4, t.label, 11, "end");
    }
    text(f.left + f.width / 2, f.top + f.height + 34, xlabel, 12, "middle");
    const double yx = f.left - 52, yy = f.top + f.height / 2;
    text(yx, yy, ylabel, 12, "middle", "transform=\"rotate(-90 " + px(yx) + " " + px(yy) + ")\"");
    close_group();
}

void Svg::scale_bar(const Frame& f, std::string_view units) {
    const Tick len = nice_length((f.x1 - f.x0) / 5);
    const double w = len.value / (f.x1 - f.x0) * f.width;
    const double x1 = f.left + f.width - 12, x0 = x1 - w, y = f.top + f.height - 12;
    open_group("class=\"scale-bar\"");
    rect(x0 - 6, y - 20, w + 12, 28, "#ffffff", "fill-opacity=\"0.8\"");
    line(x0, y, x1, y, kAxis, 2.5);
    line(x0, y - 4, x0, y + 4, kAxis, 1.5);
    line(x1, y - 4, x1, y + 4, kAxis, 1.5);
    text((x0 + x1) / 2, y - 6, len.label + " " + std::string(units), 11, "middle");
    close_group();
}

void Svg::legend(double x, double y, const std::vector<Entry>& entries) {
    open_group("class=\"legend\" font-size=\"11\"");
    for (const auto& e : entries) {
        if (e.dot)
            circle(x + 6, y - 4, 3.5, e.colour);
        else
            line(x, y - 4, x + 14, y - 4, e.colour, 2.5);
        text(x + 18, y, e.label, 11);
        std::size_t chars = 0; // code points, not bytes (labels may hold "∞", "µ")
        for (unsigned char c : e.label)
            chars += (c & 0xC0) != 0x80;
        x += 26 + 6.2 * static_cast<double>(chars);
    }
    close_group();
}

std::string Svg::finish() {
    s_ += "</svg>\n";
    return std::move(s_);
}

} // namespace scanpath::plot
