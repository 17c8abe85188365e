// synth.cpp: scan line layout, along-line sampling and noise for generate_scan (synth.hpp).
//
// A scan is a list of straight projected segments (scan lines and, for Meander, the connectors
// between them), each flagged whether it starts a new true path. Along each segment the
// sampler walks the surface profile and emits a point every `spacing` of arc length (3D, or
// x-y for Sampling::Projected); the segment's end point is always emitted (when the remainder
// since the last sample is under half a step, the last sample moves to the end instead), so
// zig-zag and meander lines start exactly line_spacing from where the previous one ended.
#include "scanpath/synth/synth.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/synth/objects.hpp"
#include "scanpath/synth/rng.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace scanpath::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLineRatio = 2.5;   // line_spacing / spacing when derived
constexpr double kSmoothAmp = 0.3;   // nonuniform: smooth relative variation of the step
constexpr double kJitterAmp = 0.1;   // nonuniform: random relative variation per step
constexpr double kMaxPoints = 2.5e8; // refuse specs that would need more points
constexpr std::uint64_t kNoiseStream = 0x6E6F697365ULL; // "noise"
constexpr std::uint64_t kSpacingStream = 0x73706163ULL; // "spac"

struct Dir {
    double x, y;
};

// Unit direction at `deg` from the x axis; exact for multiples of 90 degrees.
Dir dir_from_deg(double deg) {
    double d = std::fmod(deg, 360.0);
    if (d < 0) {
        d += 360.0;
    }
    if (d == 0) {
        return {1, 0};
    }
    if (d == 90) {
        return {0, 1};
    }
    if (d == 180) {
        return {-1, 0};
    }
    if (d == 270) {
        return {0, -1};
    }
    const double r = d * kPi / 180.0;
    return {std::cos(r), std::sin(r)};
}

struct Segment {
    double ox = 0, oy = 0;   // start (x-y)
    double dx = 1, dy = 0;   // unit direction
    double len = 0;          // projected length
    bool new_path = true;    // first emitted point starts a new true path
    bool skip_first = false; // start point already emitted by the previous segment
};

// Parallel lines at direction `d` over rectangle `r`, `ls` apart, centred across it; each line
// is clipped to the rectangle (and, when clip_r > 0, to the disc of radius clip_r about the
// rectangle's centre), lines shorter than min_len are dropped. Ordered by increasing offset
// along the left normal (-d.y, d.x), each running in +d.
std::vector<Segment> parallel_lines(const detail::Rect& r, Dir d, double ls, double min_len,
                                    double clip_r) {
    const Dir n{-d.y, d.x};
    const double cx[4] = {r.x0, r.x1, r.x0, r.x1};
    const double cy[4] = {r.y0, r.y0, r.y1, r.y1};
    double nmin = 1e300, nmax = -1e300;
    for (int i = 0; i < 4; ++i) {
        const double o = cx[i] * n.x + cy[i] * n.y;
        nmin = std::min(nmin, o);
        nmax = std::max(nmax, o);
    }
    const double width = nmax - nmin;
    const auto m = static_cast<std::size_t>(std::floor(width / ls)) + 1;
    const double first = nmin + (width - static_cast<double>(m - 1) * ls) / 2;
    std::vector<Segment> lines;
    lines.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
        const double o = first + static_cast<double>(k) * ls;
        const double px = o * n.x, py = o * n.y;
        double t0 = -1e300, t1 = 1e300;
        auto clip = [&](double p, double dd, double lo, double hi) {
            if (std::abs(dd) < 1e-12) {
                if (p < lo || p > hi) {
                    t0 = 1e300; // parallel and outside: empty
                }
                return;
            }
            const double a = (lo - p) / dd, b = (hi - p) / dd;
            t0 = std::max(t0, std::min(a, b));
            t1 = std::min(t1, std::max(a, b));
        };
        clip(px, d.x, r.x0, r.x1);
        clip(py, d.y, r.y0, r.y1);
        if (clip_r > 0) { // |p + t d - c| <= clip_r
            const double ccx = (r.x0 + r.x1) / 2 - px, ccy = (r.y0 + r.y1) / 2 - py;
            const double tc = ccx * d.x + ccy * d.y;
            const double e = ccx * d.y - ccy * d.x; // distance of the centre from the line
            const double h2 = clip_r * clip_r - e * e;
            if (h2 <= 0) {
                continue;
            }
            t0 = std::max(t0, tc - std::sqrt(h2));
            t1 = std::min(t1, tc + std::sqrt(h2));
        }
        if (t1 - t0 < min_len) {
            continue;
        }
        Segment s;
        s.ox = px + t0 * d.x;
        s.oy = py + t0 * d.y;
        s.dx = d.x;
        s.dy = d.y;
        s.len = t1 - t0;
        lines.push_back(s);
    }
    return lines;
}

