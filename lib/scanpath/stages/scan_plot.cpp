#include "scanpath/stages/scan_plot.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/mesh/edge_table.hpp"
#include "scanpath/plot/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace scanpath {

using plot::Frame;
using plot::px;
using plot::Rgb;
using plot::Svg;

namespace {

constexpr double kMinStepPx = 0.4;

struct Box {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    void add(double x, double y) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    bool empty() const { return !(x1 >= x0); }
};

// Page layout for an equal-scale x–y view. Returns the frame; page size in w, h.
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

// Polyline point list builder with screen-space thinning.
class Poly {
public:
    void add(double x, double y, bool force) {
        if (!pts_.empty() && !force && std::hypot(x - lx_, y - ly_) < kMinStepPx) {
            pend_ = true;
            px_ = x;
            py_ = y;
            return;
        }
        emit(x, y);
    }
    void finish() {
        if (pend_)
            emit(px_, py_);
    }
    bool empty() const { return n_ == 0; }
    std::size_t size() const { return n_; }
    const std::string& str() const { return pts_; }
    void clear() {
        pts_.clear();
        n_ = 0;
        pend_ = false;
    }

private:
    void emit(double x, double y) {
        if (!pts_.empty())
            pts_ += ' ';
        plot::append_px(pts_, x);
        pts_ += ',';
        plot::append_px(pts_, y);
        lx_ = x;
        ly_ = y;
        pend_ = false;
        ++n_;
    }
    std::string pts_;
    double lx_ = 0, ly_ = 0, px_ = 0, py_ = 0;
    bool pend_ = false;
    std::size_t n_ = 0;
};

void polyline(Svg& svg, const Poly& p, Rgb c, double w, const char* extra = "") {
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

// Mesh edges on a frame, one <path> per style.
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

} // namespace

std::string plot_top(const std::vector<Path>& paths, const StreamHeader& header,
                     const MeshData* mesh, const ScanPlotOptions& opt) {
    (void)header;
    Box b;
    std::size_t npts = 0, nup = 0, nlo = 0, ninf = 0;
    for (const auto& p : paths)
        for (const auto& q : p.points) {
            b.add(q.x, q.y);
            ++npts;
            nup += q.feature == FeatureKind::Upper;
            nlo += q.feature == FeatureKind::Lower;
            ninf += q.inf;
        }
    if (mesh)
        for (const auto& v : mesh->vertices)
            b.add(v.x, v.y);
    double W = 0, H = 0;
    const Frame f = equal_scale_frame(b, opt, 24, W, H);
    std::string title = opt.title.empty() ? "Top view" : opt.title;
    std::string sub = count_text(paths.size(), "paths") + ", " + count_text(npts, "points") +
                      ", features " + std::to_string(nup) + " upper / " + std::to_string(nlo) +
                      " lower";
    if (ninf)
        sub += ", " + count_text(ninf, "∞-points");
    if (mesh)
        sub += "; mesh " + count_text(mesh->vertices.size(), "vertices") + ", " +
               count_text(mesh->faces.size(), "triangles");
    Svg svg(W, H, title);
    svg.text(f.left, 18, title, 14, "start", "font-weight=\"bold\"");
    svg.text(f.left, 34, sub, 11, "start", "fill=\"#444444\"");
    std::vector<Svg::Entry> leg;
    if (!paths.empty())
        leg.push_back({plot::path_colour(0), "path"});
    if (ninf)
        leg.push_back({plot::kInf, "∞-part"});
    if (nup)
        leg.push_back({plot::kUpper, "upper feature", true});
    if (nlo)
        leg.push_back({plot::kLower, "lower feature", true});
    if (mesh) {
        leg.push_back({Rgb{190, 190, 190}, "mesh edge"});
        leg.push_back({Rgb{17, 17, 17}, "boundary"});
    }
    svg.legend(f.left, 50, leg);
    const std::string u = units_label(opt.units);
    svg.axes(f, opt.axis_names[0] + " [" + u + "]", opt.axis_names[1] + " [" + u + "]");
    if (mesh) {
        svg.open_group("class=\"mesh\"");
        draw_mesh_edges(svg, *mesh, f, true);
        svg.close_group();
    }
    svg.open_group("class=\"paths\"");
    Poly poly;
    for (std::size_t pi = 0; pi < paths.size(); ++pi) {
        const auto& P = paths[pi].points;
        const Rgb colour = plot::path_colour(pi);
        if (P.size() == 1) {
            svg.circle(f.sx(P[0].x), f.sy(P[0].y), 1.2, P[0].inf ? plot::kInf : colour);
            continue;
        }
        // Runs of segments with the same ∞ state.
        std::size_t i = 0;
        while (i + 1 < P.size()) {
            const bool inf = P[i].inf || P[i + 1].inf;
            std::size_t j = i;
            while (j + 1 < P.size() && (P[j].inf || P[j + 1].inf) == inf)
                ++j;
            poly.clear();
            for (std::size_t k = i; k <= j; ++k)
                poly.add(f.sx(P[k].x), f.sy(P[k].y), k == i || k == j);
            poly.finish();
            polyline(svg, poly, inf ? plot::kInf : colour, inf ? 0.9 : 1.2);
            i = j;
        }
    }
    svg.close_group();
    svg.open_group("class=\"features\" stroke=\"#ffffff\" stroke-width=\"0.5\"");
    for (const auto& p : paths)
        for (const auto& q : p.points)
            if (q.feature != FeatureKind::None)
                svg.circle(f.sx(q.x), f.sy(q.y), 2.6, feature_colour(q.feature));
    svg.close_group();
    svg.scale_bar(f, u);
    return svg.finish();
}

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
        std::size_t i = 0;
        if (P.size() == 1)
            svg.circle(f.sx(pp.w[0]), f.sy(P[0].z), 1.5, Rgb{31, 58, 147});
        while (i + 1 < P.size()) {
            const bool inf = P[i].inf || P[i + 1].inf;
            std::size_t j = i;
            while (j + 1 < P.size() && (P[j].inf || P[j + 1].inf) == inf)
                ++j;
            poly.clear();
            for (std::size_t k = i; k <= j; ++k)
                poly.add(f.sx(pp.w[k]), f.sy(P[k].z),
                         k == i || k == j || P[k].feature != FeatureKind::None);
            poly.finish();
            polyline(svg, poly, inf ? plot::kInf : Rgb{31, 58, 147}, 1.3);
            i = j;
        }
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

// Shaded view: the x-y box and z range of the vertices used by some face.
void used_extent(const MeshData& m, Box& b, double& z0, double& z1) {
    z0 = std::numeric_limits<double>::infinity();
    z1 = -z0;
    std::vector<unsigned char> used(m.vertices.size(), 0);
    for (const auto& t : m.faces)
        for (auto v : t)
            used[v] = 1;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        if (!used[i])
            continue;
        const auto& v = m.vertices[i];
        b.add(v.x, v.y);
        z0 = std::min(z0, v.z);
        z1 = std::max(z1, v.z);
    }
    if (!(z1 > z0)) {
        z0 = z0 < z1 ? z0 : (std::isfinite(z0) ? z0 - 0.5 : 0);
        z1 = z0 + 1;
    }
}

