// tls_test.cpp: the ray-cast scanner models (synth/tls.hpp) and their truth.
#include "scanpath/core/errors.hpp"
#include "scanpath/synth/tls.hpp"
#include "scanpath/synth/tls_io.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace scanpath::synth;

namespace {

SceneSpec quiet(Scene scene, std::size_t points) {
    SceneSpec sp;
    sp.scene = scene;
    sp.target_points = points;
    sp.noise_range = 0;
    return sp;
}

// The five rays of the tls beam through p (centre, +-h in elevation and azimuth).
std::vector<Hit> sub_hits(const SceneScan& s, const V3& p) {
    const V3 d = v_unit(v_sub(p, s.origin));
    const double x = v_dot(d, s.forward), y = v_dot(d, s.left), z = v_dot(d, s.up);
    const double el = std::atan2(z, std::hypot(x, y)), az = std::atan2(y, x);
    const double h = 0.5 * s.spec.beam_width * s.spec.step;
    const double off[5][2] = {{0, 0}, {h, 0}, {-h, 0}, {0, h}, {0, -h}};
    std::vector<Hit> out;
    for (const auto& o : off) {
        const double e = el + o[0], a = az + o[1];
        const V3 r =
            v_add(v_mul(s.forward, std::cos(e) * std::cos(a)),
                  v_add(v_mul(s.left, std::cos(e) * std::sin(a)), v_mul(s.up, std::sin(e))));
        out.push_back(s.scene.cast(s.origin, r));
    }
    return out;
}

} // namespace

TEST_CASE("generate_scene_scan: tls-sphere returns lie on the sphere at the cast range",
          "[synth]") {
    SceneSpec sp = quiet(Scene::TlsSphere, 3000);
    sp.mixed = 0; // no edge pixels: every point is a central hit
    const SceneScan s = generate_scene_scan(sp);
    REQUIRE(s.points.size() > 2000);
    REQUIRE(s.points.size() < 4000);
    const Face& ball = s.scene.face(1);
    CHECK(ball.c[0] == 7000);
    for (const auto& p : s.points) {
        REQUIRE(std::abs(v_norm(v_sub(p, ball.c)) - 50) < 1e-6);
        REQUIRE(v_norm(p) < 7000); // the near side
    }
    CHECK(std::count(s.inf.begin(), s.inf.end(), 1) == 0);
    // about 2 R / (D step) sweeps, one path each
    CHECK(static_cast<double>(s.path_count()) == Approx(100.0 / s.spacing).epsilon(0.1));
}

TEST_CASE("generate_scene_scan: a mixed pixel lies between the two ranges it straddles",
          "[synth]") {
    SceneSpec sp = quiet(Scene::TlsPlaneBox, 20000);
    sp.beam_width = 1; // every edge is straddled by a beam of every sweep that crosses it
    const SceneScan s = generate_scene_scan(sp);
    std::size_t mixed = 0, jumps = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (s.surface[i] != 0) { // a central hit: on the scene, first along its beam
            REQUIRE(s.scene.distance(s.points[i]) < 1e-6);
            const Hit h = s.scene.cast(s.origin, v_unit(v_sub(s.points[i], s.origin)));
            if (h.face == s.surface[i]) { // (a point on a face's border may just miss it)
                REQUIRE(h.t == Approx(v_norm(v_sub(s.points[i], s.origin))).epsilon(1e-12));
            }
            continue;
        }
        ++mixed;
        CHECK(s.inf[i] == 1);
        const auto hits = sub_hits(s, s.points[i]);
        double lo = 1e300, hi = -1e300;
        for (const Hit& h : hits) {
            if (h.hit()) {
                lo = std::min(lo, h.t);
                hi = std::max(hi, h.t);
            }
        }
        const double r = v_norm(v_sub(s.points[i], s.origin));
        if (!hits[0].hit()) {
            continue; // an edge pixel: its sub-rays graze the outline (rounding decides them)
        }
        CHECK(r >= lo - 1e-6);
        CHECK(r <= hi + 1e-6);
        if (hi - lo > 50) { // a real depth jump (box / wall, step): strictly between
            ++jumps;
            CHECK(r > lo + 1);
            CHECK(r < hi - 1);
        }
    }
    CHECK(mixed > 20);
    CHECK(jumps > 10);
}