Segment reversed(const Segment& s) {
    Segment r = s;
    r.ox = s.ox + s.len * s.dx;
    r.oy = s.oy + s.len * s.dy;
    r.dx = -s.dx;
    r.dy = -s.dy;
    return r;
}

// The acquisition plan for a strategy (see docs/generator.md, "Strategies").
std::vector<Segment> plan_segments(const detail::Rect& r, const ScanSpec& spec, double s,
                                   double ls) {
    const double min_len = 2 * s;
    std::vector<Segment> out;
    switch (spec.strategy) {
    case Strategy::Raster:
        out = parallel_lines(r, {1, 0}, ls, min_len, spec.clip_radius);
        break;
    case Strategy::Oblique:
        out = parallel_lines(r, dir_from_deg(spec.angle_deg), ls, min_len, spec.clip_radius);
        break;
    case Strategy::CrossRaster: {
        out = parallel_lines(r, dir_from_deg(spec.angle_deg), ls, min_len, spec.clip_radius);
        const auto second =
            parallel_lines(r, dir_from_deg(spec.angle_deg + 90), ls, min_len, spec.clip_radius);
        out.insert(out.end(), second.begin(), second.end());
        break;
    }
    case Strategy::ZigZag:
    case Strategy::Meander: {
        const auto lines = parallel_lines(r, {1, 0}, ls, min_len, spec.clip_radius);
        for (std::size_t k = 0; k < lines.size(); ++k) {
            const Segment line = (k % 2 == 0) ? lines[k] : reversed(lines[k]);
            if (spec.strategy == Strategy::Meander && k > 0) {
                // Connector from the previous line's end to this line's start: a path of its own
                // (a break at each corner), as a direction-based splitter sees it: the corner
                // point where the line starts ends the connector, the line opens a new path.
                const Segment& prev = out.back();
                Segment c;
                c.ox = prev.ox + prev.len * prev.dx;
                c.oy = prev.oy + prev.len * prev.dy;
                const double ex = line.ox - c.ox, ey = line.oy - c.oy;
                c.len = std::hypot(ex, ey);
                c.dx = ex / c.len;
                c.dy = ey / c.len;
                c.new_path = true;
                c.skip_first = true;
                out.push_back(c);
                Segment l = line;
                l.new_path = true;
                l.skip_first = true;
                out.push_back(l);
            } else {
                out.push_back(line);
            }
        }
        break;
    }
    }
    return out;
}

// Mean of 1 / (1 + a sin(phi) + b v) over phi uniform and v uniform on [-1, 1]: the factor that
// keeps the expected point count of nonuniform sampling equal to the uniform one.
double nonuniform_count_factor() {
    const double a = kSmoothAmp, b = kJitterAmp;
    return (std::acosh((1 + b) / a) - std::acosh((1 - b) / a)) / (2 * b);
}

// Walks one segment's profile and emits samples (noise-free, on the surface).
class SegmentSampler {
public:
    SegmentSampler(const detail::Shape& shape, const ScanSpec& spec, double spacing, Rng& rng)
        : shape_(shape), spec_(spec), s_(spacing), rng_(rng), scale_(nonuniform_count_factor()) {}

