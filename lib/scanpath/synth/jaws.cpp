#include "scanpath/synth/jaws.hpp"

#include "scanpath/synth/rng.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace scanpath::synth {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kPi = kTwoPi / 2;

// 1 outside [from, from + span), fading smoothly (cosine, over a quarter of the span at each
// end) to 0 inside; θ taken modulo 2π.
double window_fade(double theta, double from, double span) {
    double th = std::fmod(theta - from, kTwoPi);
    if (th < 0)
        th += kTwoPi;
    if (th >= span)
        return 1;
    const double m = span / 4;
    if (th < m)
        return 0.5 * (1 + std::cos(kPi * th / m));
    if (th > span - m)
        return 0.5 * (1 + std::cos(kPi * (span - th) / m));
    return 0;
}

// f(θ): how open the crevice is (1 open, 0 closed).
double crevice_factor(const JawsSpec& s, double theta) {
    double f = 1;
    if (s.closed_to > s.closed_from)
        f = window_fade(theta, s.closed_from, s.closed_to - s.closed_from);
    for (int z = 0; z < s.contact_zones; ++z) {
        const double from = s.contact_start + kTwoPi * z / s.contact_zones;
        const double g = window_fade(theta, from, s.contact_span);
        f *= s.contact_level + (1 - s.contact_level) * g;
    }
    return f;
}

double wave(const JawsSpec& s, double theta) {
    const double x = s.lobes * theta;
    if (s.wave == JawWave::Cusp)
        return s.amplitude * (2 / kPi) * std::asin(std::sin(x));
    return s.amplitude * std::sin(x);
}

// Teeth: the radius factor m(θ, z) (jaws.hpp); 1 without teeth.
double teeth_factor(const JawsSpec& s, double theta, double z) {
    if (s.teeth <= 0)
        return 1;
    const double half = s.height / 2;
    const double ramp =
        std::clamp((std::fabs(z) - s.crown_height) / (half - s.crown_height), 0.0, 1.0);
    const double taper = 1 - (1 - s.apex_ratio) * ramp;
    const double n = std::sin(0.5 * s.teeth * theta);
    return taper * (1 - s.neck * n * n * (0.5 + 0.5 * ramp));
}

double wall_radius(const JawsSpec& s, double theta, double z) {
    const double t = z - wave(s, theta);
    const double f = crevice_factor(s, theta);
    const auto g = [](double x) { return std::exp(-x * x); };
    const double r =
        s.radius - s.depth * f * g(t / s.width) +
        s.crown * f *
            (g((t - s.crown_offset) / s.crown_width) + g((t + s.crown_offset) / s.crown_width));
    return s.teeth > 0 ? r * teeth_factor(s, theta, z) : r;
}

P3 wall_point(const JawsSpec& s, double theta, double z) {
    const double r = wall_radius(s, theta, z);
    return {r * std::cos(theta), r * std::sin(theta), z};
}

PathPoint path_point(const P3& p) {
    PathPoint q;
    q.x = p[0];
    q.y = p[1];
    q.z = p[2];
    return q;
}

