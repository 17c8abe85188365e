#include "scanpath/stages/mesh_info.hpp"

#include "scanpath/io/format_number.hpp"
#include "scanpath/mesh/edge_table.hpp"

namespace scanpath {

MeshInfo compute_mesh_info(const MeshData& m) {
    MeshInfo r;
    r.vertices = m.vertices.size();
    r.faces = m.faces.size();
    for (const auto& v : m.vertices) {
        r.inf_vertices += v.inf ? 1u : 0u;
        r.feature_upper += v.feature == FeatureKind::Upper ? 1u : 0u;
        r.feature_lower += v.feature == FeatureKind::Lower ? 1u : 0u;
        r.steiner_vertices += v.steiner ? 1u : 0u;
    }
    const auto et = mesh::build_edge_table(m);
    r.edges = et.edges.size();
    std::vector<unsigned char> tag(et.edges.size(), 0);
    for (const auto& e : m.edges) {
        const std::size_t i = et.find(e.a, e.b);
        if (i == et.edges.size()) {
            ++r.tagged_not_in_faces;
            continue;
        }
        if (tag[i])
            continue; // tagged twice: count once (first tag wins)
        tag[i] =
            static_cast<unsigned char>(e.kind == EdgeKind::Other ? 5 : static_cast<int>(e.kind));
        switch (e.kind) {
        case EdgeKind::Path:
            ++r.edges_path;
            break;
        case EdgeKind::Inf:
            ++r.edges_inf;
            break;
        case EdgeKind::Feature:
            ++r.edges_feature;
            break;
        case EdgeKind::Boundary:
            ++r.edges_boundary_tag;
            break;
        case EdgeKind::Other:
            break;
        }
    }
    r.edges_other = r.edges - r.edges_path - r.edges_inf - r.edges_feature - r.edges_boundary_tag;
    r.area = mesh::mesh_area(m);
    r.bbox = mesh::bounding_box(m);
    const auto b = mesh::boundary_loops(m, et);
    r.boundary_edges = b.boundary_edges;
    r.boundary_loops = b.loops.size();
    r.boundary_open_chains = b.open.size();
    r.boundary_length = b.loop_length;
    r.boundary_open_length = b.open_length;
    r.tac = mesh::mesh_tac(m, et);
    r.abn = mesh::abn_energy(m, et);
    r.defects = mesh::mesh_defects(m, et);
    r.euler = static_cast<long long>(r.vertices) - static_cast<long long>(r.edges) +
              static_cast<long long>(r.faces);
    return r;
}

namespace {

std::string num(double v) {
    return io::format_number(v);
}
std::string cnt(std::size_t v) {
    return std::to_string(v);
}

} // namespace

std::string mesh_info_text(const MeshInfo& r) {
    std::string s;
    auto line = [&](const char* k, const std::string& v) {
        s += k;
        s += ": ";
        s += v;
        s += '\n';
    };
    line("vertices", cnt(r.vertices) + " (inf " + cnt(r.inf_vertices) + ", feature upper " +
                         cnt(r.feature_upper) + ", lower " + cnt(r.feature_lower) + ", steiner " +
                         cnt(r.steiner_vertices) + ", isolated " +
                         cnt(r.defects.isolated_vertices) + ")");
    line("faces", cnt(r.faces));
    line("edges", cnt(r.edges) + " (path " + cnt(r.edges_path) + ", inf " + cnt(r.edges_inf) +
                      ", feature " + cnt(r.edges_feature) + ", boundary-tagged " +
                      cnt(r.edges_boundary_tag) + ", other " + cnt(r.edges_other) +
                      "; tagged edges in no face " + cnt(r.tagged_not_in_faces) + ")");
    line("area", num(r.area));
    if (r.bbox.empty)
        line("bbox", "empty");
    else
        line("bbox", "x " + num(r.bbox.lo.x) + " " + num(r.bbox.hi.x) + ", y " + num(r.bbox.lo.y) +
                         " " + num(r.bbox.hi.y) + ", z " + num(r.bbox.lo.z) + " " +
                         num(r.bbox.hi.z));
    line("boundary", cnt(r.boundary_loops) + " loops, length " + num(r.boundary_length) + " (" +
                         cnt(r.boundary_edges) + " boundary edges; open chains " +
                         cnt(r.boundary_open_chains) + ", length " + num(r.boundary_open_length) +
                         ")");
    line("tac", num(r.tac.total) + " (interior vertices " + cnt(r.tac.interior_vertices) + ", K+ " +
                    num(r.tac.k_plus) + ", K- " + num(r.tac.k_minus) + ")");
    line("abn", num(r.abn.total) + " (interior edges " + cnt(r.abn.interior_edges) +
                    "; untagged edges " + num(r.abn.untagged) + " over " +
                    cnt(r.abn.untagged_edges) + ")");
    line("defects", "degenerate faces " + cnt(r.defects.degenerate_faces) + ", duplicate faces " +
                        cnt(r.defects.duplicate_faces) + ", non-manifold edges " +
                        cnt(r.defects.non_manifold_edges) + ", non-manifold vertices " +
                        cnt(r.defects.non_manifold_vertices) + ", inconsistently oriented edges " +
                        cnt(r.defects.inconsistent_edges));
    line("components", cnt(r.defects.components));
    line("euler", std::to_string(r.euler));
    return s;
}

io::Json mesh_info_json(const MeshInfo& r) {
    using io::Json;
    Json j = Json::object();
    j["vertices"] = r.vertices;
    j["faces"] = r.faces;
    auto& v = j["vertex_flags"];
    v["inf"] = r.inf_vertices;
    v["feature_upper"] = r.feature_upper;
    v["feature_lower"] = r.feature_lower;
    v["steiner"] = r.steiner_vertices;
    v["isolated"] = r.defects.isolated_vertices;
    auto& e = j["edges"];
    e["total"] = r.edges;
    e["path"] = r.edges_path;
    e["inf"] = r.edges_inf;
    e["feature"] = r.edges_feature;
    e["boundary_tagged"] = r.edges_boundary_tag;
    e["other"] = r.edges_other;
    e["tagged_not_in_faces"] = r.tagged_not_in_faces;
    j["area"] = r.area;
    if (r.bbox.empty) {
        j["bbox"] = nullptr;
    } else {
        auto& b = j["bbox"];
        b["min"] = Json(Json::Array{Json(r.bbox.lo.x), Json(r.bbox.lo.y), Json(r.bbox.lo.z)});
        b["max"] = Json(Json::Array{Json(r.bbox.hi.x), Json(r.bbox.hi.y), Json(r.bbox.hi.z)});
    }
    auto& bd = j["boundary"];
    bd["edges"] = r.boundary_edges;
    bd["loops"] = r.boundary_loops;
    bd["length"] = r.boundary_length;
    bd["open_chains"] = r.boundary_open_chains;
    bd["open_length"] = r.boundary_open_length;
    auto& t = j["tac"];
    t["total"] = r.tac.total;
    t["k_plus"] = r.tac.k_plus;
    t["k_minus"] = r.tac.k_minus;
    t["interior_vertices"] = r.tac.interior_vertices;
    t["hull_vertices"] = r.tac.hull_vertices;
    if (r.tac.gave_up)
        t["high_valence_skipped"] = r.tac.gave_up;
    auto& a = j["abn"];
    a["total"] = r.abn.total;
    a["interior_edges"] = r.abn.interior_edges;
    a["untagged"] = r.abn.untagged;
    a["untagged_edges"] = r.abn.untagged_edges;
    auto& d = j["defects"];
    d["degenerate_faces"] = r.defects.degenerate_faces;
    d["repeated_index_faces"] = r.defects.repeated_index_faces;
    d["duplicate_faces"] = r.defects.duplicate_faces;
    d["non_manifold_edges"] = r.defects.non_manifold_edges;
    d["non_manifold_vertices"] = r.defects.non_manifold_vertices;
    d["inconsistent_edges"] = r.defects.inconsistent_edges;
    j["components"] = r.defects.components;
    j["euler"] = r.euler;
    return j;
}

} // namespace scanpath