    void run(const Segment& seg, std::uint32_t path, Scan& out) {
        seg_ = &seg;
        path_ = path;
        out_ = &out;
        emitted_in_seg_ = 0;
        if (spec_.nonuniform) {
            period_ = s_ * rng_.uniform(20, 60);
            phase_ = rng_.uniform(0, 2 * kPi);
        }
        w_ = 0;
        if (!seg.skip_first) {
            emit(0);
        }
        if (spec_.sampling == Sampling::Projected) {
            run_projected();
        } else {
            run_arc();
        }
    }

private:
    double z_at(double t) const {
        return shape_.height(seg_->ox + t * seg_->dx, seg_->oy + t * seg_->dy);
    }
    double next_step() {
        if (!spec_.nonuniform) {
            return s_;
        }
        const double m = 1 + kSmoothAmp * std::sin(2 * kPi * w_ / period_ + phase_) +
                         kJitterAmp * (2 * rng_.uniform01() - 1);
        return s_ * scale_ * m;
    }
    void emit(double t) {
        const double x = seg_->ox + t * seg_->dx, y = seg_->oy + t * seg_->dy;
        const double z = shape_.height(x, y);
        out_->points.push_back({x, y, z});
        out_->path_id.push_back(path_);
        out_->inf.push_back(z > out_->z_plate ? 0 : 1);
        ++emitted_in_seg_;
    }
    // The end rule: the segment's end point is always a sample.
    void finish(double remainder, double step) {
        if (remainder <= 0) {
            return; // the last sample is already at the end
        }
        if (remainder < 0.5 * step && emitted_in_seg_ >= 2) {
            out_->points.pop_back();
            out_->path_id.pop_back();
            out_->inf.pop_back();
            --emitted_in_seg_;
        }
        emit(seg_->len);
    }
    void run_projected() {
        const double len = seg_->len;
        double t = 0;
        for (;;) {
            const double step = next_step();
            if (t + step >= len) {
                finish(len - t, step);
                return;
            }
            t += step;
            w_ += step;
            emit(t);
        }
    }
    // Adaptive sub-steps (3D chord <= s/4) accumulate arc length; a sample falls where the
    // accumulated length reaches the step, interpolated inside the sub-step, z re-evaluated.
    void run_arc() {
        const double len = seg_->len;
        const double nominal = s_ / 4;
        const double smallest = nominal / 4096;
        double t = 0, z = z_at(0);
        double acc = 0, step = next_step();
        double dt = nominal;
        while (t < len) {
            double tn = 0, zn = 0, c = 0;
            for (;;) {
                tn = std::min(t + dt, len);
                zn = z_at(tn);
                c = std::sqrt((tn - t) * (tn - t) + (zn - z) * (zn - z));
                if (c <= nominal * 1.0001 || dt <= smallest) {
                    break;
                }
                dt *= 0.5;
            }
            if (acc + c >= step) {
                const double f = (step - acc) / c;
                double te = t + f * (tn - t);
                if (std::abs(z_at(te) - (z + f * (zn - z))) > 1e-4 * s_) {
                    // A kink inside the sub-step: bisect for arc length == step exactly.
                    double lo = t, hi = tn;
                    for (int i = 0; i < 40 && hi - lo > 1e-12 * (1 + std::abs(hi)); ++i) {
                        const double mid = 0.5 * (lo + hi);
                        const double zm = z_at(mid);
                        const double arc = std::sqrt((mid - t) * (mid - t) + (zm - z) * (zm - z));
                        (acc + arc < step ? lo : hi) = mid;
                    }
                    te = 0.5 * (lo + hi);
                }
                w_ += step;
                emit(te);
                t = te;
                z = out_->points.back()[2];
                acc = 0;
                step = next_step();
            } else {
                acc += c;
                t = tn;
                z = zn;
                dt = std::min(nominal, 2 * dt);
            }
        }
        finish(acc, step);
    }

    const detail::Shape& shape_;
    const ScanSpec& spec_;
    double s_;
    Rng& rng_;
    double scale_;
    const Segment* seg_ = nullptr;
    std::uint32_t path_ = 0;
    Scan* out_ = nullptr;
    std::size_t emitted_in_seg_ = 0;
    double period_ = 1, phase_ = 0, w_ = 0;
};

// Profile length of a segment (3D arc length, or x-y for Projected), for the density estimate.
double profile_length(const detail::Shape& shape, const Segment& seg, Sampling sampling,
                      double step) {
    if (sampling == Sampling::Projected) {
        return seg.len;
    }
    double total = 0, t = 0;
    double z = shape.height(seg.ox, seg.oy);
    while (t < seg.len) {
        double dt = step, tn = 0, zn = 0, c = 0;
        for (int i = 0; i < 16; ++i) {
            tn = std::min(t + dt, seg.len);
            zn = shape.height(seg.ox + tn * seg.dx, seg.oy + tn * seg.dy);
            c = std::sqrt((tn - t) * (tn - t) + (zn - z) * (zn - z));
            if (c <= 2 * step) {
                break;
            }
            dt *= 0.5;
        }
        total += c;
        t = tn;
        z = zn;
    }
    return total;
}