// The colour of a face at height z: height ramp, Lambert shading (light from azimuth 315°,
// altitude 45°) or their product, quantised so that neighbouring cells share colours.
class FaceShader {
public:
    FaceShader(const MeshData& m, bool use_h, bool use_l, double z0, double z1)
        : m_(m), use_h_(use_h), use_l_(use_l), z0_(z0), z1_(z1) {}

    Rgb operator()(std::uint32_t fi, double z) const {
        const double lx = -0.5, ly = 0.5, lz = std::sqrt(0.5);
        const Rgb base{205, 210, 220};
        const auto& t = m_.faces[fi];
        const auto& a = m_.vertices[t[0]];
        const auto& p = m_.vertices[t[1]];
        const auto& c = m_.vertices[t[2]];
        const double ux = p.x - a.x, uy = p.y - a.y, uz = p.z - a.z;
        const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
        double lam = 1;
        if (nn > 0) {
            if (nz < 0) {
                nx = -nx;
                ny = -ny;
                nz = -nz;
            }
            lam = std::max(0.0, (nx * lx + ny * ly + nz * lz) / nn);
        }
        const double lq = std::round(lam * 32) / 32; // quantised
        const double tq = std::round((z - z0_) / (z1_ - z0_) * 64) / 64;
        if (use_h_ && use_l_)
            return plot::scale(plot::height_ramp(tq), 0.35 + 0.65 * lq);
        if (use_h_)
            return plot::height_ramp(tq);
        return plot::scale(base, 0.2 + 0.8 * lq);
    }

private:
    const MeshData& m_;
    const bool use_h_, use_l_;
    const double z0_, z1_;
};

