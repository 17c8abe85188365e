#include "scanpath/io/ply.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace scanpath::io {

namespace {

// append_number's text written at p (at most 32 bytes); returns the end.
inline char* put_number(char* p, double v) {
    if (v == 0.0)
        v = 0.0;
    if (std::isnan(v)) {
        *p++ = 'n';
        *p++ = 'a';
        *p++ = 'n';
        return p;
    }
    return std::to_chars(p, p + 32, v).ptr;
}

// Rows 0..n-1 of a section, row(i, p) writing row i at p (at most 255 bytes) and returning
// the end. From kParallelRows rows on, the second half is formatted on another thread into
// its own string while the first half streams out; the bytes are the same.
constexpr std::size_t kParallelRows = 100000;
template <class Row> void write_rows(Output& out, std::size_t n, const Row& row) {
    auto serial = [&](std::size_t b, std::size_t e, auto&& sink) {
        char buf[256];
        for (std::size_t i = b; i < e; ++i)
            sink(buf, row(i, buf));
    };
    auto stream = [&](std::size_t b, std::size_t e) {
        serial(b, e, [&](const char* p, const char* q) {
            out.buf().append(p, q);
            out.maybe_flush();
        });
    };
    if (n < kParallelRows) {
        stream(0, n);
        return;
    }
    const std::size_t half = n / 2;
    std::string second;
    run_side_by_side([&] { stream(0, half); },
                     [&] {
                         second.reserve((n - half) * 48);
                         serial(half, n,
                                [&](const char* p, const char* q) { second.append(p, q); });
                     });
    for (std::size_t k = 0; k < second.size(); k += 1u << 20) {
        out.buf().append(second, k, 1u << 20);
        out.maybe_flush();
    }
}

} // namespace

void write_ply(Output& out, const MeshData& m) {
    StreamHeader h = m.header;
    h.kind = "mesh";
    h.version = 1;
    std::string& b = out.buf();
    b += "ply\nformat ascii 1.0\n";
    b += header_lines(h, "comment ");
    b += "element vertex " + std::to_string(m.vertices.size()) + "\n";
    b += "property double x\nproperty double y\nproperty double z\n";
    b += "property uchar inf\nproperty char feature\nproperty double value\n";
    b += "property uchar steiner\n";
    b += "element face " + std::to_string(m.faces.size()) + "\n";
    b += "property list uchar int vertex_indices\n";
    b += "element edge " + std::to_string(m.edges.size()) + "\n";
    b += "property int vertex1\nproperty int vertex2\nproperty uchar kind\n";
    b += "end_header\n";
    // Each row is formatted into a small local buffer and appended once (the same text as
    // append_number / append_int, fewer string operations). Big sections are formatted on two
    // threads: the second half into a string of its own while the first half streams out.
    auto vertex_row = [&](std::size_t i, char* p) {
        const auto& v = m.vertices[i];
        p = put_number(p, v.x);
        *p++ = ' ';
        p = put_number(p, v.y);
        *p++ = ' ';
        p = put_number(p, v.z);
        *p++ = ' ';
        *p++ = v.inf ? '1' : '0';
        *p++ = ' ';
        p = std::to_chars(p, p + 24, static_cast<int>(v.feature)).ptr;
        *p++ = ' ';
        p = put_number(p, v.value);
        *p++ = ' ';
        *p++ = v.steiner ? '1' : '0';
        *p++ = '\n';
        return p;
    };
    auto face_row = [&](std::size_t i, char* p) {
        const auto& f = m.faces[i];
        *p++ = '3';
        for (int k = 0; k < 3; ++k) {
            *p++ = ' ';
            p = std::to_chars(p, p + 24, f[static_cast<std::size_t>(k)]).ptr;
        }
        *p++ = '\n';
        return p;
    };
    auto edge_row = [&](std::size_t i, char* p) {
        const auto& e = m.edges[i];
        p = std::to_chars(p, p + 24, e.a).ptr;
        *p++ = ' ';
        p = std::to_chars(p, p + 24, e.b).ptr;
        *p++ = ' ';
        p = std::to_chars(p, p + 24, static_cast<int>(e.kind)).ptr;
        *p++ = '\n';
        return p;
    };
    write_rows(out, m.vertices.size(), vertex_row);
    write_rows(out, m.faces.size(), face_row);
    write_rows(out, m.edges.size(), edge_row);
    out.flush();
}

namespace {

struct Prop {
    std::string name;
    bool list = false;
};
struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Prop> props;
};

std::vector<std::string_view> ws(std::string_view s) {
    std::vector<std::string_view> out;
    split_fields(s, out);
    return out;
}

// The last row read must end with "\n": the counts of the header cannot see a file cut
// inside its last number ("3 0 1 2" from "3 0 1 27"). Our streams always end so (an
// error); other software's files may not (a warning).
void check_last_row(const LineReader& in, bool ours) {
    if (in.last_line_ended() || in.line_number() == 0)
        return;
    const std::string what = "the last row has no end of line (a file cut off inside it?)";
    if (ours)
        throw InputError(in.name(), in.line_number(), "truncated PLY: " + what);
    in.warn(in.line_number(), what);
}

} // namespace