// Integral over the line offsets of the profile length (mm^2) for lines at direction d, and
// the width of the offset range. N ~ G / (line_spacing * spacing) points per pass.
struct Coverage {
    double g = 0, width = 0;
};
Coverage coverage(const detail::Shape& shape, const detail::Rect& r, Dir d, Sampling sampling,
                  double clip_r) {
    constexpr int kLines = 256;
    const Dir n{-d.y, d.x};
    const double cx[4] = {r.x0, r.x1, r.x0, r.x1};
    const double cy[4] = {r.y0, r.y0, r.y1, r.y1};
    double nmin = 1e300, nmax = -1e300;
    for (int i = 0; i < 4; ++i) {
        const double o = cx[i] * n.x + cy[i] * n.y;
        nmin = std::min(nmin, o);
        nmax = std::max(nmax, o);
    }
    Coverage cov;
    cov.width = nmax - nmin;
    const double dn = cov.width / kLines;
    const auto lines = parallel_lines(r, d, dn, 0, clip_r);
    for (const Segment& s : lines) {
        cov.g += profile_length(shape, s, sampling, 0.1) * dn;
    }
    return cov;
}

void check_spec(const ScanSpec& spec) {
    auto finite_nonneg = [](double v, const char* what) {
        if (!std::isfinite(v) || v < 0) {
            throw UsageError(std::string("synth: ") + what + " must be finite and >= 0");
        }
    };
    finite_nonneg(spec.spacing, "spacing");
    finite_nonneg(spec.line_spacing, "line_spacing");
    finite_nonneg(spec.noise_xy, "noise_xy");
    finite_nonneg(spec.noise_z, "noise_z");
    finite_nonneg(spec.clip_radius, "clip_radius");
    if (!std::isfinite(spec.angle_deg)) {
        throw UsageError("synth: angle_deg must be finite");
    }
    if (spec.spacing == 0 && spec.target_points < 100) {
        throw UsageError("synth: target_points must be >= 100 (or give a spacing)");
    }
}

} // namespace

double Scan::height(double x, double y) const {
    return shape ? shape->height(x, y) : z_plate;
}

bool Scan::on_object(double x, double y) const {
    return height(x, y) > z_plate;
}

std::size_t Scan::path_count() const {
    return path_id.empty() ? 0 : static_cast<std::size_t>(path_id.back()) + 1;
}

Scan generate_scan(const ScanSpec& spec_in) {
    check_spec(spec_in);
    Scan scan;
    scan.spec = spec_in;
    scan.shape = detail::make_shape(spec_in.object);
    scan.z_plate = 0;
    const detail::Shape& shape = *scan.shape;
    const detail::Rect region = shape.scan_region();

    // Spacing: N ~ G / (ls s) + W / s (Meander connectors), G summed over the passes.
    double s = spec_in.spacing, ls = spec_in.line_spacing;
    if (s == 0) {
        Coverage cov;
        if (spec_in.strategy == Strategy::Oblique || spec_in.strategy == Strategy::CrossRaster) {
            cov = coverage(shape, region, dir_from_deg(spec_in.angle_deg), spec_in.sampling,
                           spec_in.clip_radius);
            if (spec_in.strategy == Strategy::CrossRaster) {
                const Coverage c2 = coverage(shape, region, dir_from_deg(spec_in.angle_deg + 90),
                                             spec_in.sampling, spec_in.clip_radius);
                cov.g += c2.g;
            }
        } else {
            cov = coverage(shape, region, {1, 0}, spec_in.sampling, spec_in.clip_radius);
        }
        const double w = spec_in.strategy == Strategy::Meander ? cov.width : 0.0;
        const auto n = static_cast<double>(spec_in.target_points);
        if (ls > 0) {
            s = (cov.g / ls + w) / n;
        } else { // n s^2 - w s - g / ratio = 0
            s = (w + std::sqrt(w * w + 4 * n * cov.g / kLineRatio)) / (2 * n);
        }
    }
    if (ls == 0) {
        ls = kLineRatio * s;
    }
    const double area = (region.x1 - region.x0) * (region.y1 - region.y0);
    const double passes = spec_in.strategy == Strategy::CrossRaster ? 2 : 1;
    if (passes * area / (s * ls) > kMaxPoints) {
        throw UsageError("synth: spacing too fine (more than 2.5e8 points)");
    }
    scan.spacing = s;
    scan.line_spacing = ls;
    scan.spec.spacing = s;
    scan.spec.line_spacing = ls;

    const std::vector<Segment> plan = plan_segments(region, spec_in, s, ls);
    const auto expected = static_cast<std::size_t>(passes * area / (s * ls) * 1.2) + 1024;
    scan.points.reserve(expected);
    scan.path_id.reserve(expected);
    scan.inf.reserve(expected);

    Rng spacing_rng(splitmix64(spec_in.seed ^ kSpacingStream));
    SegmentSampler sampler(shape, spec_in, s, spacing_rng);
    std::uint32_t path = 0;
    bool first = true;
    for (const Segment& seg : plan) {
        if (seg.new_path && !first) {
            ++path;
        }
        first = false;
        sampler.run(seg, path, scan);
    }

    if (spec_in.noise_xy > 0 || spec_in.noise_z > 0) {
        Rng noise_rng(splitmix64(spec_in.seed ^ kNoiseStream));
        for (auto& p : scan.points) { // three draws per point, in acquisition order
            const double gx = noise_rng.gaussian();
            const double gy = noise_rng.gaussian();
            const double gz = noise_rng.gaussian();
            p[0] += spec_in.noise_xy * gx;
            p[1] += spec_in.noise_xy * gy;
            p[2] += spec_in.noise_z * gz;
        }
    }
    scan.creases = shape.creases();
    scan.outline = shape.outline();
    return scan;
}

