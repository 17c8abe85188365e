#include "scanpath/mesh/segment_io.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"

// OpenMesh's property containers trip GCC 12's -Wmaybe-uninitialized when inlined here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// MeshIO must come before the kernel so that the readers register.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>

namespace scanpath::mesh {

namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

bool is_ascii_ply(const std::string& name) {
    std::FILE* f = std::fopen(name.c_str(), "rb");
    if (!f)
        throw InputError(name, 0, std::string("cannot open: ") + std::strerror(errno));
    char buf[512] = {};
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    const std::string head(buf, n);
    if (head.rfind("ply", 0) != 0)
        return false;
    return head.find("\nformat ascii") != std::string::npos ||
           head.find("\rformat ascii") != std::string::npos;
}

MeshData read_openmesh(const std::string& name, std::uint64_t& merged) {
    OMesh om;
    om.request_vertex_status();
    om.request_face_status();
    om.request_edge_status();
    OpenMesh::IO::Options ropt;
    // OpenMesh reports on its own error stream; we report ourselves.
    omerr().disable();
    const bool ok = OpenMesh::IO::read_mesh(om, name, ropt);
    omerr().enable();
    if (!ok)
        throw InputError(name, 0,
                         "cannot read the mesh (OpenMesh: unsupported format or malformed file; "
                         "PLY, OFF, OBJ, STL and OM are supported)");
    MeshData m;
    m.header.kind = "mesh";
    const std::size_t nv = om.n_vertices();
    if (nv >= std::numeric_limits<std::uint32_t>::max())
        throw InputError(name, 0, "too many vertices");
    m.vertices.resize(nv);
    std::vector<std::uint32_t> remap(nv);
    bool any_copy = false;
    for (std::size_t i = 0; i < nv; ++i) {
        const OMesh::VertexHandle vh(static_cast<int>(i));
        const auto& p = om.point(vh);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            throw InputError(name, 0, "vertex " + std::to_string(i) + " is not finite");
        m.vertices[i].x = p[0];
        m.vertices[i].y = p[1];
        m.vertices[i].z = p[2];
        remap[i] = static_cast<std::uint32_t>(i);
        any_copy = any_copy || om.status(vh).fixed_nonmanifold();
    }
    if (any_copy) {
        std::map<std::array<double, 3>, std::uint32_t> first;
        for (std::size_t i = 0; i < nv; ++i)
            if (!om.status(OMesh::VertexHandle(static_cast<int>(i))).fixed_nonmanifold())
                first.emplace(
                    std::array<double, 3>{m.vertices[i].x, m.vertices[i].y, m.vertices[i].z},
                    static_cast<std::uint32_t>(i));
        for (std::size_t i = 0; i < nv; ++i) {
            if (!om.status(OMesh::VertexHandle(static_cast<int>(i))).fixed_nonmanifold())
                continue;
            auto it = first.find({m.vertices[i].x, m.vertices[i].y, m.vertices[i].z});
            if (it != first.end()) {
                remap[i] = it->second;
                ++merged;
            }
        }
    }
    m.faces.reserve(om.n_faces());
    for (const auto fh : om.faces()) {
        std::array<std::uint32_t, 3> t{};
        int k = 0;
        for (const auto vh : om.fv_range(fh)) {
            if (k < 3)
                t[static_cast<std::size_t>(k)] = remap[static_cast<std::size_t>(vh.idx())];
            ++k;
        }
        if (k != 3)
            throw InputError(name, 0, "OpenMesh returned a non-triangle face");
        m.faces.push_back(t);
    }
    if (merged) {
        // Drop the now unused copies, keeping the order of the others.
        std::vector<std::uint32_t> newid(nv, std::numeric_limits<std::uint32_t>::max());
        std::uint32_t c = 0;
        std::vector<PathPoint> kept;
        kept.reserve(nv - merged);
        for (std::size_t i = 0; i < nv; ++i)
            if (remap[i] == i) {
                newid[i] = c++;
                kept.push_back(m.vertices[i]);
            }
        for (auto& t : m.faces)
            for (auto& v : t)
                v = newid[v];
        m.vertices.swap(kept);
    }
    return m;
}

} // namespace

