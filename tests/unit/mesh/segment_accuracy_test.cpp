// Acceptance 1 and 2 of issue 8 on generated two-part meshes (tests/support/two_part_mesh).
#include "scanpath/stages/mesh_segment.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "support/two_part_mesh.hpp"

using namespace scanpath;
using testing::P3;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<mesh::Vec3d> picks(const testing::TwoPartSpec& s, std::vector<double> degrees) {
    std::vector<mesh::Vec3d> out;
    for (double d : degrees)
        out.push_back(testing::interface_point(s, d * kPi / 180));
    return out;
}

struct Outcome {
    double accuracy, distance_edges, mean_edge;
    MeshSegmentResult res;
};

Outcome run(const testing::TwoPartMesh& tp, const std::vector<mesh::Vec3d>& cps,
            const MeshSegmentOptions& opt) {
    Outcome o{0, 0, 0, segment_mesh(tp.mesh, cps, opt)};
    o.accuracy = testing::agreement(o.res.part, tp.truth);
    o.mean_edge = testing::mean_edge_length(tp.mesh);
    o.distance_edges =
        testing::mean_distance_to(o.res.path_points, tp.interface, o.mean_edge / 10) / o.mean_edge;
    return o;
}

} // namespace

TEST_CASE("segment_mesh: open wavy crevice and a closed loop through 4 points", "[mesh][segment]") {
    testing::TwoPartSpec s;
    s.seed = GENERATE(1u, 2u);
    const auto tp = testing::make_two_part_mesh(s);
    MeshSegmentOptions opt;
    opt.closed = true;
    const auto o = run(tp, picks(tp.spec, {10, 100, 190, 280}), opt);
    INFO("accuracy " << o.accuracy << " distance/edge " << o.distance_edges << " cut faces "
                     << o.res.labels.cut_faces << " regions " << o.res.labels.components);
    CHECK(o.accuracy >= 0.98);
    CHECK(o.distance_edges <= 0.5);
    CHECK(o.res.labels.graph_cut == 0); // the loop separates on its own
}

TEST_CASE("segment_mesh: open path and the graph cut closes the rest", "[mesh][segment]") {
    testing::TwoPartSpec s;
    s.seed = GENERATE(1u, 2u);
    const auto tp = testing::make_two_part_mesh(s);
    MeshSegmentOptions opt;
    SECTION("capacity = length (SPEC)") {
        opt.labels.capacity = mesh::CutCapacity::Length;
    }
    SECTION("capacity = cost follows the crevice") {
        opt.labels.capacity = mesh::CutCapacity::Cost;
    }
    const auto o = run(tp, picks(tp.spec, {0, 70, 140, 210, 280}), opt);
    INFO("accuracy " << o.accuracy << " distance/edge " << o.distance_edges);
    CHECK(o.res.labels.graph_cut == 1);
    CHECK(o.accuracy >= (opt.labels.capacity == mesh::CutCapacity::Cost ? 0.995 : 0.98));
    CHECK(o.distance_edges <= 0.5);
}

TEST_CASE("segment_mesh: partly closed crevice needs the graph cut", "[mesh][segment]") {
    testing::TwoPartSpec s;
    s.seed = GENERATE(1u, 3u);
    s.closed_from = 290 * kPi / 180; // closed over 290°..340°
    s.closed_to = 340 * kPi / 180;
    const auto tp = testing::make_two_part_mesh(s);
    MeshSegmentOptions opt;
    const auto o = run(tp, picks(s, {345, 60, 140, 210, 285}), opt);
    INFO("accuracy " << o.accuracy << " distance/edge " << o.distance_edges << " flow "
                     << o.res.labels.flow);
    CHECK(o.res.labels.graph_cut == 1);
    CHECK(o.accuracy >= 0.98);
    CHECK(o.distance_edges <= 0.5);
}

TEST_CASE("segment_mesh: even edge partition beats vertex Dijkstra", "[mesh][segment]") {
    testing::TwoPartSpec s;
    s.seed = GENERATE(1u, 2u, 3u);
    const auto tp = testing::make_two_part_mesh(s);
    const auto cps = picks(tp.spec, {10, 100, 190, 280});
    MeshSegmentOptions opt;
    opt.closed = true;
    const auto part = run(tp, cps, opt);
    opt.edge_partition = false;
    const auto plain = run(tp, cps, opt);
    INFO("partition " << part.distance_edges << " plain " << plain.distance_edges << " accuracy "
                      << part.accuracy << " vs " << plain.accuracy);
    CHECK(part.distance_edges < plain.distance_edges);
    CHECK(part.distance_edges < 0.9 * plain.distance_edges);
    CHECK(part.accuracy >= plain.accuracy);
}
