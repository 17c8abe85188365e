#include "support/two_part_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace scanpath::testing {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

double unit01(std::mt19937_64& rng) { // own mapping to [0,1)
    return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

double fade(const TwoPartSpec& s, double theta) {
    if (!(s.closed_to > s.closed_from))
        return 1;
    double th = std::fmod(theta - s.closed_from, kTwoPi);
    if (th < 0)
        th += kTwoPi;
    const double span = s.closed_to - s.closed_from;
    if (th >= span)
        return 1;
    const double m = span / 4;
    if (th < m)
        return 0.5 * (1 + std::cos(M_PI * th / m));
    if (th > span - m)
        return 0.5 * (1 + std::cos(M_PI * (span - th) / m));
    return 0;
}

double wave(const TwoPartSpec& s, double theta) {
    return s.amplitude * std::sin(s.lobes * theta);
}

double wall_radius(const TwoPartSpec& s, double theta, double z) {
    const double t = z - wave(s, theta);
    const double f = fade(s, theta);
    const auto g = [](double x) { return std::exp(-x * x); };
    return s.radius - s.depth * f * g(t / s.width) +
           s.crown * f *
               (g((t - s.crown_offset) / s.crown_width) + g((t + s.crown_offset) / s.crown_width));
}

P3 wall_point(const TwoPartSpec& s, double theta, double z) {
    const double r = wall_radius(s, theta, z);
    return {r * std::cos(theta), r * std::sin(theta), z};
}

PathPoint pp(const P3& p) {
    PathPoint q;
    q.x = p[0];
    q.y = p[1];
    q.z = p[2];
    return q;
}

} // namespace

P3 interface_point(const TwoPartSpec& s, double theta) {
    return wall_point(s, theta, wave(s, theta));
}

TwoPartMesh make_two_part_mesh(const TwoPartSpec& s) {
    TwoPartMesh out;
    out.spec = s;
    MeshData& m = out.mesh;
    m.header.kind = "mesh";
    std::mt19937_64 rng(s.seed);
    const int nt = s.n_theta, nz = s.n_z;
    const double dth = kTwoPi / nt, dz = s.height / nz;
    out.wall_cell = 0.5 * (dth * s.radius + dz);
    std::vector<double> th(static_cast<std::size_t>(nt) * (nz + 1)), zz(th.size());
    auto vid = [&](int i, int j) {
        return static_cast<std::uint32_t>(j * nt + ((i % nt) + nt) % nt);
    };
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i < nt; ++i) {
            const double a = (unit01(rng) * 2 - 1) * s.jitter;
            const double b = (unit01(rng) * 2 - 1) * s.jitter;
            double theta = (i + a) * dth;
            double z = -s.height / 2 + (j + ((j == 0 || j == nz) ? 0.0 : b)) * dz;
            th[vid(i, j)] = theta;
            zz[vid(i, j)] = z;
            m.vertices.push_back(pp(wall_point(s, theta, z)));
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
    if (s.caps) {
        for (int top = 0; top < 2; ++top) {
            const double z = top ? s.height / 2 : -s.height / 2;
            const int row = top ? nz : 0;
            const int rings =
                std::max(1, static_cast<int>(std::lround(s.radius / (dth * s.radius))));
            std::vector<std::uint32_t> outer;
            std::vector<double> oang;
            for (int i = 0; i < nt; ++i) {
                outer.push_back(vid(i, row));
                oang.push_back(th[vid(i, row)]);
            }
            auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                if (top)
                    m.faces.push_back({a, b, c});
                else
                    m.faces.push_back({a, c, b});
                out.truth.push_back(top ? 1 : 2);
            };
            for (int q = 1; q <= rings; ++q) {
                std::vector<std::uint32_t> inner;
                std::vector<double> iang;
                if (q == rings) {
                    inner.push_back(static_cast<std::uint32_t>(m.vertices.size()));
                    m.vertices.push_back(pp({0, 0, z}));
                    out.vertex_t.push_back(std::nan(""));
                    const std::size_t n = outer.size();
                    for (std::size_t k = 0; k < n; ++k)
                        add(outer[k], outer[(k + 1) % n], inner[0]);
                    break;
                }
                const double rf = static_cast<double>(rings - q) / rings;
                const int n = std::max(3, static_cast<int>(std::lround(nt * rf)));
                const double a0 = oang[0] + 0.5 * kTwoPi / n * (q % 2 ? 0.5 : 0.25);
                for (int k = 0; k < n; ++k) {
                    const double a = a0 + kTwoPi * k / n;
                    inner.push_back(static_cast<std::uint32_t>(m.vertices.size()));
                    iang.push_back(a);
                    m.vertices.push_back(
                        pp({s.radius * rf * std::cos(a), s.radius * rf * std::sin(a), z}));
                    out.vertex_t.push_back(std::nan(""));
                }
                const std::size_t na = outer.size(), nb = inner.size();
                std::size_t ia = 0, ib = 0;
                auto angA = [&](std::size_t k) { return k < na ? oang[k] : oang[k - na] + kTwoPi; };
                auto angB = [&](std::size_t k) { return k < nb ? iang[k] : iang[k - nb] + kTwoPi; };
                while (ia < na || ib < nb) {
                    const bool advance_a = ib == nb || (ia < na && angA(ia + 1) <= angB(ib + 1));
                    if (advance_a) {
                        add(outer[ia % na], outer[(ia + 1) % na], inner[ib % nb]);
                        ++ia;
                    } else {
                        add(outer[ia % na], inner[(ib + 1) % nb], inner[ib % nb]);
                        ++ib;
                    }
                }
                outer.swap(inner);
                oang.swap(iang);
            }
        }
    }
    const int samples = nt * 20;
    for (int k = 0; k <= samples; ++k)
        out.interface.push_back(interface_point(s, kTwoPi * (k % samples) / samples));
    return out;
}

