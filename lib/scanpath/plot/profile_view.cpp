#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/mesh/edge_table.hpp"
#include "scanpath/plot/view_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace scanpath::plot {

namespace {

struct ProfilePath {
    long long id = 0;
    const Path* path = nullptr;
    std::vector<double> w; // arc length of each point, offset included
    double offset = 0, length = 0;
    const Path* raw = nullptr;
    std::vector<double> raw_w;
};

std::vector<double> arc_length(const std::vector<PathPoint>& P) {
    std::vector<double> w(P.size(), 0.0);
    for (std::size_t i = 1; i < P.size(); ++i)
        w[i] = w[i - 1] + std::hypot(P[i].x - P[i - 1].x, P[i].y - P[i - 1].y);
    return w;
}

// Arc length along `main` (with arc lengths w) of each point of `other`, by projecting onto
// main's segments with a forward-moving search window.
std::vector<double> project_onto(const std::vector<PathPoint>& main, const std::vector<double>& w,
                                 const std::vector<PathPoint>& other) {
    std::vector<double> r(other.size(), 0.0);
    if (main.size() < 2) {
        const auto ow = arc_length(other);
        return ow;
    }
    std::size_t s = 0;
    const std::size_t nseg = main.size() - 1;
    for (std::size_t j = 0; j < other.size(); ++j) {
        const auto& q = other[j];
        double best = std::numeric_limits<double>::infinity(), best_w = 0;
        std::size_t best_s = s;
        const std::size_t hi = std::min(nseg, s + 64);
        for (std::size_t k = s; k < hi; ++k) {
            const auto& a = main[k];
            const auto& b = main[k + 1];
            const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
            double t = l2 > 0 ? ((q.x - a.x) * dx + (q.y - a.y) * dy) / l2 : 0;
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            const double ex = a.x + t * dx - q.x, ey = a.y + t * dy - q.y;
            const double d2 = ex * ex + ey * ey;
            if (d2 < best) {
                best = d2;
                best_s = k;
                best_w = w[k] + t * (w[k + 1] - w[k]);
            }
        }
        s = best_s;
        r[j] = best_w;
    }
    return r;
}

int extra_index(const StreamHeader& h, const char* name) {
    const auto ex = h.extra_columns();
    for (std::size_t i = 0; i < ex.size(); ++i)
        if (ex[i] == name)
            return static_cast<int>(i);
    return -1;
}

// The paths of the profile view: ids opt.path_from..path_to (the first path when none is
// given), with their raw counterparts when raw paths are given.
std::vector<ProfilePath> select_profiles(const std::vector<Path>& paths,
                                         const std::vector<Path>* raw, const ScanPlotOptions& opt) {
    long long from = opt.path_from, to = opt.path_to;
    if (from < 0) {
        from = path_id(paths[0], 0);
        to = from;
    }
    if (to < from)
        to = from;
    std::vector<ProfilePath> sel;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const long long id = path_id(paths[i], i);
        if (id >= from && id <= to) {
            ProfilePath pp;
            pp.id = id;
            pp.path = &paths[i];
            sel.push_back(pp);
        }
    }
    if (sel.empty())
        throw UsageError("no path with id in " + std::to_string(from) + ".." + std::to_string(to));
    if (sel.size() > 200)
        throw UsageError("profile of " + std::to_string(sel.size()) +
                         " paths: choose at most 200 (--path / --paths)");
    if (raw) {
        for (auto& pp : sel)
            for (std::size_t i = 0; i < raw->size(); ++i)
                if (path_id((*raw)[i], i) == pp.id) {
                    pp.raw = &(*raw)[i];
                    break;
                }
    }
    return sel;
}

// Arc lengths side by side: each path after the previous one and a gap (3 % of the total);
// returns the gap, the box of (w, z) over all points in b.
double lay_out_profiles(std::vector<ProfilePath>& sel, Box& b) {
    double total = 0;
    for (auto& pp : sel) {
        pp.w = arc_length(pp.path->points);
        pp.length = pp.w.empty() ? 0 : pp.w.back();
        if (pp.raw)
            pp.raw_w = project_onto(pp.path->points, pp.w, pp.raw->points);
        total += pp.length;
    }
    const double gap = sel.size() > 1 ? std::max(total * 0.03, 1e-9) : 0;
    double off = 0;
    for (auto& pp : sel) {
        pp.offset = off;
        for (std::size_t i = 0; i < pp.w.size(); ++i) {
            pp.w[i] += off;
            b.add(pp.w[i], pp.path->points[i].z);
        }
        if (pp.raw)
            for (std::size_t i = 0; i < pp.raw_w.size(); ++i) {
                pp.raw_w[i] += off;
                b.add(pp.raw_w[i], pp.raw->points[i].z);
            }
        off += pp.length + gap;
    }
    return gap;
}