SegmentMeshRead read_segment_mesh(const std::string& name) {
    SegmentMeshRead r;
    if (name.empty() || name == "-" || is_ascii_ply(name)) {
        io::LineReader in(name);
        r.mesh = io::read_ply(in);
        r.reader = "scanpath-ply";
    } else {
        r.mesh = read_openmesh(name, r.merged_vertices);
        r.reader = "openmesh";
    }
    if (r.mesh.faces.empty())
        throw InputError(name == "-" || name.empty() ? "<stdin>" : name, 0,
                         "the mesh has no triangles");
    return r;
}

void write_labelled_ply(io::Output& out, const MeshData& m, const std::vector<std::uint8_t>& part) {
    SCANPATH_ASSERT(part.size() == m.faces.size(), "one label per face");
    StreamHeader h = m.header;
    h.kind = "mesh";
    h.version = 1;
    std::string& b = out.buf();
    b += "ply\nformat ascii 1.0\n";
    b += io::header_lines(h, "comment ");
    b += "comment part: 1 upper (toward +up), 2 lower\n";
    b += "element vertex " + std::to_string(m.vertices.size()) + "\n";
    b += "property double x\nproperty double y\nproperty double z\n";
    b += "property uchar inf\nproperty char feature\nproperty double value\n";
    b += "property uchar steiner\n";
    b += "element face " + std::to_string(m.faces.size()) + "\n";
    b += "property list uchar int vertex_indices\n";
    b += "property uchar part\n";
    b += "element edge " + std::to_string(m.edges.size()) + "\n";
    b += "property int vertex1\nproperty int vertex2\nproperty uchar kind\n";
    b += "end_header\n";
    for (const auto& v : m.vertices) {
        io::append_number(b, v.x);
        b += ' ';
        io::append_number(b, v.y);
        b += ' ';
        io::append_number(b, v.z);
        b += v.inf ? " 1 " : " 0 ";
        io::append_int(b, static_cast<int>(v.feature));
        b += ' ';
        io::append_number(b, v.value);
        b += v.steiner ? " 1\n" : " 0\n";
        out.maybe_flush();
    }
    for (std::size_t i = 0; i < m.faces.size(); ++i) {
        const auto& f = m.faces[i];
        b += "3 ";
        io::append_int(b, f[0]);
        b += ' ';
        io::append_int(b, f[1]);
        b += ' ';
        io::append_int(b, f[2]);
        b += ' ';
        io::append_int(b, part[i]);
        b += '\n';
        out.maybe_flush();
    }
    for (const auto& e : m.edges) {
        io::append_int(b, e.a);
        b += ' ';
        io::append_int(b, e.b);
        b += ' ';
        io::append_int(b, static_cast<int>(e.kind));
        b += '\n';
        out.maybe_flush();
    }
    out.flush();
}

MeshData extract_part(const MeshData& m, const std::vector<std::uint8_t>& part,
                      std::uint8_t which) {
    SCANPATH_ASSERT(part.size() == m.faces.size(), "one label per face");
    constexpr auto kNone = std::numeric_limits<std::uint32_t>::max();
    MeshData r;
    r.header = m.header;
    std::vector<std::uint32_t> id(m.vertices.size(), kNone);
    for (std::size_t i = 0; i < m.faces.size(); ++i)
        if (part[i] == which)
            for (auto v : m.faces[i])
                id[v] = 0;
    std::uint32_t c = 0;
    for (std::size_t v = 0; v < m.vertices.size(); ++v)
        if (id[v] != kNone) {
            id[v] = c++;
            r.vertices.push_back(m.vertices[v]);
        }
    for (std::size_t i = 0; i < m.faces.size(); ++i)
        if (part[i] == which)
            r.faces.push_back({id[m.faces[i][0]], id[m.faces[i][1]], id[m.faces[i][2]]});
    for (const auto& e : m.edges)
        if (id[e.a] != kNone && id[e.b] != kNone)
            r.edges.push_back({id[e.a], id[e.b], e.kind});
    return r;
}

} // namespace scanpath::mesh
