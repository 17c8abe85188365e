// objects.cpp: geometry of the synthetic test objects (see objects.hpp, docs/generator.md).
//
// All objects live on the plate region around (50, 40) mm. Each height() is a max / min of
// simple closed-form pieces; the crease and outline curves are the analytic loci of their
// kinks, so they lie on the surface by construction.
#include "scanpath/synth/objects.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace scanpath::synth::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
using P3 = std::array<double, 3>;

double sq(double v) {
    return v * v;
}

Curve make_curve(int kind, bool closed, std::vector<P3> pts, std::string label) {
    Curve c;
    c.kind = kind;
    c.closed = closed;
    c.pts = std::move(pts);
    c.label = std::move(label);
    return c;
}

// Vertices of an arc of radius r about (cx, cy) at height z from angle a0 to a1 (radians,
// either direction), first vertex at a0, last at a1 (included when include_end).
void append_arc(std::vector<P3>& pts, double cx, double cy, double r, double a0, double a1,
                double z, bool include_end) {
    const double len = std::abs(a1 - a0) * r;
    const double by_length = std::ceil(len / (0.8 * kCurveStep));
    const double by_angle = std::ceil(std::abs(a1 - a0) / (kPi / 16));
    const auto n = static_cast<int>(std::max({1.0, by_length, by_angle}));
    const int last = include_end ? n : n - 1;
    for (int i = 0; i <= last; ++i) {
        const double a = a0 + (a1 - a0) * static_cast<double>(i) / n;
        pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a), z});
    }
}

Curve circle_curve(double cx, double cy, double r, double z, int kind, std::string label) {
    std::vector<P3> pts;
    const double a1 = 2 * kPi;
    const auto n = static_cast<int>(std::max(64.0, std::ceil(a1 * r / (0.8 * kCurveStep))));
    pts.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double a = a1 * static_cast<double>(i) / n;
        pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a), z});
    }
    return make_curve(kind, true, std::move(pts), std::move(label));
}

Rect bbox_of(const std::vector<Curve>& curves, double margin) {
    Rect r{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
           std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const Curve& c : curves) {
        for (const P3& p : c.pts) {
            r.x0 = std::min(r.x0, p[0]);
            r.y0 = std::min(r.y0, p[1]);
            r.x1 = std::max(r.x1, p[0]);
            r.y1 = std::max(r.y1, p[1]);
        }
    }
    r.x0 -= margin;
    r.y0 -= margin;
    r.x1 += margin;
    r.y1 += margin;
    return r;
}

// ----------------------------------------------------------------------------------------
// Cylinders: three upright cylinders with flat tops on a 100 x 80 plate region.
class CylindersShape final : public Shape {
public:
    double height(double x, double y) const override {
        const double k = wall_slope();
        double z = 0;
        for (const Cyl& c : cyl_) {
            const double d = std::sqrt(sq(x - c.cx) + sq(y - c.cy));
            const double zc = d <= c.r ? c.h : c.h - k * (d - c.r);
            z = std::max(z, zc);
        }
        return z;
    }
    Rect scan_region() const override { return Rect{0, 0, 100, 80}; }
    std::vector<Curve> creases() const override {
        std::vector<Curve> out;
        for (std::size_t i = 0; i < cyl_.size(); ++i) {
            const Cyl& c = cyl_[i];
            const std::string name = "cyl" + std::to_string(i);
            out.push_back(circle_curve(c.cx, c.cy, c.r, c.h, kUpper, name + "-rim"));
            out.push_back(circle_curve(c.cx, c.cy, foot_radius(c), 0, kLower, name + "-foot"));
        }
        return out;
    }
    std::vector<Curve> outline() const override {
        std::vector<Curve> out;
        for (std::size_t i = 0; i < cyl_.size(); ++i) {
            const Cyl& c = cyl_[i];
            out.push_back(circle_curve(c.cx, c.cy, foot_radius(c), 0, kBoundary,
                                       "cyl" + std::to_string(i) + "-foot"));
        }
        return out;
    }

private:
    struct Cyl {
        double cx, cy, r, h;
    };
    static double foot_radius(const Cyl& c) { return c.r + c.h / wall_slope(); }
    std::vector<Cyl> cyl_{{25, 28, 12, 15}, {68, 50, 8, 25}, {32, 60, 10, 20}};
};

