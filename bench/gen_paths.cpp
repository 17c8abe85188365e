// bench-gen-paths: a raster scan as a path stream, for the path-triangulate benchmark.
//
//   bench-gen-paths N [--cross] [--line-factor F] [--noise S] [--offset O] [--seed K]
//
// N points on straight scan lines over a height field (three round bumps with steep walls on
// a plate), spacing h, lines F·h apart (default 2.5; with --cross two rasters of N/2 points,
// the second at 90° to the first over the same square, default F = 7: about N/14 crossings).
// x-y jitter S·h (default 0.05), coordinates rounded to 1e-4 (a digitizer's resolution) and
// offset by O in x and y (UTM-like tests). Deterministic per seed. Writes to stdout.
#include "scanpath/io/format_number.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

namespace {

double unit(std::mt19937_64& r) {
    return static_cast<double>(r() >> 11) * 0x1.0p-53;
}

double height(double x, double y, double S) {
    double z = 0;
    const double cx[3] = {0.3, 0.7, 0.45}, cy[3] = {0.35, 0.4, 0.75}, rr[3] = {0.18, 0.12, 0.15};
    for (int i = 0; i < 3; ++i) {
        const double d = std::hypot(x / S - cx[i], y / S - cy[i]) / rr[i];
        if (d < 1)
            z += 0.1 * S * std::sqrt(1 - d * d) + 0.02 * S;
    }
    return z;
}

double round4(double v) {
    return std::round(v * 1e4) / 1e4;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench-gen-paths N [--cross] [--line-factor F] [--noise S] "
                             "[--offset O] [--seed K]\n");
        return 2;
    }
    const double n = std::atof(argv[1]);
    bool cross = false;
    double factor = -1, noise = 0.05, offset = 0;
    std::uint64_t seed = 1;
    for (int i = 2; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--cross"))
            cross = true;
        else if (!std::strcmp(argv[i], "--line-factor") && i + 1 < argc)
            factor = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--noise") && i + 1 < argc)
            noise = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--offset") && i + 1 < argc)
            offset = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = std::strtoull(argv[++i], nullptr, 10);
    }
    if (factor <= 0)
        factor = cross ? 7.0 : 2.5;
    const double per = cross ? n / 2 : n;
    const double S = 100.0; // mm square
    // per = (S/h) * (S/(factor h)) → h = S / sqrt(per * factor)
    const double h = S / std::sqrt(per * factor);
    const int lines = static_cast<int>(S / (factor * h)) + 1;
    const int ppl = static_cast<int>(S / h) + 1;
    std::mt19937_64 rng(seed);
    std::string b;
    b.reserve(1 << 21);
    b += "# scanpath-paths v1\n# columns: x y z\n# stats: units=mm spacing=";
    scanpath::io::append_number(b, h);
    b += "\n";
    long path = 0;
    for (int pass = 0; pass < (cross ? 2 : 1); ++pass) {
        for (int l = 0; l < lines; ++l) {
            b += "> path=";
            scanpath::io::append_int(b, path++);
            b += '\n';
            for (int i = 0; i < ppl; ++i) {
                double a = i * h + noise * h * (unit(rng) - 0.5);
                double c = l * factor * h + 0.5 * h + noise * h * (unit(rng) - 0.5);
                double x = pass == 0 ? a : c, y = pass == 0 ? c : a;
                const double z = round4(height(x, y, S) + 0.002 * (unit(rng) - 0.5));
                x = round4(x) + offset;
                y = round4(y) + offset;
                scanpath::io::append_number(b, x);
                b += ' ';
                scanpath::io::append_number(b, y);
                b += ' ';
                scanpath::io::append_number(b, z);
                b += '\n';
                if (b.size() > (1 << 20)) {
                    std::fwrite(b.data(), 1, b.size(), stdout);
                    b.clear();
                }
            }
        }
    }
    std::fwrite(b.data(), 1, b.size(), stdout);
    return 0;
}