// The valuation columns of the stream (-1: absent).
struct ValuationColumns {
    int av, cv, uv, nv;
    std::size_t extras;
    explicit ValuationColumns(const StreamHeader& h)
        : av(extra_index(h, "av")), cv(extra_index(h, "cv")), uv(extra_index(h, "uv")),
          nv(extra_index(h, "nv")), extras(h.extra_columns().size()) {}
    bool any() const { return av >= 0 || cv >= 0 || uv >= 0 || nv >= 0; }
};

// The profile panel's frame (the page is opt.width wide; the valuation panel goes below).
Frame profile_frame(const Box& b, const ScanPlotOptions& opt) {
    const double L = 78, R = 24, T = 64;
    double dz = b.y1 - b.y0, dw = b.x1 - b.x0;
    if (!(dz > 0))
        dz = std::max(1e-3, std::fabs(b.y0) * 1e-3);
    if (!(dw > 0))
        dw = 1;
    Frame f;
    f.left = L;
    f.top = T;
    f.width = opt.width - L - R;
    f.height = 340;
    f.x0 = b.x0 - 0.01 * dw;
    f.x1 = b.x1 + 0.01 * dw;
    f.y0 = b.y0 - 0.06 * dz;
    f.y1 = b.y1 + 0.10 * dz;
    return f;
}

// Title, subtitle (the paths, the vertical exaggeration), legend and axes.
void profile_header(Svg& svg, const Frame& f, const std::vector<ProfilePath>& sel, bool raw,
                    const ScanPlotOptions& opt) {
    const double exag = (f.height / (f.y1 - f.y0)) / (f.width / (f.x1 - f.x0));
    const std::string title = opt.title.empty() ? "Profile" : opt.title;
    const std::string sub = (sel.size() == 1 ? "path " + std::to_string(sel[0].id)
                                             : "paths " + std::to_string(sel.front().id) + ".." +
                                                   std::to_string(sel.back().id)) +
                            ", z over arc length; vertical exaggeration x" +
                            plot::decimal_label(std::llround(exag * 10), -1);
    svg.text(f.left, 18, title, 14, "start", "font-weight=\"bold\"");
    svg.text(f.left, 34, sub, 11, "start", "fill=\"#444444\"");
    std::vector<Svg::Entry> leg;
    leg.push_back({Rgb{31, 58, 147}, raw ? "filtered" : "profile"});
    if (raw)
        leg.push_back({Rgb{170, 170, 170}, "raw"});
    leg.push_back({plot::kUpper, "upper feature", true});
    leg.push_back({plot::kLower, "lower feature", true});
    svg.legend(f.left, 50, leg);
    const std::string u = units_label(opt.units);
    svg.axes(f, "arc length w [" + u + "]", opt.axis_names[2] + " [" + u + "]");
}

// Dashed separators between the paths and their labels.
void draw_separators(Svg& svg, const Frame& f, const std::vector<ProfilePath>& sel, double gap) {
    svg.open_group("class=\"separators\" font-size=\"10\" fill=\"#555555\"");
    for (const auto& pp : sel) {
        const double x = f.sx(pp.offset);
        if (&pp != &sel.front())
            svg.line(x - f.width * gap / (f.x1 - f.x0) / 2, f.top,
                     x - f.width * gap / (f.x1 - f.x0) / 2, f.top + f.height, Rgb{200, 200, 200},
                     0.8, "stroke-dasharray=\"3 3\"");
        svg.text(x + 2, f.top + 12, "path " + std::to_string(pp.id), 10);
    }
    svg.close_group();
}

// The raw paths in grey under the profiles (their points too when there are few).
void draw_raw_profiles(Svg& svg, const Frame& f, const std::vector<ProfilePath>& sel, Poly& poly) {
    svg.open_group("class=\"raw\"");
    for (const auto& pp : sel) {
        if (!pp.raw)
            continue;
        poly.clear();
        const auto& P = pp.raw->points;
        for (std::size_t i = 0; i < P.size(); ++i)
            poly.add(f.sx(pp.raw_w[i]), f.sy(P[i].z), i == 0 || i + 1 == P.size());
        poly.finish();
        polyline(svg, poly, Rgb{170, 170, 170}, 0.8);
        if (P.size() <= 3000)
            for (std::size_t i = 0; i < P.size(); ++i)
                svg.circle(f.sx(pp.raw_w[i]), f.sy(P[i].z), 1.3, Rgb{150, 150, 150});
    }
    svg.close_group();
}

// The profiles, one polyline per run of surface or ∞ edges.
void draw_profiles(Svg& svg, const Frame& f, const std::vector<ProfilePath>& sel, Poly& poly) {
    svg.open_group("class=\"profile\"");
    for (const auto& pp : sel) {
        const auto& P = pp.path->points;
        if (P.size() == 1)
            svg.circle(f.sx(pp.w[0]), f.sy(P[0].z), 1.5, Rgb{31, 58, 147});
        plot::for_each_inf_run(P, [&](std::size_t i, std::size_t j, bool inf) {
            poly.clear();
            for (std::size_t k = i; k <= j; ++k)
                poly.add(f.sx(pp.w[k]), f.sy(P[k].z),
                         k == i || k == j || P[k].feature != FeatureKind::None);
            poly.finish();
            polyline(svg, poly, inf ? plot::kInf : Rgb{31, 58, 147}, 1.3);
        });
    }
    svg.close_group();
}