// Every triangle as a path, lowest centroid first (painter's order).
void draw_triangles(Svg& svg, const MeshData& m, const Frame& f, const FaceShader& colour_of) {
    std::vector<std::pair<double, std::uint32_t>> order;
    order.reserve(m.faces.size());
    for (std::uint32_t i = 0; i < m.faces.size(); ++i) {
        const auto& t = m.faces[i];
        order.push_back({(m.vertices[t[0]].z + m.vertices[t[1]].z + m.vertices[t[2]].z) / 3, i});
    }
    std::sort(order.begin(), order.end());
    svg.open_group("class=\"triangles\" stroke-width=\"0.6\" stroke-linejoin=\"round\"");
    for (const auto& [zc, fi] : order) {
        const auto& t = m.faces[fi];
        const std::string c = plot::hex(colour_of(fi, zc));
        std::string d = "M";
        for (int k = 0; k < 3; ++k) {
            const auto& v = m.vertices[t[static_cast<std::size_t>(k)]];
            if (k)
                d += 'L';
            plot::append_px(d, f.sx(v.x));
            d += ' ';
            plot::append_px(d, f.sy(v.y));
        }
        svg.raw() += "<path d=\"" + d + "Z\" fill=\"" + c + "\" stroke=\"" + c + "\"/>\n";
    }
    svg.close_group();
}

// A z-buffer of cells: per cell the highest face whose triangle covers the cell's centre.
struct CellRaster {
    std::size_t cols, rows;
    double cell;
    std::vector<double> zbuf;
    std::vector<std::uint32_t> fbuf; // 0xffffffff: empty
};

