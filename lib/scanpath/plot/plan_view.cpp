#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/mesh/edge_table.hpp"
#include "scanpath/plot/view_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace scanpath::plot {

std::string plot_top(const std::vector<Path>& paths, const StreamHeader& header,
                     const MeshData* mesh, const ScanPlotOptions& opt) {
    (void)header;
    Box b;
    std::size_t npts = 0, nup = 0, nlo = 0, ninf = 0;
    for (const auto& p : paths)
        for (const auto& q : p.points) {
            b.add(q.x, q.y);
            ++npts;
            nup += q.feature == FeatureKind::Upper;
            nlo += q.feature == FeatureKind::Lower;
            ninf += q.inf;
        }
    if (mesh)
        for (const auto& v : mesh->vertices)
            b.add(v.x, v.y);
    double W = 0, H = 0;
    const Frame f = equal_scale_frame(b, opt, 24, W, H);
    std::string title = opt.title.empty() ? "Top view" : opt.title;
    std::string sub = count_text(paths.size(), "paths") + ", " + count_text(npts, "points") +
                      ", features " + std::to_string(nup) + " upper / " + std::to_string(nlo) +
                      " lower";
    if (ninf)
        sub += ", " + count_text(ninf, "∞-points");
    if (mesh)
        sub += "; mesh " + count_text(mesh->vertices.size(), "vertices") + ", " +
               count_text(mesh->faces.size(), "triangles");
    Svg svg(W, H, title);
    svg.text(f.left, 18, title, 14, "start", "font-weight=\"bold\"");
    svg.text(f.left, 34, sub, 11, "start", "fill=\"#444444\"");
    std::vector<Svg::Entry> leg;
    if (!paths.empty())
        leg.push_back({plot::path_colour(0), "path"});
    if (ninf)
        leg.push_back({plot::kInf, "∞-part"});
    if (nup)
        leg.push_back({plot::kUpper, "upper feature", true});
    if (nlo)
        leg.push_back({plot::kLower, "lower feature", true});
    if (mesh) {
        leg.push_back({Rgb{190, 190, 190}, "mesh edge"});
        leg.push_back({Rgb{17, 17, 17}, "boundary"});
    }
    svg.legend(f.left, 50, leg);
    const std::string u = units_label(opt.units);
    svg.axes(f, opt.axis_names[0] + " [" + u + "]", opt.axis_names[1] + " [" + u + "]");
    if (mesh) {
        svg.open_group("class=\"mesh\"");
        draw_mesh_edges(svg, *mesh, f, true);
        svg.close_group();
    }
    svg.open_group("class=\"paths\"");
    Poly poly;
    for (std::size_t pi = 0; pi < paths.size(); ++pi) {
        const auto& P = paths[pi].points;
        const Rgb colour = plot::path_colour(pi);
        if (P.size() == 1) {
            svg.circle(f.sx(P[0].x), f.sy(P[0].y), 1.2, P[0].inf ? plot::kInf : colour);
            continue;
        }
        plot::for_each_inf_run(P, [&](std::size_t i, std::size_t j, bool inf) {
            poly.clear();
            for (std::size_t k = i; k <= j; ++k)
                poly.add(f.sx(P[k].x), f.sy(P[k].y), k == i || k == j);
            poly.finish();
            polyline(svg, poly, inf ? plot::kInf : colour, inf ? 0.9 : 1.2);
        });
    }
    svg.close_group();
    svg.open_group("class=\"features\" stroke=\"#ffffff\" stroke-width=\"0.5\"");
    for (const auto& p : paths)
        for (const auto& q : p.points)
            if (q.feature != FeatureKind::None)
                svg.circle(f.sx(q.x), f.sy(q.y), 2.6, feature_colour(q.feature));
    svg.close_group();
    svg.scale_bar(f, u);
    return svg.finish();
}

} // namespace scanpath::plot