TEST_CASE("generate_scene_scan: paths, segments and mixed flags are consistent", "[synth]") {
    const Scene scene = GENERATE(Scene::TlsSphere, Scene::TlsPlaneBox, Scene::RangeBlob);
    const SweepOrder order = GENERATE(SweepOrder::Raster, SweepOrder::Serpentine);
    SceneSpec sp;
    sp.scene = scene;
    sp.order = order;
    sp.target_points = 4000;
    sp.dropout = 0.02;
    const SceneScan s = generate_scene_scan(sp);
    REQUIRE(s.points.size() > 3000);
    REQUIRE(s.path_id.size() == s.points.size());
    REQUIRE(s.segment_id.size() == s.points.size());
    std::size_t run = 1;
    for (std::size_t i = 1; i < s.points.size(); ++i) {
        const bool new_path = s.path_id[i] != s.path_id[i - 1];
        REQUIRE((s.path_id[i] == s.path_id[i - 1] || s.path_id[i] == s.path_id[i - 1] + 1));
        REQUIRE(
            (s.segment_id[i] == s.segment_id[i - 1] || s.segment_id[i] == s.segment_id[i - 1] + 1));
        if (new_path) {
            REQUIRE(run >= 2);
            REQUIRE(s.segment_id[i] == s.segment_id[i - 1] + 1);
            run = 0;
        }
        ++run;
        REQUIRE((s.inf[i] == 1) == (s.surface[i] == 0));
    }
    CHECK(s.segment_count() > s.path_count()); // dropouts interrupt sweeps
    CHECK(scene_truth_text(s) == scene_truth_text(generate_scene_scan(sp)));
}

TEST_CASE("generate_scene_scan: serpentine sweeps alternate their direction", "[synth]") {
    SceneSpec sp = quiet(Scene::TlsSphere, 3000);
    sp.order = SweepOrder::Serpentine;
    sp.dropout = 0;
    const SceneScan s = generate_scene_scan(sp);
    std::vector<int> dir(s.path_count(), 0);
    for (std::size_t i = 1; i < s.points.size(); ++i) {
        if (s.path_id[i] == s.path_id[i - 1]) {
            dir[s.path_id[i]] = s.points[i][2] > s.points[i - 1][2] ? 1 : -1;
        }
    }
    for (std::size_t k = 0; k + 1 < dir.size(); ++k) {
        REQUIRE(dir[k] == -dir[k + 1]);
    }
    CHECK(std::count(dir.begin(), dir.end(), 1) > 10);
}

TEST_CASE("generate_scene_scan: scanner position and orientation move the whole scene", "[synth]") {
    SceneSpec sp = quiet(Scene::TlsSphere, 2000);
    sp.position = {1000, -2000, 300};
    sp.yaw_deg = 30;
    sp.pitch_deg = 10;
    sp.distance = 12000;
    const SceneScan s = generate_scene_scan(sp);
    const double y = 30 * M_PI / 180, t = 10 * M_PI / 180;
    const V3 c{1000 + 12000 * std::cos(t) * std::cos(y), -2000 + 12000 * std::cos(t) * std::sin(y),
               300 + 12000 * std::sin(t)};
    REQUIRE(s.points.size() > 1000);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (s.surface[i] != 0) {
            REQUIRE(std::abs(v_norm(v_sub(s.points[i], c)) - 50) < 1e-6);
        }
    }
}