// Scan-convert face fi into the raster (barycentric test at the cell centres).
void raster_face(const MeshData& m, const Frame& f, std::uint32_t fi, CellRaster& R) {
    const auto& t = m.faces[fi];
    double sx[3], sy[3], sz[3];
    for (int k = 0; k < 3; ++k) {
        const auto& v = m.vertices[t[static_cast<std::size_t>(k)]];
        sx[k] = (f.sx(v.x) - f.left) / R.cell;
        sy[k] = (f.sy(v.y) - f.top) / R.cell;
        sz[k] = v.z;
    }
    const double det = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    if (det == 0)
        return;
    const double mnx = std::min({sx[0], sx[1], sx[2]}), mxx = std::max({sx[0], sx[1], sx[2]});
    const double mny = std::min({sy[0], sy[1], sy[2]}), mxy = std::max({sy[0], sy[1], sy[2]});
    const long c0 = std::max(0L, static_cast<long>(std::ceil(mnx - 0.5)));
    const long c1 =
        std::min(static_cast<long>(R.cols) - 1, static_cast<long>(std::floor(mxx - 0.5)));
    const long r0 = std::max(0L, static_cast<long>(std::ceil(mny - 0.5)));
    const long r1 =
        std::min(static_cast<long>(R.rows) - 1, static_cast<long>(std::floor(mxy - 0.5)));
    for (long r = r0; r <= r1; ++r)
        for (long c = c0; c <= c1; ++c) {
            const double qx = c + 0.5, qy = r + 0.5;
            const double l1 =
                ((qx - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (qy - sy[0])) / det;
            const double l2 =
                ((sx[1] - sx[0]) * (qy - sy[0]) - (qx - sx[0]) * (sy[1] - sy[0])) / det;
            const double l0 = 1 - l1 - l2;
            if (l0 < -1e-9 || l1 < -1e-9 || l2 < -1e-9)
                continue;
            const double z = l0 * sz[0] + l1 * sz[1] + l2 * sz[2];
            const std::size_t k =
                static_cast<std::size_t>(r) * R.cols + static_cast<std::size_t>(c);
            if (z > R.zbuf[k]) {
                R.zbuf[k] = z;
                R.fbuf[k] = fi;
            }
        }
}

// The raster as run-length rectangles, grouped by colour (ordered map: deterministic).
void draw_raster_runs(Svg& svg, const Frame& f, const CellRaster& R, const FaceShader& colour_of) {
    auto key_at = [&](std::size_t k) {
        const Rgb col = colour_of(R.fbuf[k], R.zbuf[k]);
        return (std::uint32_t{col.r} << 16) | (std::uint32_t{col.g} << 8) | col.b;
    };
    std::map<std::uint32_t, std::string> by_colour;
    for (std::size_t r = 0; r < R.rows; ++r) {
        std::size_t c = 0;
        while (c < R.cols) {
            const std::size_t k = r * R.cols + c;
            if (R.fbuf[k] == 0xffffffffu) {
                ++c;
                continue;
            }
            const std::uint32_t key = key_at(k);
            std::size_t e = c + 1;
            while (e < R.cols && R.fbuf[r * R.cols + e] != 0xffffffffu &&
                   key_at(r * R.cols + e) == key)
                ++e;
            std::string& d = by_colour[key];
            d += 'M';
            plot::append_px(d, f.left + static_cast<double>(c) * R.cell);
            d += ' ';
            plot::append_px(d, f.top + static_cast<double>(r) * R.cell);
            d += 'h';
            plot::append_px(d, static_cast<double>(e - c) * R.cell);
            d += 'v';
            plot::append_px(d, R.cell);
            d += 'h';
            plot::append_px(d, -static_cast<double>(e - c) * R.cell);
            d += 'z';
            c = e;
        }
    }
    svg.open_group("class=\"raster\" shape-rendering=\"crispEdges\"");
    for (const auto& [key, d] : by_colour) {
        const Rgb col{static_cast<std::uint8_t>(key >> 16), static_cast<std::uint8_t>(key >> 8),
                      static_cast<std::uint8_t>(key)};
        svg.raw() += "<path fill=\"" + plot::hex(col) + "\" d=\"" + d + "\"/>\n";
    }
    svg.close_group();
}

// A large mesh as cells of opt.cell px (at least 0.25): the highest face per cell.
void draw_raster(Svg& svg, const MeshData& m, const Frame& f, const FaceShader& colour_of,
                 double cell_px) {
    CellRaster R;
    R.cell = cell_px > 0.25 ? cell_px : 0.25;
    R.cols = static_cast<std::size_t>(std::ceil(f.width / R.cell));
    R.rows = static_cast<std::size_t>(std::ceil(f.height / R.cell));
    R.zbuf.assign(R.cols * R.rows, -std::numeric_limits<double>::infinity());
    R.fbuf.assign(R.cols * R.rows, 0xffffffffu);
    for (std::uint32_t fi = 0; fi < m.faces.size(); ++fi)
        raster_face(m, f, fi, R);
    draw_raster_runs(svg, f, R, colour_of);
}

// The mesh's feature edges on top (when it has any).
void draw_feature_tags(Svg& svg, const MeshData& m, const Frame& f) {
    bool tagged = false;
    for (const auto& e : m.edges)
        tagged = tagged || e.kind == EdgeKind::Feature;
    if (!tagged)
        return;
    MeshData only = m;
    only.faces.clear();
    only.edges.clear();
    for (const auto& e : m.edges)
        if (e.kind == EdgeKind::Feature)
            only.edges.push_back(e);
    svg.open_group("class=\"feature-edges\"");
    draw_mesh_edges(svg, only, f, false);
    svg.close_group();
}

// The height colour bar right of the frame, with ticks over z0..z1.
void draw_colour_bar(Svg& svg, const Frame& f, double z0, double z1, const std::string& label) {
    const double bx = f.left + f.width + 14, bw = 14, by = f.top, bh = f.height;
    svg.open_group("class=\"colour-bar\"");
    const int steps = 64;
    for (int i = 0; i < steps; ++i) {
        const double t0 = static_cast<double>(i) / steps;
        svg.rect(bx, by + bh * (1 - t0 - 1.0 / steps), bw, bh / steps + 0.3,
                 plot::hex(plot::height_ramp(t0 + 0.5 / steps)));
    }
    svg.raw() += "<rect x=\"" + px(bx) + "\" y=\"" + px(by) + "\" width=\"" + px(bw) +
                 "\" height=\"" + px(bh) + "\" fill=\"none\" stroke=\"#333333\"/>\n";
    for (const auto& t : plot::nice_ticks(z0, z1, 8)) {
        const double y = by + bh * (1 - (t.value - z0) / (z1 - z0));
        svg.line(bx + bw, y, bx + bw + 4, y, plot::kAxis, 1);
        svg.text(bx + bw + 6, y + 4, t.label, 10);
    }
    svg.text(bx, by - 6, label, 11);
    svg.close_group();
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

std::string plot_shaded(const MeshData& m, const ScanPlotOptions& opt) {
    if (opt.shading != "height" && opt.shading != "lambert" && opt.shading != "both")
        throw UsageError("--shading: expected height, lambert or both");
    const bool use_h = opt.shading != "lambert", use_l = opt.shading != "height";
    Box b;
    double z0 = 0, z1 = 0;
    used_extent(m, b, z0, z1);
    double W = 0, H = 0;
    const Frame f = equal_scale_frame(b, opt, use_h ? 84 : 24, W, H);
    const FaceShader colour_of(m, use_h, use_l, z0, z1);
    const std::string title = opt.title.empty() ? "Shaded mesh" : opt.title;
    const bool raster = m.faces.size() > opt.max_triangles;
    const std::string sub = count_text(m.faces.size(), "triangles") + ", " +
                            (opt.shading == "both" ? "height colour x Lambert shading"
                             : use_h               ? "height colour"
                                                   : "Lambert shading") +
                            (raster ? "; drawn as " + px(opt.cell) + " px cells" : "");
    Svg svg(W, H, title);
    svg.text(f.left, 18, title, 14, "start", "font-weight=\"bold\"");
    svg.text(f.left, 34, sub, 11, "start", "fill=\"#444444\"");
    const std::string u = units_label(opt.units);
    svg.axes(f, opt.axis_names[0] + " [" + u + "]", opt.axis_names[1] + " [" + u + "]", false);
    if (raster)
        draw_raster(svg, m, f, colour_of, opt.cell);
    else
        draw_triangles(svg, m, f, colour_of);
    draw_feature_tags(svg, m, f);
    if (use_h)
        draw_colour_bar(svg, f, z0, z1, opt.axis_names[2] + " [" + u + "]");
    svg.scale_bar(f, u);
    return svg.finish();
}

} // namespace scanpath
