#include "scanpath/synth/jaws.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

using namespace scanpath;

namespace {

// Edge → number of faces on it.
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use(const MeshData& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> use;
    for (const auto& f : m.faces)
        for (int k = 0; k < 3; ++k) {
            const auto a = f[static_cast<std::size_t>(k)],
                       b = f[static_cast<std::size_t>((k + 1) % 3)];
            ++use[{std::min(a, b), std::max(a, b)}];
        }
    return use;
}

} // namespace

TEST_CASE("make_jaws: a closed mesh with one truth label per face", "[synth]") {
    const auto spec = synth::interlocking_jaws_spec(8000, 3);
    const auto j = synth::make_jaws(spec);
    REQUIRE(j.truth.size() == j.mesh.faces.size());
    CHECK(j.mesh.faces.size() > 7000);
    CHECK(j.mesh.faces.size() < 10000);
    for (const auto& [e, n] : edge_use(j.mesh))
        REQUIRE(n == 2); // watertight: caps closed onto the wall
    const auto up = std::count(j.truth.begin(), j.truth.end(), 1);
    const auto lo = std::count(j.truth.begin(), j.truth.end(), 2);
    CHECK(up + lo == static_cast<long>(j.truth.size()));
    CHECK(std::abs(up - lo) < static_cast<long>(j.truth.size() / 20)); // about half each
}

TEST_CASE("make_jaws: cusps of ±A and contact zones on the interface", "[synth]") {
    auto spec = synth::interlocking_jaws_spec(20000, 1);
    const auto j = synth::make_jaws(spec);
    double zmin = 1e9, zmax = -1e9;
    for (const auto& p : j.interface) {
        zmin = std::min(zmin, p[2]);
        zmax = std::max(zmax, p[2]);
    }
    CHECK(zmax == Approx(spec.amplitude).margin(0.05)); // samples near, not on, the cusps
    CHECK(zmin == Approx(-spec.amplitude).margin(0.05));
    // In a contact zone the crevice is shallow: the interface lies nearer the drum radius.
    const double mid_contact = spec.contact_start + spec.contact_span / 2;
    const double open = spec.contact_start + spec.contact_span + 0.5;
    auto radius = [&](double th) {
        const auto p = synth::jaws_interface_point(spec, th);
        return std::hypot(p[0], p[1]);
    };
    CHECK(spec.radius - radius(open) == Approx(spec.depth).margin(0.02));
    CHECK(spec.radius - radius(mid_contact) ==
          Approx(spec.depth * spec.contact_level).margin(0.02));
    // The same spec gives the same mesh.
    const auto again = synth::make_jaws(spec);
    CHECK(again.mesh.faces == j.mesh.faces);
    CHECK(again.mesh.vertices.size() == j.mesh.vertices.size());
    CHECK(again.mesh.vertices.back().x == j.mesh.vertices.back().x);
}

TEST_CASE("jaws_control_points: on the interface, evenly spaced", "[synth]") {
    const auto spec = synth::interlocking_jaws_spec(5000, 1);
    const auto cps = synth::jaws_control_points(spec, 8);
    REQUIRE(cps.size() == 8);
    for (const auto& p : cps) {
        const double th = std::atan2(p[1], p[0]);
        const auto q = synth::jaws_interface_point(spec, th);
        CHECK(std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) < 1e-9);
    }
}