// ----------------------------------------------------------------------------------------
// TorusCut: upper half of a torus (R 30, r 10) centred at (50, 45); the part beyond the
// vertical plane x = 50 + 25 is cut away, leaving a steep cut face.
class TorusCutShape final : public Shape {
public:
    TorusCutShape() : vmax_(std::sqrt(sq(kR + kr) - sq(kCut))) {}

    double height(double x, double y) const override {
        const double u = x - kCx;
        const double v = y - kCy;
        if (u <= kCut) {
            return torus(u, v);
        }
        return std::max(0.0, torus(kCut, v) - wall_slope() * (u - kCut));
    }
    Rect scan_region() const override { return bbox_of(outline(), kMargin); }
    std::vector<Curve> creases() const override {
        std::vector<Curve> out;
        std::vector<P3> edge;
        std::vector<P3> foot;
        const int n = 2000; // v = vmax sin(phi): dense where the section meets the plate
        for (int i = 0; i <= n; ++i) {
            const double phi = -kPi / 2 + kPi * static_cast<double>(i) / n;
            const double v = vmax_ * std::sin(phi);
            const double t = torus(kCut, v);
            edge.push_back({kCx + kCut, kCy + v, t});
            foot.push_back({kCx + kCut + t / wall_slope(), kCy + v, 0});
        }
        // Curved in 3D: sampled densely instead of densified (chords would leave the surface).
        out.push_back(make_curve(kUpper, false, std::move(edge), "cut-edge"));
        out.push_back(make_curve(kLower, false, std::move(foot), "cut-foot"));
        std::vector<P3> arc;
        const double a0 = std::acos(kCut / (kR + kr));
        append_arc(arc, kCx, kCy, kR + kr, a0, 2 * kPi - a0, 0, true);
        out.push_back(make_curve(kLower, false, std::move(arc), "torus-outer-foot"));
        out.push_back(circle_curve(kCx, kCy, kR - kr, 0, kLower, "torus-inner-foot"));
        return out;
    }
    std::vector<Curve> outline() const override {
        // Outer boundary: the outer foot arc (x <= cut), then the foot of the cut face.
        std::vector<P3> pts;
        const double a0 = std::acos(kCut / (kR + kr));
        append_arc(pts, kCx, kCy, kR + kr, a0, 2 * kPi - a0, 0, false);
        const int n = 2000;
        for (int i = 0; i < n; ++i) { // v from -vmax (arc end) up to just below +vmax
            const double phi = -kPi / 2 + kPi * static_cast<double>(i) / n;
            const double v = vmax_ * std::sin(phi);
            pts.push_back({kCx + kCut + torus(kCut, v) / wall_slope(), kCy + v, 0});
        }
        std::vector<Curve> out;
        out.push_back(make_curve(kBoundary, true, std::move(pts), "outer"));
        out.push_back(circle_curve(kCx, kCy, kR - kr, 0, kBoundary, "inner"));
        return out;
    }

private:
    static constexpr double kCx = 50, kCy = 45, kR = 30, kr = 10, kCut = 25;
    static double torus(double u, double v) {
        const double q = sq(kr) - sq(std::sqrt(u * u + v * v) - kR);
        return q > 0 ? std::sqrt(q) : 0.0;
    }
    double vmax_;
};

// ----------------------------------------------------------------------------------------
// CTorus: the upper half of a whole torus ring (R 30, r 10) centred at (50, 40), cut open by
// removing the 60 deg sector about the +x axis: two steep radial cut faces at +-30 deg fall
// into the gap. The footprint is a "C": the central hole and the gap are one region of plate.
class CTorusShape final : public Shape {
public:
    CTorusShape() {
        const double a = kHalfGapDeg * kPi / 180;
        faces_ = {Face{{std::cos(a), std::sin(a)}, {std::sin(a), -std::cos(a)}, "a"},
                  Face{{std::cos(a), -std::sin(a)}, {std::sin(a), std::cos(a)}, "b"}};
    }

