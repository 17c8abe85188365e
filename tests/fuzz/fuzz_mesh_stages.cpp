// fuzz_mesh_stages: feature-graph and trim-boundary on an arbitrary valid triangulation —
// the path triangulation of a point set decoded from the bytes (as fuzz_triangulate, with
// feature kinds and ∞ flags), then the two whole-mesh stages on one thread. Errors must be
// scanpath's own; each result must be a valid mesh.
#include "scanpath/core/errors.hpp"
#include "scanpath/stages/feature_graph.hpp"
#include "scanpath/stages/path_triangulate.hpp"
#include "scanpath/stages/trim_boundary.hpp"

#include <cstdlib>

#include "fuzz_input.hpp"

namespace {

// Byte 0: path spacing exponent; then per point 2 int8 offsets from a grid walk (small
// steps keep the points near each other, as scan paths are), an int8 z and a flag byte
// (bit 0 new path, bit 1 ∞, bits 2-3 feature kind).
std::vector<scanpath::Path> decode(scanpath::fuzz::ByteSource& src) {
    const double unit = 1.0 / (1 + (src.byte() & 7));
    std::vector<scanpath::Path> paths;
    double x = 0, y = 0;
    std::size_t points = 0;
    while (!src.empty() && points < 2048) {
        const std::uint8_t flags = src.byte();
        if (paths.empty() || (flags & 1)) {
            paths.emplace_back();
            x = 0;
            y += unit;
        }
        scanpath::PathPoint p;
        x += static_cast<std::int8_t>(src.byte()) * unit / 32;
        p.x = x;
        p.y = y + static_cast<std::int8_t>(src.byte()) * unit / 256;
        p.z = static_cast<std::int8_t>(src.byte()) * unit / 16;
        p.inf = flags & 2;
        p.feature = scanpath::fuzz::feature_of(flags);
        p.value = p.feature == scanpath::FeatureKind::None ? 0 : 0.5;
        paths.back().points.push_back(p);
        ++points;
    }
    return paths;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scanpath;
    fuzz::ByteSource src(data, size);
    const auto paths = decode(src);
    StreamHeader h;
    h.kind = "paths";
    h.columns = {"x", "y", "z", "inf", "feature", "value"};
    h.set_stat("phi", 0.1);
    try {
        MeshData tri = path_triangulate_mesh(paths, h, PathTriangulateOptions{});
        io::Json report;
        FeatureGraphStageOptions fo;
        fo.threads = 1;
        MeshData feat = run_feature_graph(tri, fo, report);
        fuzz::check_mesh(feat);
        io::Json report2;
        fuzz::check_mesh(run_trim_boundary(feat, TrimOptions{}, report2).mesh);
    } catch (const InputError&) {
    }
    return 0;
}
