// tri_gen.hpp: small seeded scan generators for the triangulation tests (no dependency on
// the synth library): rasters (optionally a second raster crossing the first), grids with
// many co-circular points, duplicates, collinear runs, slivers.
#pragma once

#include "scanpath/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace scanpath::testgen {

inline double unit(std::mt19937_64& r) {
    return static_cast<double>(r() >> 11) * 0x1.0p-53;
}

inline double height(double x, double y) {
    // a bump and a ridge: smooth with a crease, deterministic
    const double bump = 3.0 * std::exp(-((x - 5) * (x - 5) + (y - 5) * (y - 5)) / 8.0);
    const double ridge = 1.5 - std::fabs(x - y) * 0.3;
    return bump + (ridge > 0 ? ridge : 0.0);
}

// Three upright cylinders (radius 1.2–2, height 1–2) with steep walls on a plate at z = 0.
inline double cylinders(double x, double y) {
    const double cx[3] = {3, 7, 5}, cy[3] = {3, 4, 7.5}, r[3] = {2, 1.5, 1.2}, h[3] = {2, 1.5, 1};
    double z = 0;
    for (int i = 0; i < 3; ++i) {
        const double d = std::hypot(x - cx[i], y - cy[i]);
        const double wall = (r[i] + 0.1 - d) / 0.1; // 10 % wide steep wall
        z = std::max(z, h[i] * std::clamp(wall, 0.0, 1.0));
    }
    return z;
}

struct RasterSpec {
    int lines = 20;
    int points_per_line = 40;
    double length = 10;    // line length
    double angle = 0.3;    // radians, line direction
    double noise = 0.0;    // x-y jitter (fraction of spacing)
    bool cross = false;    // add a second raster at angle + 90°
    double ox = 0, oy = 0; // offset (UTM-like tests)
    std::uint64_t seed = 1;
    double inf_below = -1e300; // points with height below are ∞-points
    double (*surface)(double, double) = height;
};

inline std::vector<Path> raster(const RasterSpec& s) {
    std::mt19937_64 rng(s.seed);
    std::vector<Path> out;
    const double h = s.length / (s.points_per_line - 1);
    const double ls = s.length / (s.lines - 1);
    for (int pass = 0; pass < (s.cross ? 2 : 1); ++pass) {
        // pass 1 runs along v over the same square as pass 0
        double ux = std::cos(s.angle), uy = std::sin(s.angle);
        double vx = -uy, vy = ux;
        if (pass == 1) {
            std::swap(ux, vx);
            std::swap(uy, vy);
        }
        for (int l = 0; l < s.lines; ++l) {
            Path p;
            p.attrs.emplace_back("path", std::to_string(out.size()));
            for (int i = 0; i < s.points_per_line; ++i) {
                const double a = i * h + s.noise * h * (unit(rng) - 0.5);
                const double b = l * ls + s.noise * h * (unit(rng) - 0.5);
                PathPoint q;
                q.x = a * ux + b * vx;
                q.y = a * uy + b * vy;
                q.z = s.surface(q.x, q.y);
                q.inf = q.z < s.inf_below;
                q.x += s.ox;
                q.y += s.oy;
                p.points.push_back(q);
            }
            out.push_back(std::move(p));
        }
    }
    return out;
}

// Integer grid, rows as paths (every 4 neighbours co-circular).
inline std::vector<Path> grid(int nx, int ny, bool columns_too) {
    std::vector<Path> out;
    for (int j = 0; j < ny; ++j) {
        Path p;
        for (int i = 0; i < nx; ++i) {
            PathPoint q;
            q.x = i;
            q.y = j;
            q.z = (i * j) % 3;
            p.points.push_back(q);
        }
        out.push_back(std::move(p));
    }
    if (columns_too) {
        for (int i = 0; i < nx; i += 3) {
            Path p;
            for (int j = 0; j < ny; ++j) {
                PathPoint q;
                q.x = i;
                q.y = j;
                q.z = 0.5;
                p.points.push_back(q);
            }
            out.push_back(std::move(p));
        }
    }
    return out;
}

// Random points as short random-walk paths.
inline std::vector<Path> random_walks(int paths, int len, std::uint64_t seed, double step = 0.3) {
    std::mt19937_64 rng(seed);
    std::vector<Path> out;
    for (int k = 0; k < paths; ++k) {
        Path p;
        double x = 10 * unit(rng), y = 10 * unit(rng);
        for (int i = 0; i < len; ++i) {
            PathPoint q;
            q.x = x;
            q.y = y;
            q.z = height(x, y);
            p.points.push_back(q);
            const double a = 2 * M_PI * unit(rng);
            x += step * std::cos(a);
            y += step * std::sin(a);
        }
        out.push_back(std::move(p));
    }
    return out;
}

} // namespace scanpath::testgen