    double height(double x, double y) const override {
        const double u = x - kCx;
        const double v = y - kCy;
        if (!in_gap(u, v)) {
            return section(std::sqrt(u * u + v * v));
        }
        double z = 0;
        for (const Face& f : faces_) { // the wall below each cut edge, falling into the gap
            const double s = u * f.dir[0] + v * f.dir[1];
            const double d = u * f.into_gap[0] + v * f.into_gap[1];
            z = std::max(z, section(s) - wall_slope() * d);
        }
        return z;
    }
    Rect scan_region() const override { return bbox_of(outline(), kMargin); }
    std::vector<Curve> creases() const override {
        std::vector<Curve> out;
        for (const Face& f : faces_) {
            out.push_back(
                make_curve(kUpper, false, face_curve(f, false, true), "cut-edge-" + f.name));
            out.push_back(
                make_curve(kLower, false, face_curve(f, true, true), "cut-foot-" + f.name));
        }
        const double a0 = kHalfGapDeg * kPi / 180;
        std::vector<P3> outer;
        append_arc(outer, kCx, kCy, kR + kr, a0, 2 * kPi - a0, 0, true);
        out.push_back(make_curve(kLower, false, std::move(outer), "torus-outer-foot"));
        std::vector<P3> inner;
        append_arc(inner, kCx, kCy, kR - kr, a0, 2 * kPi - a0, 0, true);
        out.push_back(make_curve(kLower, false, std::move(inner), "torus-inner-foot"));
        return out;
    }
    std::vector<Curve> outline() const override {
        // One closed curve around the C: outer foot arc, foot of cut face b inwards, inner
        // foot arc backwards, foot of cut face a outwards.
        const double a0 = kHalfGapDeg * kPi / 180;
        std::vector<P3> pts;
        append_arc(pts, kCx, kCy, kR + kr, a0, 2 * kPi - a0, 0, false);
        const std::vector<P3> foot_b = face_curve(faces_[1], true, true); // inner to outer
        pts.insert(pts.end(), foot_b.rbegin(), foot_b.rend() - 1);
        append_arc(pts, kCx, kCy, kR - kr, 2 * kPi - a0, a0, 0, false);
        const std::vector<P3> foot_a = face_curve(faces_[0], true, false);
        pts.insert(pts.end(), foot_a.begin(), foot_a.end());
        std::vector<Curve> out;
        out.push_back(make_curve(kBoundary, true, std::move(pts), "outline"));
        return out;
    }

private:
    struct Face {
        std::array<double, 2> dir;      // unit vector along the cut plane, away from the centre
        std::array<double, 2> into_gap; // unit normal of the cut plane pointing into the gap
        std::string name;
    };
    static constexpr double kCx = 50, kCy = 40, kR = 30, kr = 10, kHalfGapDeg = 30;
    // Height of the torus section at distance s from the axis (0 off the tube).
    static double section(double s) {
        const double q = sq(kr) - sq(s - kR);
        return q > 0 ? std::sqrt(q) : 0.0;
    }
    bool in_gap(double u, double v) const {
        return u > 0 && std::abs(v) < u * std::tan(kHalfGapDeg * kPi / 180);
    }
    // The cut edge (foot = false) or the foot of the cut face (foot = true) of face f, from
    // the inner foot (s = R - r) to the outer (s = R + r); the last vertex only when
    // include_end. Sampled densely in the section angle (chords would leave the surface).
    std::vector<P3> face_curve(const Face& f, bool foot, bool include_end) const {
        const int n = 2000;
        std::vector<P3> pts;
        for (int i = 0; i < n + (include_end ? 1 : 0); ++i) {
            const double phi = -kPi / 2 + kPi * static_cast<double>(i) / n;
            const double s = kR + kr * std::sin(phi);
            const double z = (i == 0 || i == n) ? 0.0 : kr * std::cos(phi);
            const double d = foot ? z / wall_slope() : 0.0;
            pts.push_back({kCx + s * f.dir[0] + d * f.into_gap[0],
                           kCy + s * f.dir[1] + d * f.into_gap[1], foot ? 0.0 : z});
        }
        return pts;
    }
    std::array<Face, 2> faces_;
};

