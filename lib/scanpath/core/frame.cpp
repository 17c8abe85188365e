// frame.cpp — SPEC §9: the scanner frame's maps, its header form and the --frame syntax.
#include "scanpath/core/frame.hpp"

#include "scanpath/core/errors.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace scanpath {

namespace {

using P3 = Frame::P3;

P3 rotate(const std::array<double, 9>& r, const P3& p) {
    return {r[0] * p[0] + r[1] * p[1] + r[2] * p[2], r[3] * p[0] + r[4] * p[1] + r[5] * p[2],
            r[6] * p[0] + r[7] * p[1] + r[8] * p[2]};
}

P3 rotate_back(const std::array<double, 9>& r, const P3& q) {
    return {r[0] * q[0] + r[3] * q[1] + r[6] * q[2], r[1] * q[0] + r[4] * q[1] + r[7] * q[2],
            r[2] * q[0] + r[5] * q[1] + r[8] * q[2]};
}

P3 normalized(const P3& a) {
    const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return {a[0] / l, a[1] / l, a[2] / l};
}

P3 cross(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const P3& a, const P3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Shortest round-trip text of v (-0 as 0), as io::append_number writes it (core may not
// include io).
void append(std::string& s, double v) {
    if (v == 0.0)
        v = 0.0;
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
}

std::string join(const double* v, std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) {
        if (i)
            s += ',';
        append(s, v[i]);
    }
    return s;
}

// Comma-separated numbers; false when the count differs or one does not parse as finite.
bool split_numbers(std::string_view text, double* out, std::size_t n) {
    std::size_t k = 0;
    while (true) {
        const auto comma = text.find(',');
        const std::string_view t = text.substr(0, comma);
        if (k == n || t.empty())
            return false;
        double v = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
            return false;
        out[k++] = v;
        if (comma == std::string_view::npos)
            break;
        text.remove_prefix(comma + 1);
    }
    return k == n;
}

// The rotation with rows e1, e2, e3: e3 = axis, e1 the unit vector at azimuth `zero` about e3
// from the world axis least aligned with e3 (x unless e3 is near ±x, then y).
std::array<double, 9> basis(const P3& axis, double zero) {
    const P3 e3 = normalized(axis);
    const P3 ref = std::fabs(e3[0]) < 0.9 ? P3{1, 0, 0} : P3{0, 1, 0};
    const double d = dot(ref, e3);
    P3 a = normalized({ref[0] - d * e3[0], ref[1] - d * e3[1], ref[2] - d * e3[2]});
    P3 b = cross(e3, a);
    if (zero != 0) {
        const double c = std::cos(zero), s = std::sin(zero);
        const P3 a2{c * a[0] + s * b[0], c * a[1] + s * b[1], c * a[2] + s * b[2]};
        b = cross(e3, a2);
        a = a2;
    }
    return {a[0], a[1], a[2], b[0], b[1], b[2], e3[0], e3[1], e3[2]};
}

bool valid_axis(const P3& a) {
    const double l2 = dot(a, a);
    return std::isfinite(l2) && l2 > 0;
}

} // namespace

P3 Frame::to_frame(const P3& p) const {
    switch (kind) {
    case FrameKind::Xy:
        return p;
    case FrameKind::View:
        return rotate(rotation, {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]});
    case FrameKind::Spherical: {
        const P3 l = rotate(rotation, {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]});
        const double rh = std::hypot(l[0], l[1]);
        return {-scale * std::atan2(l[1], l[0]), scale * std::atan2(l[2], rh),
                -std::sqrt(rh * rh + l[2] * l[2])};
    }
    case FrameKind::Cylindrical: {
        const P3 l = rotate(rotation, {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]});
        return {scale * std::atan2(l[1], l[0]), l[2], std::hypot(l[0], l[1])};
    }
    }
    return p;
}

P3 Frame::to_world(const P3& q) const {
    P3 l = q;
    switch (kind) {
    case FrameKind::Xy:
        return q;
    case FrameKind::View:
        break;
    case FrameKind::Spherical: {
        const double th = -q[0] / scale, ph = q[1] / scale, rho = -q[2];
        l = {rho * std::cos(ph) * std::cos(th), rho * std::cos(ph) * std::sin(th),
             rho * std::sin(ph)};
        break;
    }
    case FrameKind::Cylindrical: {
        const double th = q[0] / scale;
        l = {q[2] * std::cos(th), q[2] * std::sin(th), q[1]};
        break;
    }
    }
    const P3 w = rotate_back(rotation, l);
    return {w[0] + origin[0], w[1] + origin[1], w[2] + origin[2]};
}

const char* Frame::kind_name() const {
    switch (kind) {
    case FrameKind::Xy:
        return "xy";
    case FrameKind::View:
        return "view";
    case FrameKind::Spherical:
        return "spherical";
    case FrameKind::Cylindrical:
        return "cylindrical";
    }
    return "xy";
}

P3 Frame::axis() const {
    return {rotation[6], rotation[7], rotation[8]};
}

void Frame::write(StreamHeader& h) const {
    for (const char* k : {"frame", "frame_origin", "frame_rotation", "frame_scale"})
        h.erase_stat(k);
    if (identity())
        return;
    h.set_stat("frame", std::string(kind_name()));
    h.set_stat("frame_origin", join(origin.data(), 3));
    h.set_stat("frame_rotation", join(rotation.data(), 9));
    std::string s;
    append(s, scale);
    h.set_stat("frame_scale", s);
}

