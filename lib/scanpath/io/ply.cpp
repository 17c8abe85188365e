#include "scanpath/io/ply.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <utility>

namespace scanpath::io {

namespace {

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

// "stats: k=v k=v": key=value tokens separated by blanks only (values may hold commas: the
// frame's origin and rotation).
void read_stats(std::string_view t, StreamHeader& h) {
    for (std::string_view r = t; !r.empty();) {
        const auto b = r.find_first_not_of(" \t");
        if (b == std::string_view::npos)
            break;
        r.remove_prefix(b);
        const auto e = std::min(r.find_first_of(" \t"), r.size());
        const std::string_view kv = r.substr(0, e);
        r.remove_prefix(e);
        const auto eq = kv.find('=');
        if (eq != std::string_view::npos && eq > 0)
            h.set_stat(kv.substr(0, eq), std::string(kv.substr(eq + 1)));
    }
}

// A header comment: our version line, stats or history (other comments are skipped).
void read_comment(const LineReader& in, std::string_view line, StreamHeader& h) {
    std::string_view t = line.substr(line.find("comment") + 7);
    while (!t.empty() && t.front() == ' ')
        t.remove_prefix(1);
    if (t.rfind("scanpath-mesh", 0) == 0) {
        if (t != "scanpath-mesh v1")
            throw InputError(in.name(), in.line_number(),
                             "mesh stream version not supported: " + std::string(t));
        h.ours = true;
    } else if (t.rfind("stats:", 0) == 0) {
        read_stats(t.substr(6), h);
    } else if (t.rfind("history:", 0) == 0) {
        std::string_view hs = t.substr(8);
        while (!hs.empty() && hs.front() == ' ')
            hs.remove_prefix(1);
        h.history.emplace_back(hs);
    }
}

// One header line after "ply" into els / h; true at end_header.
bool read_header_line(const LineReader& in, std::string_view line, std::vector<Element>& els,
                      StreamHeader& h, bool& ascii) {
    const auto w = ws(line);
    if (w.empty() || w[0] == "obj_info")
        return false;
    if (w[0] == "format") {
        if (w.size() < 2 || w[1] != "ascii")
            throw InputError(in.name(), in.line_number(),
                             "only ASCII PLY is read here (convert binary PLY first)");
        ascii = true;
    } else if (w[0] == "comment") {
        read_comment(in, line, h);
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
        return true;
    } else {
        throw InputError(in.name(), in.line_number(),
                         "unexpected PLY header line '" + std::string(w[0]) + "'");
    }
    return false;
}

// The header: "ply", format ascii, comments, elements and their properties, end_header.
std::vector<Element> read_header(LineReader& in, StreamHeader& h) {
    std::string_view line;
    if (!in.next(line) || line != "ply")
        throw InputError(in.name(), in.line_number() ? in.line_number() : 1,
                         "not a PLY file (expected 'ply')");
    std::vector<Element> els;
    bool ascii = false, ended = false;
    while (!ended && in.next(line))
        ended = read_header_line(in, line, els, h, ascii);
    if (!ascii || !ended)
        throw InputError(in.name(), in.line_number(), "incomplete PLY header");
    return els;
}

// Where an element's known properties are (-1: absent).
struct Columns {
    int x = -1, y = -1, z = -1, inf = -1, feature = -1, value = -1, steiner = -1;
    int v1 = -1, v2 = -1, kind = -1, list = -1;
};
Columns columns_of(const Element& e) {
    Columns c;
    const std::pair<const char*, int Columns::*> known[] = {{"x", &Columns::x},
                                                            {"y", &Columns::y},
                                                            {"z", &Columns::z},
                                                            {"inf", &Columns::inf},
                                                            {"feature", &Columns::feature},
                                                            {"value", &Columns::value},
                                                            {"steiner", &Columns::steiner},
                                                            {"vertex1", &Columns::v1},
                                                            {"vertex2", &Columns::v2},
                                                            {"kind", &Columns::kind}};
    for (std::size_t k = 0; k < e.props.size(); ++k) {
        const auto& n = e.props[k].name;
        for (const auto& [name, member] : known)
            if (n == name)
                c.*member = static_cast<int>(k);
        if (e.props[k].list && (n == "vertex_indices" || n == "vertex_index"))
            c.list = static_cast<int>(k);
    }
    return c;
}

// One row's values: the scalar properties in vals (by property), the face list in list.
struct Row {
    std::vector<std::string_view> f;
    std::vector<double> vals;
    std::vector<long long> list;
    double at(int k) const { return vals[static_cast<std::size_t>(k)]; }
};
// flatten: the integer parser inlined here, as it was in the one-piece reader (callgrind on
// the 1M bench mesh, 2026-12-20: 873M instructions for reading it without, 750M with; 718M
// before the cut).
[[gnu::flatten]] void read_row(const LineReader& in, std::string_view line, const Element& e,
                               int ilist, Row& r) {
    split_fields(line, r.f);
    std::size_t pos = 0;
    r.vals.assign(e.props.size(), 0.0);
    r.list.clear();
    for (std::size_t k = 0; k < e.props.size(); ++k) {
        if (e.props[k].list) {
            long long cnt = 0;
            if (pos >= r.f.size() || !parse_int(r.f[pos], cnt) || cnt < 0)
                throw InputError(in.name(), in.line_number(), "bad list count");
            ++pos;
            if (static_cast<int>(k) == ilist)
                r.list.clear();
            for (long long q = 0; q < cnt; ++q, ++pos) {
                long long idx = 0;
                if (pos >= r.f.size() || !parse_int(r.f[pos], idx))
                    throw InputError(in.name(), in.line_number(), "bad list entry");
                if (static_cast<int>(k) == ilist)
                    r.list.push_back(idx);
            }
        } else {
            double v = 0;
            if (pos >= r.f.size() || !parse_number_field(r.f[pos], v) || !std::isfinite(v))
                throw InputError(in.name(), in.line_number(),
                                 "bad value for property '" + e.props[k].name + "'");
            r.vals[k] = v;
            ++pos;
        }
    }
}

PathPoint vertex_of(const Row& r, const Columns& c) {
    PathPoint p;
    p.x = r.at(c.x);
    p.y = r.at(c.y);
    p.z = r.at(c.z);
    if (c.inf >= 0)
        p.inf = r.at(c.inf) != 0;
    if (c.feature >= 0) {
        const double fv = r.at(c.feature);
        p.feature = fv > 0 ? FeatureKind::Upper : fv < 0 ? FeatureKind::Lower : FeatureKind::None;
    }
    if (c.value >= 0)
        p.value = r.at(c.value);
    if (c.steiner >= 0)
        p.steiner = r.at(c.steiner) != 0;
    return p;
}

std::array<std::uint32_t, 3> face_of(const LineReader& in, const Row& r, std::size_t vertices) {
    if (r.list.size() != 3)
        throw InputError(in.name(), in.line_number(),
                         "only triangles are supported, found a face with " +
                             std::to_string(r.list.size()) + " vertices");
    std::array<std::uint32_t, 3> t{};
    for (std::size_t q = 0; q < 3; ++q) {
        if (r.list[q] < 0 || static_cast<std::uint64_t>(r.list[q]) >= vertices)
            throw InputError(in.name(), in.line_number(), "vertex index out of range");
        t[q] = static_cast<std::uint32_t>(r.list[q]);
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        throw InputError(in.name(), in.line_number(),
                         "face with a repeated vertex index (a degenerate triangle)");
    return t;
}

MeshEdge edge_of(const LineReader& in, const Row& r, const Columns& c, std::size_t vertices) {
    const double a = r.at(c.v1), b = r.at(c.v2);
    const auto n = static_cast<double>(vertices);
    if (a < 0 || b < 0 || a >= n || b >= n)
        throw InputError(in.name(), in.line_number(), "edge vertex out of range");
    MeshEdge me;
    me.a = static_cast<std::uint32_t>(a);
    me.b = static_cast<std::uint32_t>(b);
    const double kd = c.kind >= 0 ? r.at(c.kind) : 1;
    if (!(kd >= 0 && kd <= 4 && kd == std::floor(kd)))
        throw InputError(in.name(), in.line_number(), "edge kind must be 0, 1, 2, 3 or 4");
    me.kind = static_cast<EdgeKind>(static_cast<int>(kd));
    return me;
}

// Reserve what the header announces, bounded by what the input can hold (a row takes at
// least two bytes), so a lying header cannot make us allocate without limit.
void reserve_element(const LineReader& in, const Element& e, MeshData& m) {
    const std::uint64_t cap = in.size() ? in.size() / 2 + 1 : (1u << 23);
    const auto n = static_cast<std::size_t>(std::min(e.count, cap));
    if (e.name == "vertex")
        m.vertices.reserve(m.vertices.size() + n);
    else if (e.name == "face")
        m.faces.reserve(m.faces.size() + n);
    else if (e.name == "edge")
        m.edges.reserve(m.edges.size() + n);
}

// The rows of one element into m (vertex, face and edge elements; others are read and
// dropped).
void read_element(LineReader& in, const Element& e, MeshData& m, Row& row) {
    reserve_element(in, e, m);
    const Columns c = columns_of(e);
    const bool is_v = e.name == "vertex", is_f = e.name == "face", is_e = e.name == "edge";
    if (is_v && (c.x < 0 || c.y < 0 || c.z < 0))
        throw InputError(in.name(), 0, "PLY vertex element lacks x, y or z");
    if (is_f && c.list < 0)
        throw InputError(in.name(), 0, "PLY face element lacks vertex_indices");
    std::string_view line;
    for (std::uint64_t r = 0; r < e.count; ++r) {
        if (!in.next(line))
            throw InputError(in.name(), in.line_number() + 1,
                             "truncated PLY: expected " + std::to_string(e.count) + " " + e.name +
                                 " rows");
        read_row(in, line, e, c.list, row);
        if (is_v)
            m.vertices.push_back(vertex_of(row, c));
        else if (is_f)
            m.faces.push_back(face_of(in, row, m.vertices.size()));
        else if (is_e && c.v1 >= 0 && c.v2 >= 0)
            m.edges.push_back(edge_of(in, row, c, m.vertices.size()));
    }
}

} // namespace

MeshData read_ply(LineReader& in) {
    MeshData m;
    m.header.kind = "mesh";
    const std::vector<Element> els = read_header(in, m.header);
    Row row;
    for (const auto& e : els)
        read_element(in, e, m, row);
    check_last_row(in, m.header.ours);
    return m;
}

} // namespace scanpath::io