// ----------------------------------------------------------------------------------------
// Roof: an L-shaped building with a hip roof (eaves 12 mm, pitch 35 deg), plan rotated 25 deg
// so no ridge is parallel to a scan axis. In plan coordinates (a, b) the L is the union of
// the wings A = [0,60] x [0,20] and B = [0,20] x [0,50]; the roof is the max of the two wings'
// hip roofs, which creates the valley from the inner corner (20, 20) to the ridge junction.
class RoofShape final : public Shape {
public:
    RoofShape()
        : ca_(std::cos(kAngleDeg * kPi / 180)), sa_(std::sin(kAngleDeg * kPi / 180)),
          pitch_(std::tan(kPitchDeg * kPi / 180)) {}

    double height(double x, double y) const override {
        const double dx = x - kCx;
        const double dy = y - kCy;
        const double a = ca_ * dx + sa_ * dy + kLa;
        const double b = -sa_ * dx + ca_ * dy + kLb;
        return std::max({0.0, wing(kWingA, a, b), wing(kWingB, a, b)});
    }
    Rect scan_region() const override { return bbox_of(outline(), kMargin); }
    std::vector<Curve> creases() const override {
        const double zr = kEave + 10 * pitch_; // ridge height (wings are 20 wide)
        std::vector<Curve> out;
        auto seg = [&](int kind, P3 p, P3 q, const char* label) {
            out.push_back(
                make_curve(kind, false, to_world(densify({p, q}, false, kCurveStep)), label));
        };
        seg(kUpper, {10, 10, zr}, {50, 10, zr}, "ridge-a");
        seg(kUpper, {10, 10, zr}, {10, 40, zr}, "ridge-b");
        seg(kUpper, {0, 0, kEave}, {10, 10, zr}, "hip-outer");
        seg(kUpper, {60, 0, kEave}, {50, 10, zr}, "hip-a1");
        seg(kUpper, {60, 20, kEave}, {50, 10, zr}, "hip-a2");
        seg(kUpper, {0, 50, kEave}, {10, 40, zr}, "hip-b1");
        seg(kUpper, {20, 50, kEave}, {10, 40, zr}, "hip-b2");
        seg(kLower, {20, 20, kEave}, {10, 10, zr}, "valley");
        std::vector<P3> eave;
        for (const auto& v : kPlan) {
            eave.push_back({v[0], v[1], kEave});
        }
        out.push_back(make_curve(kUpper, true, to_world(densify(eave, true, kCurveStep)), "eave"));
        Curve foot = foot_curve();
        foot.kind = kLower;
        out.push_back(std::move(foot));
        return out;
    }
    std::vector<Curve> outline() const override {
        Curve foot = foot_curve();
        foot.kind = kBoundary;
        return {foot};
    }

private:
    struct Box {
        double a0, b0, a1, b1;
    };
    static constexpr double kAngleDeg = 25, kPitchDeg = 35, kEave = 12;
    static constexpr double kCx = 50, kCy = 40; // world position of the plan point (kLa, kLb)
    static constexpr double kLa = 30, kLb = 25;
    static constexpr Box kWingA{0, 0, 60, 20};
    static constexpr Box kWingB{0, 0, 20, 50};
    static constexpr std::array<std::array<double, 2>, 6> kPlan{
        {{0, 0}, {60, 0}, {60, 20}, {20, 20}, {20, 50}, {0, 50}}}; // counter-clockwise

