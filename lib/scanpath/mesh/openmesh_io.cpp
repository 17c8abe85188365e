#include "scanpath/mesh/openmesh_io.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/ply.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/exporter/ExporterT.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace scanpath::mesh {

namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// Records the reader's raw face index lists before OpenMesh's manifold repair.
class RecordingImporter : public OpenMesh::IO::ImporterT<OmMesh> {
public:
    using Base = OpenMesh::IO::ImporterT<OmMesh>;
    explicit RecordingImporter(OmMesh& m) : Base(m) {}
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
        auto vh = Base::add_vertex(p);
        n_read = std::max(n_read, static_cast<std::size_t>(vh.idx()) + 1);
        return vh;
    }
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
        auto vh = Base::add_vertex(p);
        n_read = std::max(n_read, static_cast<std::size_t>(vh.idx()) + 1);
        return vh;
    }
    OpenMesh::VertexHandle add_vertex() override {
        auto vh = Base::add_vertex();
        n_read = std::max(n_read, static_cast<std::size_t>(vh.idx()) + 1);
        return vh;
    }
    OpenMesh::FaceHandle add_face(const VHandles& idx) override {
        std::vector<long long> f;
        f.reserve(idx.size());
        for (auto vh : idx)
            f.push_back(vh.idx());
        faces.push_back(std::move(f));
        return Base::add_face(idx);
    }
    std::vector<std::vector<long long>> faces;
    std::size_t n_read = 0;
};

// Silences OpenMesh's own console messages while in scope.
struct QuietOpenMesh {
    QuietOpenMesh() {
        omerr().disable();
        omlog().disable();
        omout().disable();
    }
    ~QuietOpenMesh() {
        omerr().enable();
        omlog().enable();
        omout().enable();
    }
};

std::string lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool is_ascii_ply(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    char buf[512];
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    buf[n] = 0;
    if (n < 4 || std::strncmp(buf, "ply", 3) != 0)
        return false;
    return std::strstr(buf, "format ascii") != nullptr;
}

} // namespace

std::string mesh_format_from_name(const std::string& path) {
    const auto dot = path.rfind('.');
    if (dot == std::string::npos)
        return "";
    const std::string ext = lower(path.substr(dot + 1));
    if (ext == "ply" || ext == "off" || ext == "obj" || ext == "stl")
        return ext;
    return "";
}

MeshData read_mesh_any(const std::string& path) {
    if (path.empty() || path == "-") {
        io::LineReader in("-");
        return io::read_ply(in);
    }
    if (is_ascii_ply(path)) {
        io::LineReader in(path);
        return io::read_ply(in);
    }
    OmMesh om;
    RecordingImporter imp(om);
    OpenMesh::IO::Options opt;
    bool ok = false;
    {
        QuietOpenMesh quiet;
        ok = OpenMesh::IO::IOManager().read(path, imp, opt);
    }
    if (!ok)
        throw InputError(path, 0,
                         "OpenMesh cannot read this file (unknown extension or malformed; "
                         "readable: .ply .off .obj .stl .om)");
    MeshData m;
    m.header.kind = "mesh";
    const std::size_t nv = imp.n_read;
    m.vertices.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        const auto p = om.point(OpenMesh::VertexHandle(static_cast<int>(i)));
        m.vertices[i].x = p[0];
        m.vertices[i].y = p[1];
        m.vertices[i].z = p[2];
    }
    for (const auto& f : imp.faces) {
        if (f.size() < 3)
            continue;
        bool in_range = true;
        for (long long v : f)
            in_range = in_range && v >= 0 && static_cast<std::size_t>(v) < nv;
        if (!in_range)
            throw InputError(path, 0, "face with a vertex index out of range");
        for (std::size_t k = 1; k + 1 < f.size(); ++k)
            m.faces.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[k]),
                               static_cast<std::uint32_t>(f[k + 1])});
    }
    return m;
}

void write_mesh_as(const MeshData& mesh, const std::string& path, const std::string& format) {
    if (format == "ply") {
        io::Output out(path);
        io::write_ply(out, mesh);
        out.commit();
        return;
    }
    if (format != "off" && format != "obj" && format != "stl")
        throw UsageError("unknown mesh format '" + format + "' (ply, off, obj, stl)");
    if (path.empty() || path == "-")
        throw UsageError("format " + format + " is written to a named file only, not stdout");
    const std::size_t nv = mesh.vertices.size();
    for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
        const auto& f = mesh.faces[i];
        if (f[0] >= nv || f[1] >= nv || f[2] >= nv)
            throw InputError(path, 0, "face " + std::to_string(i) + ": vertex index out of range");
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
            throw InputError(path, 0, "face " + std::to_string(i) + " has repeated vertices");
    }
    OmMesh om;
    {
        QuietOpenMesh quiet;
        OpenMesh::IO::ImporterT<OmMesh> imp(om);
        imp.reserve(static_cast<unsigned>(nv), static_cast<unsigned>(3 * mesh.faces.size()),
                    static_cast<unsigned>(mesh.faces.size()));
        for (const auto& v : mesh.vertices)
            imp.add_vertex(OpenMesh::Vec3d(v.x, v.y, v.z));
        OpenMesh::IO::BaseImporter::VHandles vh(3);
        for (const auto& f : mesh.faces) {
            for (int k = 0; k < 3; ++k)
                vh[static_cast<std::size_t>(k)] =
                    OpenMesh::VertexHandle(static_cast<int>(f[static_cast<std::size_t>(k)]));
            imp.add_face(vh);
        }
    }
    // Temporary next to the target, with the format's extension (OpenMesh picks the writer by
    // extension), renamed into place when complete.
    const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + format;
    OpenMesh::IO::Options opt;
    if (format == "stl")
        opt += OpenMesh::IO::Options::Binary;
    bool ok = false;
    {
        QuietOpenMesh quiet;
        OpenMesh::IO::ExporterT<OmMesh> exp(om);
        ok = OpenMesh::IO::IOManager().write(tmp, exp, opt, 17);
    }
    if (!ok) {
        std::remove(tmp.c_str());
        throw OutputError("cannot write " + path + " as " + format + " (OpenMesh writer failed)",
                          false);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        throw OutputError("cannot rename into " + path + ": " + std::strerror(e), false);
    }
}

} // namespace scanpath::mesh
