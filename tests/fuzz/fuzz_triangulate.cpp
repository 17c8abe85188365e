// fuzz_triangulate: path-triangulate's core (the Delaunay triangulation of the points with
// every path edge forced) on an arbitrary path set decoded from the bytes: crossing,
// duplicate, collinear points and paths, a coordinate scale from 1e-300 to 1e300 and a
// UTM-like offset. Errors must be scanpath's own (InputError for data it refuses); a result
// must be a valid mesh: indices in range, no face with a repeated vertex, no face twice.
#include "scanpath/core/errors.hpp"
#include "scanpath/stages/path_triangulate.hpp"

#include <algorithm>
#include <cstdlib>

#include "fuzz_input.hpp"

namespace {

// Byte 0: scale, byte 1: offset; then per point 3 int16 (x, y, z) and a flag byte (bit 0 a
// new path starts here, bit 1 an ∞-point, bits 2-3 the feature kind).
std::vector<scanpath::Path> decode(scanpath::fuzz::ByteSource& src) {
    // the readers' range: 0 or 1e-100 <= |v| <= 1e100 (io::in_coordinate_range)
    static const double scales[] = {1e-96, 1e-9, 1e-3, 1, 1e3, 1e9, 1e95, 0.125};
    const double scale = scales[src.byte() % 8];
    const double offset = (src.byte() & 1) ? 5e6 : 0.0;
    std::vector<scanpath::Path> paths;
    std::size_t points = 0;
    while (!src.empty() && points < 4096) {
        scanpath::PathPoint p;
        p.x = offset + src.int16() * scale;
        p.y = offset + src.int16() * scale;
        p.z = src.int16() * scale;
        const std::uint8_t flags = src.byte();
        p.inf = flags & 2;
        p.feature = scanpath::fuzz::feature_of(flags);
        if (paths.empty() || (flags & 1))
            paths.emplace_back();
        paths.back().points.push_back(p);
        ++points;
    }
    return paths;
}

// check_mesh, and no face twice.
void check_triangulation(const scanpath::MeshData& m) {
    scanpath::fuzz::check_mesh(m);
    auto faces = m.faces;
    std::sort(faces.begin(), faces.end());
    if (std::adjacent_find(faces.begin(), faces.end()) != faces.end())
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scanpath;
    fuzz::ByteSource src(data, size);
    const auto paths = decode(src);
    StreamHeader h;
    h.kind = "paths";
    h.columns = {"x", "y", "z", "inf", "feature"};
    try {
        check_triangulation(path_triangulate_mesh(paths, h, PathTriangulateOptions{}));
    } catch (const InputError&) {
    }
    return 0;
}
