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

} // namespace scanpath::plot