double mean_edge_length(const MeshData& mesh) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
    for (const auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            auto a = f[static_cast<std::size_t>(k)], b = f[static_cast<std::size_t>((k + 1) % 3)];
            e.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    double sum = 0;
    for (const auto& [a, b] : e) {
        const auto& p = mesh.vertices[a];
        const auto& q = mesh.vertices[b];
        sum += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) +
                         (p.z - q.z) * (p.z - q.z));
    }
    return e.empty() ? 0 : sum / static_cast<double>(e.size());
}

namespace {
double seg_dist(const P3& p, const P3& a, const P3& b) {
    const P3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ap{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    double t = l2 > 0 ? (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const P3 d{ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}
} // namespace

double mean_distance_to(const std::vector<P3>& path, const std::vector<P3>& curve, double step) {
    std::vector<P3> samples;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const auto& a = path[i];
        const auto& b = path[i + 1];
        const double l = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                   (b[2] - a[2]) * (b[2] - a[2]));
        const int n = std::max(1, static_cast<int>(std::ceil(l / step)));
        for (int k = 0; k < n; ++k) {
            const double t = (k + 0.5) / n;
            samples.push_back(
                {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t});
        }
    }
    if (samples.empty())
        return 0;
    double sum = 0;
    for (const auto& p : samples) {
        double best = 1e300;
        for (std::size_t i = 0; i + 1 < curve.size(); ++i)
            best = std::min(best, seg_dist(p, curve[i], curve[i + 1]));
        sum += best;
    }
    return sum / static_cast<double>(samples.size());
}

double agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    if (a.size() != b.size() || a.empty())
        return 0;
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        same += a[i] == b[i];
    return static_cast<double>(same) / static_cast<double>(a.size());
}

std::size_t append_mesh(MeshData& a, const MeshData& b, const P3& offset) {
    const auto base = static_cast<std::uint32_t>(a.vertices.size());
    for (auto v : b.vertices) {
        v.x += offset[0];
        v.y += offset[1];
        v.z += offset[2];
        a.vertices.push_back(v);
    }
    const std::size_t first = a.faces.size();
    for (const auto& f : b.faces)
        a.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
    return first;
}

TwoPartSpec spec_for_faces(std::size_t faces, TwoPartSpec s) {
    // Wall 2·nt·nz faces with nz ≈ nt·H/(2πR); caps ≈ 2·nt·rings with rings ≈ nt/(2π)
    // (concentric rings, counts shrinking linearly): total ≈ nt²·(H/(πR) + 2/(2π)·... ) —
    // solve numerically on the real generator's count formula.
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

} // namespace scanpath::testing
