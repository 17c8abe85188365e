#include "scanpath/stages/mesh_compare.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/points_reader.hpp"
#include "scanpath/mesh/aabb_tree.hpp"
#include "scanpath/mesh/openmesh_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace scanpath {

using mesh::V3;

namespace {

double frac(double x) {
    return x - std::floor(x);
}

} // namespace

mesh::TriangleTree make_tree(const MeshData& m) {
    std::vector<V3> pts;
    pts.reserve(m.vertices.size());
    for (const auto& v : m.vertices)
        pts.push_back(mesh::v3(v));
    std::vector<std::array<std::uint32_t, 3>> faces = m.faces;
    if (faces.empty()) {
        faces.reserve(pts.size());
        for (std::uint32_t i = 0; i < pts.size(); ++i)
            faces.push_back({i, i, i});
    }
    return mesh::TriangleTree(std::move(pts), std::move(faces));
}

namespace {

// Barycentric pattern: centroid, then an R2 (plastic-number) sequence folded into the
// triangle.
std::vector<std::array<double, 2>> face_pattern(int n) {
    std::vector<std::array<double, 2>> bary;
    bary.push_back({1.0 / 3.0, 1.0 / 3.0});
    for (int i = 1; i < n; ++i) {
        double u = frac(0.5 + i * 0.7548776662466927), v = frac(0.5 + i * 0.5698402909980532);
        if (u + v > 1) {
            u = 1 - u;
            v = 1 - v;
        }
        bary.push_back({u, v});
    }
    return bary;
}

} // namespace

AreaBeyond area_beyond(const MeshData& m, const mesh::TriangleTree& tree, double d, int samples) {
    AreaBeyond r;
    if (tree.size() == 0)
        return r;
    const auto bary = face_pattern(std::max(1, samples));
    const double d2 = d * d;
    for (const auto& f : m.faces) {
        const V3 a = mesh::v3(m.vertices[f[0]]), b = mesh::v3(m.vertices[f[1]]),
                 c = mesh::v3(m.vertices[f[2]]);
        const V3 n = cross(b - a, c - a);
        const double area = 0.5 * std::sqrt(dot(n, n));
        std::size_t far = 0;
        for (const auto& w : bary)
            far += tree.nearest(a + w[0] * (b - a) + w[1] * (c - a)).dist2 > d2;
        r.area += area;
        r.beyond += area * static_cast<double>(far) / static_cast<double>(bary.size());
    }
    return r;
}

std::vector<V3> surface_samples(const MeshData& m, int face_samples) {
    std::vector<V3> s;
    if (m.faces.empty()) {
        for (const auto& v : m.vertices)
            s.push_back(mesh::v3(v));
        return s;
    }
    std::vector<unsigned char> used(m.vertices.size(), 0);
    for (const auto& f : m.faces)
        for (auto v : f)
            used[v] = 1;
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        if (used[i])
            s.push_back(mesh::v3(m.vertices[i]));
    if (face_samples <= 0)
        return s;
    const auto bary = face_pattern(face_samples);
    for (const auto& f : m.faces) {
        const V3 a = mesh::v3(m.vertices[f[0]]), b = mesh::v3(m.vertices[f[1]]),
                 c = mesh::v3(m.vertices[f[2]]);
        for (const auto& w : bary)
            s.push_back(a + w[0] * (b - a) + w[1] * (c - a));
    }
    return s;
}

DistanceStats distances_to(const std::vector<V3>& samples, const mesh::TriangleTree& tree,
                           const ProgressFn& progress, const char* phase) {
    DistanceStats r;
    if (tree.size() == 0 || samples.empty())
        return r;
    double sum = 0, sum2 = 0;
    for (const V3& q : samples) {
        if (progress && (r.n & 0xffff) == 0)
            progress(phase, r.n, samples.size());
        const auto hit = tree.nearest(q);
        const double d = std::sqrt(hit.dist2);
        sum += d;
        sum2 += hit.dist2;
        if (d > r.max || r.n == 0) {
            r.max = d;
            r.where = q;
        }
        ++r.n;
    }
    r.mean = sum / static_cast<double>(r.n);
    r.rms = std::sqrt(sum2 / static_cast<double>(r.n));
    return r;
}

