// tls_io.cpp: writers for scanner-scene scans and their truth (tls_io.hpp).
#include "scanpath/synth/tls_io.hpp"

#include "scanpath/io/format_number.hpp"

namespace scanpath::synth {
namespace {

void put(std::string& b, double v) {
    b += ' ';
    io::append_number(b, v);
}

void put3(std::string& b, const V3& v, double scale) {
    put(b, v[0] / scale);
    put(b, v[1] / scale);
    put(b, v[2] / scale);
}

void key(std::string& b, const char* k, std::string_view v) {
    b += ' ';
    b += k;
    b += '=';
    b += v;
}

void key_num(std::string& b, const char* k, double v) {
    key(b, k, io::format_number(v));
}

std::string triple(const V3& v, double scale) {
    return io::format_number(v[0] / scale) + ',' + io::format_number(v[1] / scale) + ',' +
           io::format_number(v[2] / scale);
}

} // namespace

std::string scene_points_text(const SceneScan& s, double mpu) {
    std::string b;
    b.reserve(s.points.size() * 40);
    for (const auto& p : s.points) {
        io::append_number(b, p[0] / mpu);
        put(b, p[1] / mpu);
        put(b, p[2] / mpu);
        b += '\n';
    }
    return b;
}

std::string scene_truth_text(const SceneScan& s, const std::string& units, double mpu) {
    const SceneSpec& sp = s.spec;
    const bool tls = is_spherical(sp.scene);
    std::string b = "# scanpath-truth v1";
    key(b, "object", to_string(sp.scene));
    key(b, "scanner", tls ? "tls" : "range");
    key(b, "strategy", to_string(sp.order));
    key(b, "sampling", tls ? "angular" : "grid");
    key(b, "points", std::to_string(s.points.size()));
    key(b, "paths", std::to_string(s.path_count()));
    key(b, "segments", std::to_string(s.segment_count()));
    key(b, "units", units);
    key_num(b, "spacing", s.spacing / mpu);
    key_num(b, "line_spacing", s.spacing / mpu);
    key_num(b, tls ? "step_rad" : "step", tls ? sp.step : sp.step / mpu);
    key_num(b, "noise_range", sp.noise_range / mpu);
    key_num(b, "beam_width", sp.beam_width);
    key_num(b, "mixed", sp.mixed);
    key_num(b, "dropout", sp.dropout);
    if (tls) {
        key_num(b, "distance", sp.distance / mpu);
        key(b, "position", triple(sp.position, mpu));
        key_num(b, "yaw_deg", sp.yaw_deg);
        key_num(b, "pitch_deg", sp.pitch_deg);
    } else {
        key(b, "view", triple(v_unit(sp.view), 1.0));
    }
    key(b, "seed", std::to_string(sp.seed));
    b += "\n# columns: path_id inf\n";
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        io::append_int(b, static_cast<long long>(s.path_id[i]));
        b += s.inf[i] ? " 1\n" : " 0\n";
    }
    return b;
}

std::string scene_returns_text(const SceneScan& s) {
    std::string b = "# scanpath-returns v1";
    key(b, "object", to_string(s.spec.scene));
    key(b, "points", std::to_string(s.points.size()));
    key(b, "segments", std::to_string(s.segment_count()));
    b += "\n# columns: segment surface\n";
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        io::append_int(b, static_cast<long long>(s.segment_id[i]));
        b += ' ';
        io::append_int(b, static_cast<long long>(s.surface[i]));
        b += '\n';
    }
    return b;
}

std::string scene_text(const SceneScan& s, const std::string& units, double mpu) {
    const bool tls = is_spherical(s.spec.scene);
    std::string b = "# scanpath-scene v1";
    key(b, "object", to_string(s.spec.scene));
    key(b, "units", units);
    b += tls ? "\nscanner tls" : "\nscanner range";
    put3(b, s.origin, mpu);
    put3(b, s.forward, 1.0);
    put3(b, s.left, 1.0);
    put3(b, s.up, 1.0);
    put(b, tls ? s.spec.step : s.spec.step / mpu);
    b += '\n';
    for (const Face& f : s.scene.faces()) {
        b += f.kind == FaceKind::Sphere ? "sphere " : "rect ";
        io::append_int(b, f.id);
        b += ' ';
        b += f.label;
        if (f.kind == FaceKind::Sphere) {
            put3(b, f.c, mpu);
            put(b, f.r / mpu);
        } else {
            put3(b, f.p, mpu);
            put3(b, f.a, mpu);
            put3(b, f.b, mpu);
            put3(b, f.n, 1.0);
        }
        b += '\n';
    }
    for (const auto& [f, g] : s.scene.adjacency()) {
        b += "adjacent ";
        io::append_int(b, f);
        b += ' ';
        io::append_int(b, g);
        b += '\n';
    }
    return b;
}

} // namespace scanpath::synth
