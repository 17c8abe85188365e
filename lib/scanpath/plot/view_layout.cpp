#include "scanpath/plot/view_layout.hpp"

#include "scanpath/io/format_number.hpp"
#include "scanpath/mesh/edge_table.hpp"

#include <map>

namespace scanpath::plot {

Frame equal_scale_frame(Box b, const ScanPlotOptions& opt, double right_margin, double& w,
                        double& h) {
    if (b.empty())
        b = Box{0, 1, 0, 1};
    double dx = b.x1 - b.x0, dy = b.y1 - b.y0;
    if (!(dx > 0) && !(dy > 0))
        dx = dy = 1;
    if (!(dx > 0))
        dx = dy * 1e-3;
    if (!(dy > 0))
        dy = dx * 1e-3;
    const double pad = 0.02 * std::max(dx, dy);
    b.x0 -= pad;
    b.x1 += pad;
    b.y0 -= pad;
    b.y1 += pad;
    dx = b.x1 - b.x0;
    dy = b.y1 - b.y0;
    const double L = 78, T = 64, B = 50;
    double pw = opt.width - L - right_margin;
    double ph = pw * dy / dx;
    const double max_ph = opt.max_height - T - B;
    if (ph > max_ph) {
        ph = max_ph;
        pw = ph * dx / dy;
    }
    if (ph < 80) { // very flat data: keep a readable band, widen the y range
        const double extra = (80 / pw * dx - dy) / 2;
        b.y0 -= extra;
        b.y1 += extra;
        ph = 80;
    }
    Frame f;
    f.left = L;
    f.top = T;
    f.width = pw;
    f.height = ph;
    f.x0 = b.x0;
    f.x1 = b.x1;
    f.y0 = b.y0;
    f.y1 = b.y1;
    w = L + pw + right_margin;
    h = T + ph + B;
    return f;
}

std::string units_label(const std::string& u) {
    return u == "um" ? "µm" : u;
}

void polyline(Svg& svg, const Poly& p, Rgb c, double w, const char* extra) {
    if (p.size() < 2)
        return;
    std::string& s = svg.raw();
    s += "<polyline points=\"" + p.str() + "\" fill=\"none\" stroke=\"" + plot::hex(c) +
         "\" stroke-width=\"" + px(w) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (*extra)
        s += std::string(" ") + extra;
    s += "/>\n";
}

Rgb feature_colour(FeatureKind k) {
    return k == FeatureKind::Upper ? plot::kUpper : plot::kLower;
}

long long path_id(const Path& p, std::size_t ordinal) {
    if (auto v = get_attr(p.attrs, "path")) {
        long long id = 0;
        if (io::parse_int(*v, id))
            return id;
    }
    return static_cast<long long>(ordinal);
}

std::string count_text(std::size_t n, const char* what) {
    return std::to_string(n) + " " + what;
}

void draw_mesh_edges(Svg& svg, const MeshData& m, const Frame& f, bool untagged) {
    const auto et = mesh::build_edge_table(m);
    std::vector<unsigned char> kind(et.edges.size(), 0); // 0 none,1 path,2 inf,3 feature,4 bnd
    std::vector<std::array<std::uint32_t, 2>> extra_feature;
    for (const auto& e : m.edges) {
        const std::size_t i = et.find(e.a, e.b);
        if (i == et.edges.size()) {
            if (e.kind == EdgeKind::Feature)
                extra_feature.push_back({e.a, e.b});
            continue;
        }
        if (!kind[i])
            kind[i] = static_cast<unsigned char>(e.kind);
    }
    for (std::size_t i = 0; i < et.edges.size(); ++i)
        if (et.face_count[i] == 1 && kind[i] != 3)
            kind[i] = 4;
    // styles: 0 other, 1 path/inf, 2 feature upper, 3 feature lower, 4 feature mixed, 5 boundary
    std::string d[6];
    auto seg = [&](std::string& s, std::uint32_t a, std::uint32_t b) {
        const auto& p = m.vertices[a];
        const auto& q = m.vertices[b];
        s += 'M';
        plot::append_px(s, f.sx(p.x));
        s += ' ';
        plot::append_px(s, f.sy(p.y));
        s += 'L';
        plot::append_px(s, f.sx(q.x));
        s += ' ';
        plot::append_px(s, f.sy(q.y));
    };
    auto feature_style = [&](std::uint32_t a, std::uint32_t b) {
        const auto ka = m.vertices[a].feature, kb = m.vertices[b].feature;
        if (ka == FeatureKind::Lower && kb != FeatureKind::Upper)
            return 3;
        if (kb == FeatureKind::Lower && ka != FeatureKind::Upper)
            return 3;
        if (ka != kb && ka != FeatureKind::None && kb != FeatureKind::None)
            return 4;
        return 2;
    };
    for (std::size_t i = 0; i < et.edges.size(); ++i) {
        const auto [a, b] = et.edges[i];
        const int k = kind[i];
        if (k == 0) {
            if (!untagged)
                continue;
            const auto& p = m.vertices[a];
            const auto& q = m.vertices[b];
            if (std::hypot(f.sx(p.x) - f.sx(q.x), f.sy(p.y) - f.sy(q.y)) < kMinStepPx)
                continue;
            seg(d[0], a, b);
        } else if (k == 1 || k == 2) {
            seg(d[1], a, b);
        } else if (k == 3) {
            seg(d[feature_style(a, b)], a, b);
        } else {
            seg(d[5], a, b);
        }
    }
    for (const auto& e : extra_feature)
        seg(d[feature_style(e[0], e[1])], e[0], e[1]);
    const char* colour[6] = {"#cfcfcf", "#9a9a9a", "#d62728", "#1f3fbf", "#8e44ad", "#111111"};
    const char* width[6] = {"0.5", "0.7", "1.6", "1.6", "1.6", "1.3"};
    const char* cls[6] = {"mesh-other",    "mesh-path",     "feature-upper",
                          "feature-lower", "feature-mixed", "boundary"};
    for (int k = 0; k < 6; ++k) {
        if (d[k].empty())
            continue;
        svg.raw() += "<path class=\"" + std::string(cls[k]) + "\" d=\"" + d[k] +
                     "\" fill=\"none\" stroke=\"" + colour[k] + "\" stroke-width=\"" + width[k] +
                     "\" stroke-linecap=\"round\"/>\n";
    }
}
} // namespace scanpath::plot