    double wing(const Box& w, double a, double b) const {
        const double da = std::max({w.a0 - a, 0.0, a - w.a1});
        const double db = std::max({w.b0 - b, 0.0, b - w.b1});
        if (da == 0 && db == 0) {
            return kEave + pitch_ * std::min({a - w.a0, w.a1 - a, b - w.b0, w.b1 - b});
        }
        return kEave - wall_slope() * std::sqrt(da * da + db * db);
    }
    std::vector<P3> to_world(std::vector<P3> pts) const {
        for (P3& p : pts) {
            const double a = p[0] - kLa;
            const double b = p[1] - kLb;
            p[0] = kCx + ca_ * a - sa_ * b;
            p[1] = kCy + sa_ * a + ca_ * b;
        }
        return pts;
    }
    // Foot of the walls: the plan offset outwards by eave / tan(wall), rounded at the convex
    // corners (the wall there is a cone), sharp at the reflex corner (20, 20).
    Curve foot_curve() const {
        const double off = kEave / wall_slope();
        const std::size_t n = kPlan.size();
        std::vector<P3> pts;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& prev = kPlan[(i + n - 1) % n];
            const auto& cur = kPlan[i];
            const auto& next = kPlan[(i + 1) % n];
            const double ex = cur[0] - prev[0], ey = cur[1] - prev[1];
            const double fx = next[0] - cur[0], fy = next[1] - cur[1];
            const double lin = std::hypot(ex, ey), lout = std::hypot(fx, fy);
            const double nix = ey / lin, niy = -ex / lin;   // outward normal, incoming edge
            const double nox = fy / lout, noy = -fx / lout; // outward normal, outgoing edge
            if (ex * fy - ey * fx > 0) {                    // convex: arc around the vertex
                const double a0 = std::atan2(niy, nix);
                double a1 = std::atan2(noy, nox);
                if (a1 < a0) {
                    a1 += 2 * kPi;
                }
                append_arc(pts, cur[0], cur[1], off, a0, a1, 0, true);
            } else { // reflex (right angles): the offset edges meet at vertex + off (n_in + n_out)
                pts.push_back({cur[0] + off * (nix + nox), cur[1] + off * (niy + noy), 0});
            }
        }
        return make_curve(kBoundary, true, to_world(densify(pts, true, kCurveStep)), "foot");
    }

    double ca_, sa_, pitch_;
};

// ----------------------------------------------------------------------------------------
// Piston: a piston top of diameter 79.9 mm standing on the plate, crown at 30 mm, 1 mm x 45 deg
// chamfer at the rim, a spherical combustion bowl (diameter 40, depth 9) in the centre and two
// flat-bottomed valve pockets (diameter 14, depth 1.2).
class PistonShape final : public Shape {
public:
    PistonShape() : rs_((sq(kRb) + sq(kDb)) / (2 * kDb)) {}

    double height(double x, double y) const override {
        const double k = wall_slope();
        const double rho = std::sqrt(sq(x - kCx) + sq(y - kCy));
        if (rho >= kR) {
            return std::max(0.0, kHc - kCh - k * (rho - kR));
        }
        if (rho > kR - kCh) {
            return kHc - (rho - (kR - kCh));
        }
        if (rho < kRb) {
            return kHc - kDb + (rs_ - std::sqrt(sq(rs_) - sq(rho)));
        }
        double z = kHc;
        for (const auto& c : kPockets) {
            const double d = std::sqrt(sq(x - kCx - c[0]) + sq(y - kCy - c[1]));
            z = std::min(z, kHc - kDp + k * std::max(0.0, d - kRv));
        }
        return z;
    }
    Rect scan_region() const override { return bbox_of(outline(), kMargin); }
    std::vector<Curve> creases() const override {
        std::vector<Curve> out;
        out.push_back(circle_curve(kCx, kCy, kR - kCh, kHc, kUpper, "crown-edge"));
        out.push_back(circle_curve(kCx, kCy, kR, kHc - kCh, kUpper, "chamfer-edge"));
        out.push_back(circle_curve(kCx, kCy, foot_radius(), 0, kLower, "foot"));
        out.push_back(circle_curve(kCx, kCy, kRb, kHc, kUpper, "bowl-lip"));
        for (std::size_t i = 0; i < kPockets.size(); ++i) {
            const double px = kCx + kPockets[i][0], py = kCy + kPockets[i][1];
            const std::string name = "pocket" + std::to_string(i);
            out.push_back(
                circle_curve(px, py, kRv + kDp / wall_slope(), kHc, kUpper, name + "-rim"));
            out.push_back(circle_curve(px, py, kRv, kHc - kDp, kLower, name + "-floor"));
        }
        return out;
    }
    std::vector<Curve> outline() const override {
        return {circle_curve(kCx, kCy, foot_radius(), 0, kBoundary, "foot")};
    }

private:
    static constexpr double kCx = 50, kCy = 40;
    static constexpr double kR = 79.9 / 2, kCh = 1.0, kHc = 30;
    static constexpr double kRb = 20, kDb = 9;
    static constexpr double kRv = 7, kDp = 1.2;
    static constexpr std::array<std::array<double, 2>, 2> kPockets{{{-14, 25}, {14, 25}}};
    static double foot_radius() { return kR + (kHc - kCh) / wall_slope(); }
    double rs_; // bowl sphere radius
};

