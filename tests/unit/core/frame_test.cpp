#include "scanpath/core/errors.hpp"
#include "scanpath/core/frame.hpp"
#include "scanpath/geom/scan_frame.hpp"
#include "scanpath/synth/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace scanpath;
using P3 = std::array<double, 3>;

namespace {

double dist(const P3& a, const P3& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

// Orientation of the triangle a b c in the footprint (u, v) of frame coordinates.
double footprint_area(const P3& a, const P3& b, const P3& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

P3 sub(const P3& a, const P3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
P3 cross(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const P3& a, const P3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::vector<Frame> sample_frames() {
    return {Frame{}, view_frame({0.2, -0.3, 0.9}), view_frame({1, 0, 0}),
            spherical_frame({1, 2, 3}, {0, 0, 1}, 0.7, 7000),
            cylindrical_frame({0, 0, 0}, {0, 1, 1}, -2.0, 50)};
}

} // namespace

TEST_CASE("frame: world -> frame -> world round trip", "[core]") {
    synth::Rng rng(7);
    for (const auto& f : sample_frames())
        for (int i = 0; i < 200; ++i) {
            const P3 p{rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-500, 500)};
            const P3 w = f.to_world(f.to_frame(p));
            INFO(f.describe());
            CHECK(dist(p, w) <= 1e-12 * 2000);
        }
}

TEST_CASE("frame: xy is the identity, bit for bit", "[core]") {
    const Frame f;
    const P3 p{0.1, -3e7, 1e-300};
    CHECK(f.to_frame(p) == p);
    CHECK(f.to_world(p) == p);
    StreamHeader h;
    f.write(h);
    CHECK(h.stats.empty());
    CHECK(Frame::read(h).identity());
}

TEST_CASE("frame: header round trip gives the same maps", "[core]") {
    for (const auto& f : sample_frames()) {
        StreamHeader h;
        f.write(h);
        const Frame g = Frame::read(h);
        CHECK(g.kind == f.kind);
        CHECK(g.origin == f.origin);
        CHECK(g.rotation == f.rotation);
        CHECK(g.scale == f.scale);
    }
    StreamHeader bad;
    bad.set_stat("frame", std::string("view"));
    bad.set_stat("frame_origin", std::string("1,2"));
    CHECK_THROWS_AS(Frame::read(bad), std::invalid_argument);
    bad.set_stat("frame", std::string("polar"));
    CHECK_THROWS_AS(Frame::read(bad), std::invalid_argument);
}

TEST_CASE("frame: a triangle facing the scanner is counter-clockwise in the footprint", "[core]") {
    // A small triangle at p, seen from the scanner at o, counter-clockwise seen from o.
    const P3 o{1, 2, 3};
    const Frame sph = spherical_frame(o, {0, 0, 1}, 0.3, 7000);
    const P3 p{7001, 302, -150};
    const P3 t = sub(o, p); // towards the scanner
    P3 a = p, b = {p[0], p[1] + 10, p[2]}, c = {p[0], p[1], p[2] + 10};
    if (dot(cross(sub(b, a), sub(c, a)), t) < 0)
        std::swap(b, c);
    CHECK(footprint_area(sph.to_frame(a), sph.to_frame(b), sph.to_frame(c)) > 0);
    // Nearer is higher.
    CHECK(sph.to_frame(a)[2] > sph.to_frame({p[0] + 5, p[1], p[2]})[2]);
    // A view frame along +z is x-y.
    const Frame v = view_frame({0, 0, 1});
    CHECK(v.to_frame({3, 4, 5}) == P3{3, 4, 5});
}

TEST_CASE("parse_frame_request: accepted and refused forms", "[core]") {
    CHECK(parse_frame_request("xy").kind == FrameRequest::Kind::Xy);
    CHECK(parse_frame_request("auto").kind == FrameRequest::Kind::Auto);
    auto v = parse_frame_request("view:0,0.5,1");
    CHECK(v.kind == FrameRequest::Kind::View);
    CHECK(v.axis == P3{0, 0.5, 1});
    auto s = parse_frame_request("spherical");
    CHECK((s.kind == FrameRequest::Kind::Spherical && !s.have_origin));
    s = parse_frame_request("spherical:1,2,3");
    CHECK((s.have_origin && s.origin == P3{1, 2, 3}));
    auto c = parse_frame_request("cylindrical:0,0,0,0,0,1");
    CHECK((c.kind == FrameRequest::Kind::Cylindrical && c.axis == P3{0, 0, 1}));
    for (const char* bad : {"", "view", "view:0,0,0", "view:1,2", "spherical:1,2",
                            "cylindrical:0,0,0", "xy:1", "polar", "view:a,b,c", "view:nan,0,1"})
        CHECK_THROWS_AS(parse_frame_request(bad), UsageError);
}

TEST_CASE("resolve_frame auto: a steeply tilted height field gets its view axis", "[core]") {
    // A wavy height field over a 100 x 100 grid, seen along an axis 80° from z, the scan lines
    // running down the dip (in x-y they fold onto themselves: steps 0.17 of their length).
    const P3 axis{0.98, 0, 0.17};
    const Frame truth = view_frame(axis);
    std::vector<P3> pts;
    for (int r = 0; r < 100; ++r)
        for (int c = 0; c < 100; ++c) {
            const double u = r, v = c, h = 3 * std::sin(u / 9) * std::cos(v / 11);
            pts.push_back(truth.to_world({u, v, h}));
        }
    io::Json rep;
    const Frame f = geom::resolve_frame(pts, {FrameRequest::Kind::Auto}, &rep);
    REQUIRE(f.kind == FrameKind::View);
    const P3 a = f.axis(), t = truth.axis();
    CHECK(std::fabs(dot(a, t)) > 0.98);
    CHECK(geom::steep_step_fraction(pts, Frame{}) > 0.5);
    CHECK(geom::steep_step_fraction(pts, f) < 0.01);
}

TEST_CASE("resolve_frame auto: vertical sweeps of a TLS are spherical", "[core]") {
    // A wall 7 m in front of a scanner at the origin, vertical sweeps (constant azimuth,
    // restarting at the bottom): steep in x-y, a height field about the scanner.
    std::vector<P3> pts;
    for (int a = 0; a < 80; ++a)
        for (int e = 0; e < 80; ++e) {
            const double th = -0.2 + 0.005 * a, ph = -0.2 + 0.005 * e;
            const double rho = 7000 / (std::cos(th) * std::cos(ph)) + 30 * std::sin(a * 0.3);
            pts.push_back({rho * std::cos(ph) * std::cos(th), rho * std::cos(ph) * std::sin(th),
                           rho * std::sin(ph)});
        }
    io::Json rep;
    const Frame f = geom::resolve_frame(pts, {FrameRequest::Kind::Auto}, &rep);
    CHECK(f.kind == FrameKind::Spherical);
    CHECK(geom::steep_step_fraction(pts, Frame{}) > 0.5);
    CHECK(geom::steep_step_fraction(pts, f) < 0.05);
}

TEST_CASE("resolve_frame auto: a mildly tilted or a tactile height field stays xy", "[core]") {
    {
        const Frame tilted = view_frame({0.5, 0.2, 0.84});
        std::vector<P3> pts;
        for (int r = 0; r < 60; ++r)
            for (int c = 0; c < 60; ++c)
                pts.push_back(tilted.to_world({1.0 * c, 1.0 * r, std::sin(c / 7.0)}));
        CHECK(geom::resolve_frame(pts, {FrameRequest::Kind::Auto}).identity());
    }
    std::vector<P3> pts;
    for (int r = 0; r < 60; ++r)
        for (int c = 0; c < 60; ++c)
            pts.push_back({0.2 * c, 0.2 * r, (c > 20 && c < 40 && r > 20 && r < 40) ? 5.0 : 0.0});
    const Frame f = geom::resolve_frame(pts, {FrameRequest::Kind::Auto});
    CHECK(f.identity());
}