// The wall: jittered (θ, z) grid, two triangles per cell, truth by the centroid's t.
// Fills theta/z per vertex (the caps need the border rows' angles).
void build_wall(JawsMesh& out, std::vector<double>& th, std::vector<double>& zz) {
    const JawsSpec& s = out.spec;
    MeshData& m = out.mesh;
    Rng rng(s.seed);
    const int nt = s.n_theta, nz = s.n_z;
    const double dth = kTwoPi / nt, dz = s.height / nz;
    out.wall_cell = 0.5 * (dth * s.radius + dz);
    th.assign(static_cast<std::size_t>(nt) * (nz + 1), 0);
    zz.assign(th.size(), 0);
    auto vid = [&](int i, int j) {
        return static_cast<std::uint32_t>(j * nt + ((i % nt) + nt) % nt);
    };
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i < nt; ++i) {
            const double a = (rng.uniform01() * 2 - 1) * s.jitter;
            const double b = (rng.uniform01() * 2 - 1) * s.jitter;
            const double theta = (i + a) * dth;
            const double z = -s.height / 2 + (j + ((j == 0 || j == nz) ? 0.0 : b)) * dz;
            th[vid(i, j)] = theta;
            zz[vid(i, j)] = z;
            m.vertices.push_back(path_point(wall_point(s, theta, z)));
            out.vertex_t.push_back(z - wave(s, theta));
        }
    auto theta_of = [&](int i, int j) { // unwrapped
        return th[vid(i, j)] + (i >= nt ? kTwoPi : 0.0);
    };
    auto add_wall = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
        m.faces.push_back({vid(i0, j0), vid(i1, j1), vid(i2, j2)});
        const double tc = (theta_of(i0, j0) + theta_of(i1, j1) + theta_of(i2, j2)) / 3;
        const double zc = (zz[vid(i0, j0)] + zz[vid(i1, j1)] + zz[vid(i2, j2)]) / 3;
        out.truth.push_back(zc - wave(s, tc) > 0 ? 1 : 2);
    };
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nt; ++i) {
            add_wall(i, j, i + 1, j, i + 1, j + 1);
            add_wall(i, j, i + 1, j + 1, i, j + 1);
        }
}

// Triangles between two rings of vertices ordered by angle (angles ascending, within 2π).
template <class AddFace>
void stitch_rings(const std::vector<std::uint32_t>& outer, const std::vector<double>& oang,
                  const std::vector<std::uint32_t>& inner, const std::vector<double>& iang,
                  AddFace add) {
    const std::size_t na = outer.size(), nb = inner.size();
    std::size_t ia = 0, ib = 0;
    auto ang_a = [&](std::size_t k) { return k < na ? oang[k] : oang[k - na] + kTwoPi; };
    auto ang_b = [&](std::size_t k) { return k < nb ? iang[k] : iang[k - nb] + kTwoPi; };
    while (ia < na || ib < nb) {
        const bool advance_a = ib == nb || (ia < na && ang_a(ia + 1) <= ang_b(ib + 1));
        if (advance_a) {
            add(outer[ia % na], outer[(ia + 1) % na], inner[ib % nb]);
            ++ia;
        } else {
            add(outer[ia % na], inner[(ib + 1) % nb], inner[ib % nb]);
            ++ib;
        }
    }
}

// One flat cap (top or bottom) in concentric rings of decreasing count, closed by a centre.
void build_cap(JawsMesh& out, const std::vector<double>& th, bool top) {
    const JawsSpec& s = out.spec;
    MeshData& m = out.mesh;
    const int nt = s.n_theta;
    const double dth = kTwoPi / nt;
    const double z = top ? s.height / 2 : -s.height / 2;
    const int row = top ? s.n_z : 0;
    const int rings = std::max(1, static_cast<int>(std::lround(s.radius / (dth * s.radius))));
    std::vector<std::uint32_t> outer;
    std::vector<double> oang;
    for (int i = 0; i < nt; ++i) {
        const auto v = static_cast<std::uint32_t>(row * nt + i);
        outer.push_back(v);
        oang.push_back(th[v]);
    }
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (top)
            m.faces.push_back({a, b, c});
        else
            m.faces.push_back({a, c, b});
        out.truth.push_back(top ? 1 : 2);
    };
    auto new_vertex = [&](const P3& p) {
        m.vertices.push_back(path_point(p));
        out.vertex_t.push_back(std::nan(""));
        return static_cast<std::uint32_t>(m.vertices.size() - 1);
    };
    for (int q = 1; q < rings; ++q) {
        std::vector<std::uint32_t> inner;
        std::vector<double> iang;
        const double rf = static_cast<double>(rings - q) / rings;
        const int n = std::max(3, static_cast<int>(std::lround(nt * rf)));
        const double a0 = oang[0] + 0.5 * kTwoPi / n * (q % 2 ? 0.5 : 0.25);
        for (int k = 0; k < n; ++k) {
            const double a = a0 + kTwoPi * k / n;
            iang.push_back(a);
            const double rc = s.teeth > 0 ? wall_radius(s, a, z) * rf : s.radius * rf;
            inner.push_back(new_vertex({rc * std::cos(a), rc * std::sin(a), z}));
        }
        stitch_rings(outer, oang, inner, iang, add);
        outer.swap(inner);
        oang.swap(iang);
    }
    const std::uint32_t centre = new_vertex({0, 0, z});
    for (std::size_t k = 0; k < outer.size(); ++k)
        add(outer[k], outer[(k + 1) % outer.size()], centre);
}

} // namespace