// ----------------------------------------------------------------------------------------
// Steps: a block 80 x 40 on the plate whose top profile along x has risers and a slope:
// 6 | riser | 12 | riser | 18 | slope down | 8 | riser down | 4 (heights in mm).
class StepsShape final : public Shape {
public:
    StepsShape() {
        const double k = wall_slope();
        prof_ = {{0, 6},   {16, 6}, {16 + 6 / k, 12}, {32, 12},        {32 + 6 / k, 18},
                 {46, 18}, {62, 8}, {70, 8},          {70 + 4 / k, 4}, {80, 4}};
    }
    double height(double x, double y) const override {
        const double qx = std::clamp(x, kX0, kX1);
        const double qy = std::clamp(y, kY0, kY1);
        const double top = profile(qx - kX0);
        if (qx == x && qy == y) {
            return top;
        }
        return std::max(0.0, top - wall_slope() * std::sqrt(sq(x - qx) + sq(y - qy)));
    }
    Rect scan_region() const override { return bbox_of(outline(), kMargin); }
    std::vector<Curve> creases() const override {
        const double k = wall_slope();
        std::vector<Curve> out;
        for (std::size_t i = 1; i + 1 < prof_.size(); ++i) {
            const auto& a = prof_[i - 1];
            const auto& b = prof_[i];
            const auto& c = prof_[i + 1];
            const double turn = (c[1] - b[1]) / (c[0] - b[0]) - (b[1] - a[1]) / (b[0] - a[0]);
            const double x = kX0 + b[0], z = b[1];
            // Across the top and down both side walls (the wall inherits the profile's kink).
            const std::vector<P3> pts{
                {x, kY0 - z / k, 0}, {x, kY0, z}, {x, kY1, z}, {x, kY1 + z / k, 0}};
            out.push_back(make_curve(turn < 0 ? kUpper : kLower, false,
                                     densify(pts, false, kCurveStep),
                                     "profile-" + std::to_string(i)));
        }
        std::vector<P3> eave;
        for (const auto& p : prof_) {
            eave.push_back({kX0 + p[0], kY0, p[1]});
        }
        for (auto it = prof_.rbegin(); it != prof_.rend(); ++it) {
            eave.push_back({kX0 + (*it)[0], kY1, (*it)[1]});
        }
        out.push_back(make_curve(kUpper, true, densify(eave, true, kCurveStep), "eave"));
        Curve foot = foot_curve();
        foot.kind = kLower;
        out.push_back(std::move(foot));
        return out;
    }
    std::vector<Curve> outline() const override { return {foot_curve()}; }

private:
    static constexpr double kX0 = 10, kX1 = 90, kY0 = 20, kY1 = 60;
    double profile(double u) const {
        for (std::size_t i = 1; i < prof_.size(); ++i) {
            if (u <= prof_[i][0] || i + 1 == prof_.size()) {
                const auto& a = prof_[i - 1];
                const auto& b = prof_[i];
                const double f = (u - a[0]) / (b[0] - a[0]);
                return a[1] + f * (b[1] - a[1]);
            }
        }
        return prof_.back()[1];
    }
    Curve foot_curve() const {
        const double k = wall_slope();
        const double z0 = prof_.front()[1], z1 = prof_.back()[1];
        std::vector<P3> pts;
        for (const auto& p : prof_) { // side y = y0, left to right
            pts.push_back({kX0 + p[0], kY0 - p[1] / k, 0});
        }
        append_arc(pts, kX1, kY0, z1 / k, -kPi / 2, 0, 0, true);
        append_arc(pts, kX1, kY1, z1 / k, 0, kPi / 2, 0, true);
        for (auto it = prof_.rbegin(); it != prof_.rend(); ++it) { // side y = y1
            pts.push_back({kX0 + (*it)[0], kY1 + (*it)[1] / k, 0});
        }
        append_arc(pts, kX0, kY1, z0 / k, kPi / 2, kPi, 0, true);
        append_arc(pts, kX0, kY0, z0 / k, kPi, 1.5 * kPi, 0, true);
        // Arc ends meet the sides' end vertices: drop (near-)duplicates, and the closing one.
        auto same = [](const P3& a, const P3& b) {
            return std::abs(a[0] - b[0]) < 1e-9 && std::abs(a[1] - b[1]) < 1e-9;
        };
        std::vector<P3> clean;
        for (const P3& p : pts) {
            if (clean.empty() || !same(p, clean.back())) {
                clean.push_back(p);
            }
        }
        if (clean.size() > 1 && same(clean.front(), clean.back())) {
            clean.pop_back();
        }
        return make_curve(kBoundary, true, densify(clean, true, kCurveStep), "foot");
    }
    std::vector<std::array<double, 2>> prof_; // (u = x - x0, top z), u ascending
};