MeshData read_ply(LineReader& in) {
    MeshData m;
    m.header.kind = "mesh";
    std::string_view line;
    if (!in.next(line) || line != "ply")
        throw InputError(in.name(), in.line_number() ? in.line_number() : 1,
                         "not a PLY file (expected 'ply')");
    std::vector<Element> els;
    bool ascii = false, ended = false;
    while (in.next(line)) {
        auto w = ws(line);
        if (w.empty())
            continue;
        if (w[0] == "format") {
            if (w.size() < 2 || w[1] != "ascii")
                throw InputError(in.name(), in.line_number(),
                                 "only ASCII PLY is read here (convert binary PLY first)");
            ascii = true;
        } else if (w[0] == "comment") {
            std::string_view t = line.substr(line.find("comment") + 7);
            while (!t.empty() && t.front() == ' ')
                t.remove_prefix(1);
            if (t.rfind("scanpath-mesh", 0) == 0) {
                if (t != "scanpath-mesh v1")
                    throw InputError(in.name(), in.line_number(),
                                     "mesh stream version not supported: " + std::string(t));
                m.header.ours = true;
            } else if (t.rfind("stats:", 0) == 0) {
                // key=value tokens separated by blanks only (values may hold commas: the
                // frame's origin and rotation)
                std::vector<std::string_view> kvs;
                for (std::string_view r = t.substr(6); !r.empty();) {
                    const auto b = r.find_first_not_of(" \t");
                    if (b == std::string_view::npos)
                        break;
                    r.remove_prefix(b);
                    const auto e = std::min(r.find_first_of(" \t"), r.size());
                    kvs.push_back(r.substr(0, e));
                    r.remove_prefix(e);
                }
                for (auto kv : kvs) {
                    auto eq = kv.find('=');
                    if (eq != std::string_view::npos && eq > 0)
                        m.header.set_stat(kv.substr(0, eq), std::string(kv.substr(eq + 1)));
                }
            } else if (t.rfind("history:", 0) == 0) {
                std::string_view hs = t.substr(8);
                while (!hs.empty() && hs.front() == ' ')
                    hs.remove_prefix(1);
                m.header.history.emplace_back(hs);
            }
        } else if (w[0] == "element") {
            long long c = 0;
            if (w.size() != 3 || !parse_int(w[2], c) || c < 0)
                throw InputError(in.name(), in.line_number(), "malformed element line");
            els.push_back({std::string(w[1]), static_cast<std::uint64_t>(c), {}});
        } else if (w[0] == "property") {
            if (els.empty())
                throw InputError(in.name(), in.line_number(), "property before any element");
            Prop p;
            p.list = w.size() >= 2 && w[1] == "list";
            if (w.size() < (p.list ? 5u : 3u))
                throw InputError(in.name(), in.line_number(), "malformed property line");
            p.name = std::string(w.back());
            els.back().props.push_back(p);
        } else if (w[0] == "end_header") {
            ended = true;
            break;
        } else if (w[0] == "obj_info") {
            continue;
        } else {
            throw InputError(in.name(), in.line_number(),
                             "unexpected PLY header line '" + std::string(w[0]) + "'");
        }
    }
    if (!ascii || !ended)
        throw InputError(in.name(), in.line_number(), "incomplete PLY header");
    std::vector<std::string_view> f;
    std::vector<double> vals;
    std::vector<long long> list;
    // Reserve what the header announces, bounded by what the input can hold (a row takes at
    // least two bytes), so a lying header cannot make us allocate without limit.
    auto reserve_for = [&](std::uint64_t count) {
        const std::uint64_t cap = in.size() ? in.size() / 2 + 1 : (1u << 23);
        return static_cast<std::size_t>(std::min(count, cap));
    };
    for (const auto& e : els) {
        if (e.name == "vertex")
            m.vertices.reserve(m.vertices.size() + reserve_for(e.count));
        else if (e.name == "face")
            m.faces.reserve(m.faces.size() + reserve_for(e.count));
        else if (e.name == "edge")
            m.edges.reserve(m.edges.size() + reserve_for(e.count));
        int ix = -1, iy = -1, iz = -1, iinf = -1, ifeat = -1, ival = -1, istei = -1;
        int iv1 = -1, iv2 = -1, ikind = -1, ilist = -1;
        for (std::size_t k = 0; k < e.props.size(); ++k) {
            const auto& n = e.props[k].name;
            const int ik = static_cast<int>(k);
            if (n == "x")
                ix = ik;
            else if (n == "y")
                iy = ik;
            else if (n == "z")
                iz = ik;
            else if (n == "inf")
                iinf = ik;
            else if (n == "feature")
                ifeat = ik;
            else if (n == "value")
                ival = ik;
            else if (n == "steiner")
                istei = ik;
            else if (n == "vertex1")
                iv1 = ik;
            else if (n == "vertex2")
                iv2 = ik;
            else if (n == "kind")
                ikind = ik;
            if (e.props[k].list && (n == "vertex_indices" || n == "vertex_index"))
                ilist = ik;
        }
        const bool is_v = e.name == "vertex", is_f = e.name == "face", is_e = e.name == "edge";
        if (is_v && (ix < 0 || iy < 0 || iz < 0))
            throw InputError(in.name(), 0, "PLY vertex element lacks x, y or z");
        if (is_f && ilist < 0)
            throw InputError(in.name(), 0, "PLY face element lacks vertex_indices");
        for (std::uint64_t r = 0; r < e.count; ++r) {
            if (!in.next(line))
                throw InputError(in.name(), in.line_number() + 1,
                                 "truncated PLY: expected " + std::to_string(e.count) + " " +
                                     e.name + " rows");
            split_fields(line, f);
            // Walk properties, expanding lists.
            std::size_t pos = 0;
            vals.assign(e.props.size(), 0.0);
            list.clear();
            for (std::size_t k = 0; k < e.props.size(); ++k) {
                if (e.props[k].list) {
                    long long cnt = 0;
                    if (pos >= f.size() || !parse_int(f[pos], cnt) || cnt < 0)
                        throw InputError(in.name(), in.line_number(), "bad list count");
                    ++pos;
                    if (static_cast<int>(k) == ilist)
                        list.clear();
                    for (long long q = 0; q < cnt; ++q, ++pos) {
                        long long idx = 0;
                        if (pos >= f.size() || !parse_int(f[pos], idx))
                            throw InputError(in.name(), in.line_number(), "bad list entry");
                        if (static_cast<int>(k) == ilist)
                            list.push_back(idx);
                    }
                } else {
                    double v = 0;
                    if (pos >= f.size() || !parse_number_field(f[pos], v) || !std::isfinite(v))
                        throw InputError(in.name(), in.line_number(),
                                         "bad value for property '" + e.props[k].name + "'");
                    vals[k] = v;
                    ++pos;
                }
            }
            if (is_v) {
                PathPoint p;
                p.x = vals[static_cast<std::size_t>(ix)];
                p.y = vals[static_cast<std::size_t>(iy)];
                p.z = vals[static_cast<std::size_t>(iz)];
                if (iinf >= 0)
                    p.inf = vals[static_cast<std::size_t>(iinf)] != 0;
                if (ifeat >= 0) {
                    const double fv = vals[static_cast<std::size_t>(ifeat)];
                    p.feature = fv > 0   ? FeatureKind::Upper
                                : fv < 0 ? FeatureKind::Lower
                                         : FeatureKind::None;
                }
                if (ival >= 0)
                    p.value = vals[static_cast<std::size_t>(ival)];
                if (istei >= 0)
                    p.steiner = vals[static_cast<std::size_t>(istei)] != 0;
                m.vertices.push_back(p);
            } else if (is_f) {
                if (list.size() != 3)
                    throw InputError(in.name(), in.line_number(),
                                     "only triangles are supported, found a face with " +
                                         std::to_string(list.size()) + " vertices");
                std::array<std::uint32_t, 3> t{};
                for (int q = 0; q < 3; ++q) {
                    if (list[static_cast<std::size_t>(q)] < 0 ||
                        static_cast<std::uint64_t>(list[static_cast<std::size_t>(q)]) >=
                            m.vertices.size())
                        throw InputError(in.name(), in.line_number(), "vertex index out of range");
                    t[static_cast<std::size_t>(q)] =
                        static_cast<std::uint32_t>(list[static_cast<std::size_t>(q)]);
                }
                if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
                    throw InputError(in.name(), in.line_number(),
                                     "face with a repeated vertex index (a degenerate triangle)");
                m.faces.push_back(t);
            } else if (is_e && iv1 >= 0 && iv2 >= 0) {
                const double a = vals[static_cast<std::size_t>(iv1)];
                const double bb = vals[static_cast<std::size_t>(iv2)];
                if (a < 0 || bb < 0 || a >= static_cast<double>(m.vertices.size()) ||
                    bb >= static_cast<double>(m.vertices.size()))
                    throw InputError(in.name(), in.line_number(), "edge vertex out of range");
                MeshEdge me;
                me.a = static_cast<std::uint32_t>(a);
                me.b = static_cast<std::uint32_t>(bb);
                const double kd = ikind >= 0 ? vals[static_cast<std::size_t>(ikind)] : 1;
                if (!(kd >= 0 && kd <= 4 && kd == std::floor(kd)))
                    throw InputError(in.name(), in.line_number(),
                                     "edge kind must be 0, 1, 2, 3 or 4");
                me.kind = static_cast<EdgeKind>(static_cast<int>(kd));
                m.edges.push_back(me);
            }
        }
    }
    check_last_row(in, m.header.ours);
    return m;
}

} // namespace scanpath::io
