// truth_io.cpp: writers and readers for scans and ground truth (see truth_io.hpp).
#include "scanpath/synth/truth_io.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/line_reader.hpp"

#include <charconv>
#include <string_view>
#include <system_error>

namespace scanpath::synth {
namespace {

// Collects text in a string; the interface io::Output offers to the emitters below.
class StringSink {
public:
    std::string& buf() { return s_; }
    void maybe_flush() {}
    std::string take() { return std::move(s_); }

private:
    std::string s_;
};

template <class Sink> void emit_points(Sink& out, const Scan& scan, double mpu) {
    std::string& b = out.buf();
    for (const auto& p : scan.points) {
        io::append_number(b, p[0] / mpu);
        b += ' ';
        io::append_number(b, p[1] / mpu);
        b += ' ';
        io::append_number(b, p[2] / mpu);
        b += '\n';
        out.maybe_flush();
    }
}

template <class Sink>
void emit_truth(Sink& out, const Scan& scan, const std::string& units, double mpu) {
    const ScanSpec& sp = scan.spec;
    std::string& b = out.buf();
    auto key = [&](const char* k, std::string_view v) {
        b += ' ';
        b += k;
        b += '=';
        b += v;
    };
    auto num = [&](const char* k, double v) { key(k, io::format_number(v)); };
    b += "# scanpath-truth v1";
    key("object", to_string(sp.object));
    key("strategy", to_string(sp.strategy));
    key("sampling", to_string(sp.sampling));
    key("points", std::to_string(scan.points.size()));
    key("paths", std::to_string(scan.path_count()));
    key("units", units);
    num("spacing", scan.spacing / mpu);
    num("line_spacing", scan.line_spacing / mpu);
    num("angle_deg", sp.angle_deg);
    num("noise_xy", sp.noise_xy / mpu);
    num("noise_z", sp.noise_z / mpu);
    key("nonuniform", sp.nonuniform ? "1" : "0");
    num("z_plate", scan.z_plate / mpu);
    key("seed", std::to_string(sp.seed));
    b += "\n# columns: path_id inf\n";
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
        io::append_int(b, static_cast<long long>(scan.path_id[i]));
        b += scan.inf[i] ? " 1\n" : " 0\n";
        out.maybe_flush();
    }
}

template <class Sink> void emit_curves(Sink& out, const std::vector<Curve>& curves, double mpu) {
    std::string& b = out.buf();
    b += "# scanpath-paths v1\n# columns: x y z\n";
    for (const Curve& c : curves) {
        b += "> kind=";
        b += to_string_kind(c.kind);
        b += c.closed ? " closed=1" : " closed=0";
        if (!c.label.empty()) {
            b += " label=";
            b += c.label;
        }
        b += '\n';
        for (const auto& p : c.pts) {
            io::append_number(b, p[0] / mpu);
            b += ' ';
            io::append_number(b, p[1] / mpu);
            b += ' ';
            io::append_number(b, p[2] / mpu);
            b += '\n';
        }
        out.maybe_flush();
    }
}

// key=value tokens of a header or '>' line.
std::map<std::string, std::string> parse_keys(std::string_view s) {
    std::map<std::string, std::string> out;
    std::vector<std::string_view> f;
    io::split_fields(s, f);
    for (std::string_view tok : f) {
        const auto eq = tok.find('=');
        if (eq != std::string_view::npos && eq > 0) {
            out[std::string(tok.substr(0, eq))] = std::string(tok.substr(eq + 1));
        }
    }
    return out;
}

bool parse_u32(std::string_view s, std::uint32_t& v) {
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

constexpr std::string_view kTruthMagic = "# scanpath-truth v1";

} // namespace

void write_points_xyz(io::Output& out, const Scan& scan, double mm_per_unit) {
    emit_points(out, scan, mm_per_unit);
}

void write_truth(io::Output& out, const Scan& scan, const std::string& units, double mm_per_unit) {
    emit_truth(out, scan, units, mm_per_unit);
}

void write_curves(io::Output& out, const std::vector<Curve>& curves, double mm_per_unit) {
    emit_curves(out, curves, mm_per_unit);
}

std::string points_xyz_text(const Scan& scan) {
    StringSink s;
    emit_points(s, scan, 1.0);
    return s.take();
}

std::string truth_text(const Scan& scan) {
    StringSink s;
    emit_truth(s, scan, "mm", 1.0);
    return s.take();
}

std::string curves_text(const std::vector<Curve>& curves) {
    StringSink s;
    emit_curves(s, curves, 1.0);
    return s.take();
}

Truth read_truth(const std::string& file) {
    io::LineReader in(file);
    Truth t;
    bool magic = false;
    std::string_view line;
    std::vector<std::string_view> f;
    while (in.next(line)) {
        if (line.substr(0, kTruthMagic.size()) == kTruthMagic) {
            magic = true;
            t.header = parse_keys(line.substr(kTruthMagic.size()));
            continue;
        }
        const std::string_view data = io::strip_comment(line);
        if (data.empty()) {
            continue;
        }
        if (!magic) {
            throw InputError(in.name(), in.line_number(), "missing '# scanpath-truth v1' header");
        }
        std::uint32_t id = 0, inf = 0;
        if (io::split_fields(data, f) != 2 || !parse_u32(f[0], id) || !parse_u32(f[1], inf) ||
            inf > 1) {
            throw InputError(in.name(), in.line_number(),
                             "expected 'path_id inf' (unsigned integer, then 0 or 1)");
        }
        t.path_id.push_back(id);
        t.inf.push_back(static_cast<std::uint8_t>(inf));
    }
    if (!magic) {
        throw InputError(in.name(), 0, "missing '# scanpath-truth v1' header");
    }
    return t;
}

std::vector<Curve> read_curves(const std::string& file) {
    io::LineReader in(file);
    std::vector<Curve> out;
    std::string_view line;
    std::vector<std::string_view> f;
    while (in.next(line)) {
        if (!line.empty() && line[0] == '>') {
            const auto keys = parse_keys(line.substr(1));
            Curve c;
            const auto kind = keys.find("kind");
            if (kind == keys.end()) {
                throw InputError(in.name(), in.line_number(), "'>' line without kind=");
            }
            if (kind->second == "upper") {
                c.kind = kUpper;
            } else if (kind->second == "lower") {
                c.kind = kLower;
            } else if (kind->second == "boundary") {
                c.kind = kBoundary;
            } else {
                throw InputError(in.name(), in.line_number(),
                                 "kind must be upper, lower or boundary, not '" + kind->second +
                                     "'");
            }
            const auto closed = keys.find("closed");
            c.closed = closed != keys.end() && closed->second == "1";
            const auto label = keys.find("label");
            if (label != keys.end()) {
                c.label = label->second;
            }
            out.push_back(std::move(c));
            continue;
        }
        const std::string_view data = io::strip_comment(line);
        if (data.empty()) {
            continue;
        }
        if (out.empty()) {
            throw InputError(in.name(), in.line_number(), "coordinates before the first '>' line");
        }
        std::array<double, 3> p{};
        if (io::split_fields(data, f) != 3 || !io::parse_double(f[0], p[0]) ||
            !io::parse_double(f[1], p[1]) || !io::parse_double(f[2], p[2])) {
            throw InputError(in.name(), in.line_number(), "expected 3 numbers (x y z)");
        }
        out.back().pts.push_back(p);
    }
    return out;
}

} // namespace scanpath::synth