P3 jaws_interface_point(const JawsSpec& s, double theta) {
    return wall_point(s, theta, wave(s, theta));
}

JawsMesh make_jaws(const JawsSpec& s) {
    JawsMesh out;
    out.spec = s;
    out.mesh.header.kind = "mesh";
    std::vector<double> th, zz;
    build_wall(out, th, zz);
    if (s.caps) {
        build_cap(out, th, false);
        build_cap(out, th, true);
    }
    const int samples = s.n_theta * 20;
    for (int k = 0; k <= samples; ++k)
        out.interface.push_back(jaws_interface_point(s, kTwoPi * (k % samples) / samples));
    return out;
}

JawsSpec jaws_spec_for_faces(std::size_t faces, JawsSpec s) {
    // Wall 2·nt·nz faces with nz ≈ nt·H/(2πR); caps: the ring counts of build_cap.
    auto count = [&](int nt) {
        const int nz =
            std::max(2, static_cast<int>(std::lround(nt * s.height / (kTwoPi * s.radius))));
        double caps = 0;
        if (s.caps) {
            const int rings = std::max(1, static_cast<int>(std::lround(nt / kTwoPi)));
            double prev = nt;
            for (int q = 1; q < rings; ++q) {
                const double n =
                    std::max(3.0, std::round(nt * static_cast<double>(rings - q) / rings));
                caps += prev + n;
                prev = n;
            }
            caps += prev;
            caps *= 2;
        }
        return std::make_pair(2.0 * nt * nz + caps, nz);
    };
    int nt = 16;
    while (count(nt).first < static_cast<double>(faces))
        nt = static_cast<int>(nt * 1.05) + 1;
    s.n_theta = nt;
    s.n_z = count(nt).second;
    return s;
}

JawsSpec interlocking_jaws_spec(std::size_t faces, std::uint64_t seed) {
    JawsSpec s;
    s.radius = 20;
    s.height = 16;
    s.amplitude = 2;
    s.lobes = 20;
    s.wave = JawWave::Cusp;
    s.depth = 1.0;
    s.width = 0.6;
    s.crown = 0.5;
    s.crown_offset = 1.4;
    s.crown_width = 0.6;
    s.contact_zones = 3;
    s.contact_span = 0.7;
    s.contact_level = 0.15;
    s.seed = seed;
    return jaws_spec_for_faces(faces, s);
}

JawsSpec fused_teeth_spec(std::size_t faces, std::uint64_t seed) {
    JawsSpec s;
    s.radius = 25;
    s.height = 24;
    s.amplitude = 0.8;
    s.lobes = 16;
    s.wave = JawWave::Sine;
    s.depth = 3;
    s.width = 0.35;
    s.crown = 0.3;
    s.crown_offset = 1.2;
    s.crown_width = 0.5;
    s.contact_zones = 3;
    s.contact_span = 0.35;
    s.contact_start = 0.4;
    s.contact_level = 0.1;
    s.teeth = 16;
    s.seed = seed;
    return jaws_spec_for_faces(faces, s);
}

std::vector<P3> jaws_control_points(const JawsSpec& spec, int n, double start, double span) {
    std::vector<P3> out;
    const bool all_round = span >= kTwoPi - 1e-12;
    for (int i = 0; i < n; ++i) {
        const double step = all_round ? span / n : span / std::max(1, n - 1);
        out.push_back(jaws_interface_point(spec, start + step * i));
    }
    return out;
}

} // namespace scanpath::synth