Frame Frame::read(const StreamHeader& h) {
    Frame f;
    const auto kind = h.stat("frame");
    if (!kind || *kind == "xy")
        return f;
    if (*kind == "view")
        f.kind = FrameKind::View;
    else if (*kind == "spherical")
        f.kind = FrameKind::Spherical;
    else if (*kind == "cylindrical")
        f.kind = FrameKind::Cylindrical;
    else
        throw std::invalid_argument("frame=" + *kind +
                                    " (expected xy, view, spherical or cylindrical)");
    const auto o = h.stat("frame_origin"), r = h.stat("frame_rotation"), s = h.stat("frame_scale");
    if (!o || !split_numbers(*o, f.origin.data(), 3))
        throw std::invalid_argument("frame_origin (expected three numbers x,y,z)");
    if (!r || !split_numbers(*r, f.rotation.data(), 9))
        throw std::invalid_argument("frame_rotation (expected nine numbers)");
    if (!s || !split_numbers(*s, &f.scale, 1) || !(f.scale > 0))
        throw std::invalid_argument("frame_scale (expected a positive number)");
    return f;
}

std::string Frame::describe() const {
    std::string s = kind_name();
    if (kind == FrameKind::View) {
        s += ':' + join(&rotation[6], 3);
    } else if (kind == FrameKind::Spherical) {
        s += ':' + join(origin.data(), 3);
    } else if (kind == FrameKind::Cylindrical) {
        s += ':' + join(origin.data(), 3) + ',' + join(&rotation[6], 3);
    }
    return s;
}

FrameRequest parse_frame_request(std::string_view text) {
    FrameRequest r;
    const auto colon = text.find(':');
    const std::string_view name = text.substr(0, colon);
    const std::string_view args =
        colon == std::string_view::npos ? std::string_view{} : text.substr(colon + 1);
    const bool has_args = colon != std::string_view::npos;
    auto fail = [&](const char* what) {
        throw UsageError("--frame: " + std::string(what) + ", got '" + std::string(text) + "'");
    };
    if (name == "xy" || name == "auto") {
        if (has_args)
            fail("xy and auto take no parameters");
        r.kind = name == "xy" ? FrameRequest::Kind::Xy : FrameRequest::Kind::Auto;
    } else if (name == "view") {
        r.kind = FrameRequest::Kind::View;
        if (!has_args || !split_numbers(args, r.axis.data(), 3) || !valid_axis(r.axis))
            fail("view needs a non-zero view axis view:AX,AY,AZ");
        r.have_axis = true;
    } else if (name == "spherical") {
        r.kind = FrameRequest::Kind::Spherical;
        if (has_args && !split_numbers(args, r.origin.data(), 3))
            fail("spherical takes the scanner centre spherical:X,Y,Z");
        r.have_origin = has_args;
    } else if (name == "cylindrical") {
        r.kind = FrameRequest::Kind::Cylindrical;
        double v[6];
        if (!has_args || !split_numbers(args, v, 6) || !valid_axis({v[3], v[4], v[5]}))
            fail("cylindrical needs a point on the axis and its direction "
                 "cylindrical:X,Y,Z,AX,AY,AZ");
        r.origin = {v[0], v[1], v[2]};
        r.axis = {v[3], v[4], v[5]};
        r.have_origin = r.have_axis = true;
    } else {
        fail("expected xy, view:AX,AY,AZ, auto, spherical[:X,Y,Z] or cylindrical:X,Y,Z,AX,AY,AZ");
    }
    return r;
}

Frame view_frame(const P3& axis) {
    Frame f;
    f.kind = FrameKind::View;
    f.rotation = basis(axis, 0);
    return f;
}

Frame spherical_frame(const P3& origin, const P3& up, double azimuth_zero, double r0) {
    Frame f;
    f.kind = FrameKind::Spherical;
    f.origin = origin;
    f.rotation = basis(up, azimuth_zero);
    f.scale = r0 > 0 ? r0 : 1;
    return f;
}

Frame cylindrical_frame(const P3& origin, const P3& axis, double azimuth_zero, double r0) {
    Frame f = spherical_frame(origin, axis, azimuth_zero, r0);
    f.kind = FrameKind::Cylindrical;
    return f;
}

void to_frame(const Frame& f, std::vector<std::array<double, 3>>& pts) {
    if (f.identity())
        return;
    for (auto& p : pts)
        p = f.to_frame(p);
}

void to_frame(const Frame& f, std::vector<PathPoint>& pts) {
    if (f.identity())
        return;
    for (auto& p : pts) {
        const auto q = f.to_frame({p.x, p.y, p.z});
        p.x = q[0];
        p.y = q[1];
        p.z = q[2];
    }
}

void to_world(const Frame& f, std::vector<PathPoint>& pts) {
    if (f.identity())
        return;
    for (auto& q : pts) {
        const auto w = f.to_world({q.x, q.y, q.z});
        q.x = w[0];
        q.y = w[1];
        q.z = w[2];
    }
}

} // namespace scanpath