// ▲ sitting on an upper bend, ▼ hanging below a lower one.
void draw_feature_marks(Svg& svg, const Frame& f, const std::vector<ProfilePath>& sel) {
    svg.open_group("class=\"features\" stroke=\"#ffffff\" stroke-width=\"0.6\"");
    for (const auto& pp : sel) {
        const auto& P = pp.path->points;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P[i].feature == FeatureKind::None)
                continue;
            const double x = f.sx(pp.w[i]), y = f.sy(P[i].z);
            const bool up = P[i].feature == FeatureKind::Upper;
            const double s = up ? -1 : 1, r = 5;
            std::string d = "M" + px(x - r * 0.8) + " " + px(y) + "L" + px(x + r * 0.8) + " " +
                            px(y) + "L" + px(x) + " " + px(y + s * r * 1.6) + "Z";
            svg.raw() += "<path d=\"" + d + "\" fill=\"" + plot::hex(feature_colour(P[i].feature)) +
                         "\"/>\n";
        }
    }
    svg.close_group();
}

// The valuation panel in frame g: av, cv, uv, nv over arc length, clamped to [0, 1], and the
// threshold.
void draw_valuations(Svg& svg, const Frame& g, const std::vector<ProfilePath>& sel,
                     const ValuationColumns& vc, Poly& poly, const ScanPlotOptions& opt) {
    const std::string u = units_label(opt.units);
    svg.axes(g, "arc length w [" + u + "]", "valuation");
    svg.line(g.left, g.sy(opt.threshold), g.left + g.width, g.sy(opt.threshold), Rgb{120, 120, 120},
             0.8, "stroke-dasharray=\"5 3\"");
    struct C {
        int col;
        Rgb colour;
        const char* name;
        double w;
    };
    const C cs[4] = {{vc.av, Rgb{255, 127, 14}, "av", 1.0},
                     {vc.cv, Rgb{44, 160, 44}, "cv", 1.0},
                     {vc.uv, Rgb{148, 103, 189}, "uv", 1.0},
                     {vc.nv, Rgb{20, 20, 20}, "nv", 1.5}};
    const std::size_t ne = vc.extras;
    std::vector<Svg::Entry> vleg;
    svg.open_group("class=\"valuations\"");
    for (const auto& c : cs) {
        if (c.col < 0)
            continue;
        vleg.push_back({c.colour, c.name});
        for (const auto& pp : sel) {
            const auto& P = pp.path->points;
            if (pp.path->extra.size() < P.size() * ne)
                continue;
            poly.clear();
            for (std::size_t i = 0; i < P.size(); ++i) {
                double v = pp.path->extra[i * ne + static_cast<std::size_t>(c.col)];
                v = v < 0 ? 0 : v > 1 ? 1 : v;
                poly.add(g.sx(pp.w[i]), g.sy(v), i == 0 || i + 1 == P.size());
            }
            poly.finish();
            polyline(svg, poly, c.colour, c.w);
        }
    }
    svg.close_group();
    vleg.push_back({Rgb{120, 120, 120}, "threshold " + io::format_number(opt.threshold)});
    svg.legend(g.left + 8, g.top - 8, vleg);
}

} // namespace

std::string plot_profile(const std::vector<Path>& paths, const StreamHeader& header,
                         const std::vector<Path>* raw, const StreamHeader* raw_header,
                         const ScanPlotOptions& opt) {
    (void)raw_header;
    if (paths.empty())
        throw InputError("", 0, "no paths to plot");
    std::vector<ProfilePath> sel = select_profiles(paths, raw, opt);
    Box b;
    const double gap = lay_out_profiles(sel, b);
    const ValuationColumns vc(header);
    const double gapv = 56, vh = vc.any() ? 170 : 0;
    const Frame f = profile_frame(b, opt);
    const double W = opt.width, H = f.top + f.height + (vc.any() ? gapv + vh : 0) + 50;
    Svg svg(W, H, opt.title.empty() ? "Profile" : opt.title);
    profile_header(svg, f, sel, raw != nullptr, opt);
    if (sel.size() > 1)
        draw_separators(svg, f, sel, gap);
    Poly poly;
    if (raw)
        draw_raw_profiles(svg, f, sel, poly);
    draw_profiles(svg, f, sel, poly);
    draw_feature_marks(svg, f, sel);
    if (vc.any()) {
        Frame g = f;
        g.top = f.top + f.height + gapv;
        g.height = vh;
        g.y0 = 0;
        g.y1 = 1.05;
        draw_valuations(svg, g, sel, vc, poly, opt);
    }
    return svg.finish();
}

} // namespace scanpath::plot