VerticalStats vertical_errors(const std::vector<V3>& samples, const mesh::TriangleTree& tree,
                              const ProgressFn& progress) {
    VerticalStats r;
    double sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const V3& q = samples[i];
        if (progress && (i & 0xffff) == 0)
            progress("vertical errors", i, samples.size());
        double best = 0;
        const bool found = tree.vertical_offset(q, best);
        if (!found) {
            ++r.outside;
            continue;
        }
        sum += best;
        sum2 += best * best;
        if (std::fabs(best) > r.max_abs || r.n == 0) {
            r.max_abs = std::fabs(best);
            r.where = q;
        }
        ++r.n;
    }
    if (r.n) {
        r.mean = sum / static_cast<double>(r.n);
        r.rms = std::sqrt(sum2 / static_cast<double>(r.n));
    }
    return r;
}

MeshCompareResult compare_meshes(const MeshData& a, const MeshData& b,
                                 const MeshCompareOptions& opt) {
    MeshCompareResult r;
    report_progress(opt.progress, "indexing B");
    const auto sa = surface_samples(a, opt.face_samples);
    {
        const auto tb = make_tree(b);
        r.a_to_b = distances_to(sa, tb, opt.progress, "distances A to B");
        r.hausdorff = r.a_to_b.max;
        if (!b.faces.empty()) {
            r.vertical = vertical_errors(sa, tb, opt.progress);
            r.have_vertical = true;
        }
        if (opt.beyond > 0) {
            r.have_beyond = true;
            r.beyond = opt.beyond;
            r.a_beyond = area_beyond(a, tb, opt.beyond, opt.area_samples);
        }
    }
    if (opt.beyond > 0 && !b.faces.empty())
        r.b_beyond = area_beyond(b, make_tree(a), opt.beyond, opt.area_samples);
    // B→A makes sense when A has a surface, or both are point sets.
    if (!a.faces.empty() || b.faces.empty()) {
        report_progress(opt.progress, "indexing A");
        r.b_to_a = distances_to(surface_samples(b, opt.face_samples), make_tree(a), opt.progress,
                                "distances B to A");
        r.have_b_to_a = true;
        r.hausdorff = std::max(r.a_to_b.max, r.b_to_a.max);
    }
    return r;
}

double compare_metric(const MeshCompareResult& r, const std::string& name) {
    if (name == "hausdorff")
        return r.hausdorff;
    if (name == "a-to-b")
        return r.a_to_b.max;
    if (name == "b-to-a") {
        if (!r.have_b_to_a)
            throw UsageError("--metric b-to-a: A is a point set, there is no B→A distance");
        return r.b_to_a.max;
    }
    if (name == "rms")
        return r.have_b_to_a ? std::max(r.a_to_b.rms, r.b_to_a.rms) : r.a_to_b.rms;
    if (name == "mean")
        return r.have_b_to_a ? std::max(r.a_to_b.mean, r.b_to_a.mean) : r.a_to_b.mean;
    if (name == "vertical-max" || name == "vertical-rms") {
        if (!r.have_vertical)
            throw UsageError("--metric " + name + ": B has no faces, no vertical error");
        return name == "vertical-max" ? r.vertical.max_abs : r.vertical.rms;
    }
    throw UsageError("--metric: unknown '" + name +
                     "' (hausdorff, a-to-b, b-to-a, rms, mean, vertical-max, vertical-rms)");
}