ScanSpec piston_wfig2() {
    ScanSpec spec;
    spec.object = Object::Piston;
    spec.strategy = Strategy::Raster;
    spec.target_points = 11314;
    // A tactile digitizer commands its x-y positions exactly ([W]'s Renishaw Cyclone; see
    // testdata-real/lego_knight10b/NOTES.md): the noise is in z only.
    spec.noise_xy = 0;
    spec.noise_z = 0.005;
    // [W] digitized the piston's top surface: the raster covers the crown (diameter 79.9 mm,
    // chamfer, bowl, valve pockets), not the flanks down to a plate.
    spec.clip_radius = 79.9 / 2;
    spec.seed = 1;
    return spec;
}

std::string_view to_string(Object o) {
    switch (o) {
    case Object::Cylinders:
        return "cylinders";
    case Object::TorusCut:
        return "torus-cut";
    case Object::CTorus:
        return "c-torus";
    case Object::Roof:
        return "roof";
    case Object::Piston:
        return "piston";
    case Object::Steps:
        return "steps";
    case Object::Plane:
        return "plane";
    }
    return "?";
}

std::string_view to_string(Strategy s) {
    switch (s) {
    case Strategy::Raster:
        return "raster";
    case Strategy::ZigZag:
        return "zigzag";
    case Strategy::Oblique:
        return "oblique";
    case Strategy::Meander:
        return "meander";
    case Strategy::CrossRaster:
        return "cross-raster";
    }
    return "?";
}

std::string_view to_string(Sampling s) {
    return s == Sampling::Projected ? "projected" : "arc";
}

std::string_view to_string_kind(int kind) {
    return kind > 0 ? "upper" : (kind < 0 ? "lower" : "boundary");
}

Object parse_object(std::string_view name) {
    for (Object o : {Object::Cylinders, Object::TorusCut, Object::CTorus, Object::Roof,
                     Object::Piston, Object::Steps, Object::Plane}) {
        if (name == to_string(o)) {
            return o;
        }
    }
    throw UsageError("unknown object '" + std::string(name) +
                     "' (cylinders|torus-cut|c-torus|roof|piston|steps|plane)");
}

Strategy parse_strategy(std::string_view name) {
    for (Strategy s : {Strategy::Raster, Strategy::ZigZag, Strategy::Oblique, Strategy::Meander,
                       Strategy::CrossRaster}) {
        if (name == to_string(s)) {
            return s;
        }
    }
    throw UsageError("unknown strategy '" + std::string(name) +
                     "' (raster|zigzag|oblique|meander|cross-raster)");
}

Sampling parse_sampling(std::string_view name) {
    if (name == "arc") {
        return Sampling::ArcLength;
    }
    if (name == "projected") {
        return Sampling::Projected;
    }
    throw UsageError("unknown sampling '" + std::string(name) + "' (arc|projected)");
}

} // namespace scanpath::synth