// ----------------------------------------------------------------------------------------
// Plane: a tilted plane z = 5 + 0.08 x + 0.05 y over the 100 x 80 region; no plate points.
class PlaneShape final : public Shape {
public:
    double height(double x, double y) const override {
        return std::max(0.0, 5 + 0.08 * x + 0.05 * y);
    }
    Rect scan_region() const override { return Rect{0, 0, 100, 80}; }
    std::vector<Curve> creases() const override { return {}; }
    std::vector<Curve> outline() const override { return {}; }
};

} // namespace

double wall_slope() {
    static const double k = std::tan(kWallAngleDeg * kPi / 180.0);
    return k;
}

std::vector<std::array<double, 3>> densify(const std::vector<std::array<double, 3>>& pts,
                                           bool closed, double max_step) {
    std::vector<P3> out;
    if (pts.empty()) {
        return out;
    }
    const std::size_t n = pts.size();
    const std::size_t edges = closed ? n : n - 1;
    out.reserve(n);
    for (std::size_t i = 0; i < edges; ++i) {
        const P3& a = pts[i];
        const P3& b = pts[(i + 1) % n];
        const double len = std::sqrt(sq(b[0] - a[0]) + sq(b[1] - a[1]) + sq(b[2] - a[2]));
        const auto m = static_cast<int>(std::max(1.0, std::ceil(len / max_step)));
        for (int j = 0; j < m; ++j) {
            const double f = static_cast<double>(j) / m;
            out.push_back(
                {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])});
        }
    }
    if (!closed) {
        out.push_back(pts.back());
    }
    return out;
}

std::shared_ptr<const Shape> make_shape(Object object) {
    switch (object) {
    case Object::Cylinders:
        return std::make_shared<CylindersShape>();
    case Object::TorusCut:
        return std::make_shared<TorusCutShape>();
    case Object::CTorus:
        return std::make_shared<CTorusShape>();
    case Object::Roof:
        return std::make_shared<RoofShape>();
    case Object::Piston:
        return std::make_shared<PistonShape>();
    case Object::Steps:
        return std::make_shared<StepsShape>();
    case Object::Plane:
        return std::make_shared<PlaneShape>();
    }
    return std::make_shared<PlaneShape>();
}

} // namespace scanpath::synth::detail