TEST_CASE("generate_scene_scan: truth curves lie on the scene and are seen", "[synth]") {
    const SceneScan s = generate_scene_scan(quiet(Scene::TlsPlaneBox, 5000));
    std::vector<std::string> labels;
    for (const Curve& c : s.creases) {
        labels.push_back(c.label);
        for (const auto& p : c.pts) {
            REQUIRE(s.scene.distance(p) < 1e-6);
        }
    }
    // the box's edge between its two visible sides, their feet, their top edges, the step
    for (const char* want :
         {"box-x+y", "box-x-z", "box+y-z", "box-x+z", "box+y+z", "step-foot", "step-edge"}) {
        CHECK(std::find(labels.begin(), labels.end(), want) != labels.end());
    }
    bool shadow = false, contour = false;
    for (const Curve& c : s.silhouette) {
        shadow = shadow || c.label == "box+x+y-shadow"; // the far vertical edge's shadow
        contour = contour || c.label == "box+x+y";
    }
    CHECK(shadow);
    CHECK(contour);

    const SceneScan ball = generate_scene_scan(quiet(Scene::TlsSphere, 2000));
    REQUIRE(ball.silhouette.size() == 1);
    CHECK(ball.silhouette[0].closed);
    for (const auto& p : ball.silhouette[0].pts) { // the beams graze the sphere there
        const V3 n = v_unit(v_sub(p, ball.scene.face(1).c));
        REQUIRE(std::abs(v_dot(n, v_unit(p))) < 1e-9);
    }
}

TEST_CASE("generate_scene_scan: range-blob has only object returns and an occlusion", "[synth]") {
    const SceneScan s = generate_scene_scan(quiet(Scene::RangeBlob, 5000));
    REQUIRE(s.points.size() > 4000);
    std::size_t on_box = 0, on_blob = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (s.surface[i] == 0) {
            continue;
        }
        REQUIRE(s.scene.distance(s.points[i]) < 1e-9);
        (s.scene.face(s.surface[i]).label.rfind("blob", 0) == 0 ? on_blob : on_box) += 1;
    }
    CHECK(on_box > on_blob);
    CHECK(on_blob > 300);
    bool shadow = false;
    for (const Curve& c : s.silhouette) {
        shadow = shadow || c.label == "blob-body-contour-shadow";
    }
    CHECK(shadow); // the blob hides part of the box
}

TEST_CASE("generate_scene_scan: bad specs are usage errors", "[synth]") {
    SceneSpec sp;
    sp.dropout = 1.5;
    CHECK_THROWS_AS(generate_scene_scan(sp), scanpath::UsageError);
    sp = SceneSpec{};
    sp.view = {0, 0, 0};
    sp.scene = Scene::RangeBlob;
    CHECK_THROWS_AS(generate_scene_scan(sp), scanpath::UsageError);
    sp = SceneSpec{};
    sp.step = 1e-9;
    CHECK_THROWS_AS(generate_scene_scan(sp), scanpath::UsageError);
    CHECK(parse_scene("tls-plane-box") == Scene::TlsPlaneBox);
    CHECK_THROWS_AS(parse_scene("box"), scanpath::UsageError);
}

TEST_CASE("generate_scene_scan: 3 to 15 m, 0.2 to 2 mm noise: counts near the target, noise "
          "along the beam",
          "[synth]") {
    const double distance = GENERATE(3000.0, 15000.0);
    const double sigma = GENERATE(0.2, 2.0);
    SceneSpec sp;
    sp.scene = Scene::TlsSphere;
    sp.distance = distance;
    sp.noise_range = sigma;
    sp.mixed = 0;
    sp.target_points = 4000;
    const SceneScan s = generate_scene_scan(sp);
    CHECK(static_cast<double>(s.points.size()) == Approx(4000).epsilon(0.15));
    // the range error of every return is its noise: about sigma, along the beam
    double sum2 = 0;
    for (const auto& p : s.points) {
        const V3 d = v_unit(p);
        const double t = ray_sphere_entry({0, 0, 0}, d, s.scene.face(1).c, 50);
        if (std::isinf(t)) { // the noise pushed a grazing return off the sphere's disc
            continue;
        }
        sum2 += (v_norm(p) - t) * (v_norm(p) - t);
    }
    CHECK(std::sqrt(sum2 / static_cast<double>(s.points.size())) == Approx(sigma).epsilon(0.1));
}
