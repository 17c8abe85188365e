// Issue 17 item 5: mesh-segment's defaults (curvature weight from the mesh, cost capacity, seed
// levels from the path) on generated jaws and teeth (synth/jaws.hpp), with the figures of
// docs/mesh-segment.md. The full-size cases are [slow].
#include "scanpath/mesh/segment_eval.hpp"
#include "scanpath/stages/mesh_segment.hpp"
#include "scanpath/synth/jaws.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;

namespace {

struct Figures {
    mesh::SegmentEvaluation ev;
    MeshSegmentResult res;
};

Figures run(const synth::JawsMesh& j, const std::vector<synth::P3>& cps, bool closed,
            MeshSegmentOptions opt, double near = 1) {
    opt.closed = closed;
    Figures f;
    f.res = segment_mesh(j.mesh, std::vector<mesh::Vec3d>(cps.begin(), cps.end()), opt);
    f.ev = mesh::evaluate_segmentation(
        j.mesh, f.res.part, j.truth,
        std::vector<synth::P3>(f.res.path_points.begin(), f.res.path_points.end()), j.interface,
        near, f.res.mean_edge_length);
    return f;
}

// The defaults before issue 17: β = 4, capacity = length, seeds by height only.
MeshSegmentOptions old_defaults() {
    MeshSegmentOptions o;
    o.curvature_weight = 4;
    o.labels.capacity = mesh::CutCapacity::Length;
    o.labels.seeds = mesh::SeedMode::Height;
    return o;
}

std::vector<synth::P3> teeth_picks(const synth::JawsSpec& s) {
    return synth::jaws_control_points(s, 10, 0.9, 4.6); // open, past two of three contacts
}

void scale(synth::JawsMesh& j, std::vector<synth::P3>& cps, double f) {
    for (auto& v : j.mesh.vertices) {
        v.x *= f;
        v.y *= f;
        v.z *= f;
    }
    for (auto* line : {&j.interface, &cps})
        for (auto& p : *line)
            for (auto& x : p)
                x *= f;
}

} // namespace

TEST_CASE("segment_mesh defaults: interlocking jaws, 60k faces", "[mesh][segment]") {
    const auto j = synth::make_jaws(synth::interlocking_jaws_spec(60000, 1));
    const auto cps = synth::jaws_control_points(j.spec, 8);
    const auto now = run(j, cps, true, MeshSegmentOptions{});
    const auto before = run(j, cps, true, old_defaults());
    INFO("near " << now.ev.near_right_fraction() << " (before " << before.ev.near_right_fraction()
                 << "), path " << now.ev.path_deviation_edges << " edges (before "
                 << before.ev.path_deviation_edges << "), weight " << now.res.curvature_weight);
    CHECK(now.ev.near_right_fraction() >= 0.97);
    CHECK(now.ev.path_deviation_edges <= 0.4);
    CHECK(now.ev.near_right_fraction() > before.ev.near_right_fraction() + 0.03);
    CHECK(now.res.curvature_weight > 4);
    CHECK(now.res.curvature_reference > 0);
}

TEST_CASE("segment_mesh defaults: the same cut when the jaws are scaled", "[mesh][segment]") {
    auto j = synth::make_jaws(synth::interlocking_jaws_spec(20000, 2));
    auto cps = synth::jaws_control_points(j.spec, 8);
    const auto one = run(j, cps, true, MeshSegmentOptions{});
    scale(j, cps, 25.4);
    const auto inch = run(j, cps, true, MeshSegmentOptions{}, 25.4);
    CHECK(inch.res.curvature_weight == Approx(one.res.curvature_weight).epsilon(1e-9));
    std::size_t same = 0;
    for (std::size_t f = 0; f < one.res.part.size(); ++f)
        same += one.res.part[f] == inch.res.part[f];
    CHECK(static_cast<double>(same) / static_cast<double>(one.res.part.size()) >= 0.999);
    CHECK(inch.ev.path_deviation_edges == Approx(one.ev.path_deviation_edges).margin(0.02));
}

TEST_CASE("segment_mesh defaults: fused teeth, open path, 100k faces", "[mesh][segment]") {
    const auto j = synth::make_jaws(synth::fused_teeth_spec(100000, 1));
    const auto cps = teeth_picks(j.spec);
    const auto now = run(j, cps, false, MeshSegmentOptions{});
    const auto before = run(j, cps, false, old_defaults());
    INFO("area " << now.ev.right_fraction() << " (before " << before.ev.right_fraction()
                 << "), near " << now.ev.near_right_fraction() << " (before "
                 << before.ev.near_right_fraction() << ")");
    CHECK(now.res.labels.graph_cut >= 1); // the open path leaves the graph cut a contact
    CHECK(now.ev.right_fraction() >= 0.99);
    CHECK(now.ev.near_right_fraction() >= 0.95);
    CHECK(now.ev.right_fraction() > before.ev.right_fraction());
}

TEST_CASE("segment_mesh defaults: issue 17 targets at full size", "[mesh][segment][slow]") {
    SECTION("jaws, 120k and 480k faces: near >= 0.98, path <= 0.5 mean edges") {
        const std::size_t faces = GENERATE(120000u, 480000u);
        const auto j = synth::make_jaws(synth::interlocking_jaws_spec(faces, 1));
        const auto f = run(j, synth::jaws_control_points(j.spec, 8), true, MeshSegmentOptions{});
        INFO(faces << " faces: near " << f.ev.near_right_fraction() << ", path "
                   << f.ev.path_deviation_edges);
        CHECK(f.ev.near_right_fraction() >= 0.98);
        CHECK(f.ev.path_deviation_edges <= 0.5);
    }
    SECTION("teeth, 300k faces: >= 0.99 overall, >= 0.95 within 1 mm") {
        const auto j = synth::make_jaws(synth::fused_teeth_spec(300000, 1));
        const auto f = run(j, teeth_picks(j.spec), false, MeshSegmentOptions{});
        INFO("area " << f.ev.right_fraction() << ", near " << f.ev.near_right_fraction());
        CHECK(f.ev.right_fraction() >= 0.99);
        CHECK(f.ev.near_right_fraction() >= 0.95);
    }
}