MeshData read_geometry(const std::string& path) {
    if (path.empty() || path == "-" || !mesh::mesh_format_from_name(path).empty())
        return mesh::read_mesh_any(path);
    // Sniff: PLY magic → mesh; "# scanpath-paths" → path stream; else x y z points.
    char head[64] = {0};
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        const std::size_t n = std::fread(head, 1, sizeof head - 1, f);
        head[n] = 0;
        std::fclose(f);
    } else {
        throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    }
    if (std::strncmp(head, "ply", 3) == 0 || std::strncmp(head, "OFF", 3) == 0)
        return mesh::read_mesh_any(path);
    MeshData m;
    m.header.kind = "points";
    io::LineReader in(path);
    if (std::strncmp(head, "# scanpath-paths", 16) == 0) {
        io::PathReader pr(in);
        m.header = pr.header();
        Path p;
        while (pr.next(p))
            for (const auto& q : p.points)
                m.vertices.push_back(q);
        return m;
    }
    const auto pts = io::read_points(in, io::PointsReadOptions{});
    for (const auto& q : pts.points) {
        PathPoint p;
        p.x = q[0];
        p.y = q[1];
        p.z = q[2];
        m.vertices.push_back(p);
    }
    return m;
}

namespace {

std::string num(double v) {
    return io::format_number(v);
}
std::string at(const V3& p) {
    return num(p.x) + " " + num(p.y) + " " + num(p.z);
}

std::string dist_line(const DistanceStats& d) {
    return "n " + std::to_string(d.n) + ", mean " + num(d.mean) + ", rms " + num(d.rms) + ", max " +
           num(d.max) + (d.n ? " at " + at(d.where) : "");
}

io::Json dist_json(const DistanceStats& d) {
    io::Json j = io::Json::object();
    j["n"] = d.n;
    j["mean"] = d.mean;
    j["rms"] = d.rms;
    j["max"] = d.max;
    if (d.n)
        j["max_at"] = io::Json(
            io::Json::Array{io::Json(d.where.x), io::Json(d.where.y), io::Json(d.where.z)});
    return j;
}

} // namespace

std::string mesh_compare_text(const MeshCompareResult& r) {
    std::string s;
    s += "a_to_b: " + dist_line(r.a_to_b) + "\n";
    if (r.have_b_to_a)
        s += "b_to_a: " + dist_line(r.b_to_a) + "\n";
    s += "hausdorff: " + num(r.hausdorff) +
         (r.have_b_to_a ? " (symmetric)" : " (one-sided, A to B)") + "\n";
    if (r.have_vertical) {
        const auto& v = r.vertical;
        s += "vertical: n " + std::to_string(v.n) + ", outside " + std::to_string(v.outside) +
             ", mean " + num(v.mean) + ", rms " + num(v.rms) + ", max " + num(v.max_abs) +
             (v.n ? " at " + at(v.where) : "") + "\n";
    }
    if (r.have_beyond) {
        s += "a_beyond: area " + num(r.a_beyond.area) + ", farther than " + num(r.beyond) +
             " from B " + num(r.a_beyond.beyond) + " (fraction " + num(r.a_beyond.fraction()) +
             ")\n";
        s += "b_beyond: area " + num(r.b_beyond.area) + ", farther than " + num(r.beyond) +
             " from A " + num(r.b_beyond.beyond) + " (fraction " + num(r.b_beyond.fraction()) +
             ")\n";
    }
    return s;
}

io::Json mesh_compare_json(const MeshCompareResult& r) {
    io::Json j = io::Json::object();
    j["a_to_b"] = dist_json(r.a_to_b);
    if (r.have_b_to_a)
        j["b_to_a"] = dist_json(r.b_to_a);
    j["hausdorff"] = r.hausdorff;
    j["hausdorff_symmetric"] = r.have_b_to_a;
    if (r.have_vertical) {
        auto& v = j["vertical"];
        v["n"] = r.vertical.n;
        v["outside"] = r.vertical.outside;
        v["mean"] = r.vertical.mean;
        v["rms"] = r.vertical.rms;
        v["max"] = r.vertical.max_abs;
    }
    if (r.have_beyond) {
        auto& o = j["beyond"];
        o["distance"] = r.beyond;
        o["a_area"] = r.a_beyond.area;
        o["a_beyond"] = r.a_beyond.beyond;
        o["a_fraction"] = r.a_beyond.fraction();
        o["b_area"] = r.b_beyond.area;
        o["b_beyond"] = r.b_beyond.beyond;
        o["b_fraction"] = r.b_beyond.fraction();
    }
    return j;
}

} // namespace scanpath
