// view_layout.hpp: what the three views of views.hpp share — the data box, the equal-scale
// page layout, the thinned polyline builder and its drawing, colours and labels, the mesh
// edges drawn by kind. Internal to lib/scanpath/plot/ (plan_view.cpp, profile_view.cpp,
// shaded_view.cpp).
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/types.hpp"
#include "scanpath/plot/svg.hpp"
#include "scanpath/plot/views.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace scanpath::plot {

constexpr double kMinStepPx = 0.4;

struct Box {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    void add(double x, double y) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    bool empty() const { return !(x1 >= x0); }
};

// Polyline point list builder with screen-space thinning.
class Poly {
public:
    void add(double x, double y, bool force) {
        if (!pts_.empty() && !force && std::hypot(x - lx_, y - ly_) < kMinStepPx) {
            pend_ = true;
            px_ = x;
            py_ = y;
            return;
        }
        emit(x, y);
    }
    void finish() {
        if (pend_)
            emit(px_, py_);
    }
    bool empty() const { return n_ == 0; }
    std::size_t size() const { return n_; }
    const std::string& str() const { return pts_; }
    void clear() {
        pts_.clear();
        n_ = 0;
        pend_ = false;
    }

private:
    void emit(double x, double y) {
        if (!pts_.empty())
            pts_ += ' ';
        plot::append_px(pts_, x);
        pts_ += ',';
        plot::append_px(pts_, y);
        lx_ = x;
        ly_ = y;
        pend_ = false;
        ++n_;
    }
    std::string pts_;
    double lx_ = 0, ly_ = 0, px_ = 0, py_ = 0;
    bool pend_ = false;
    std::size_t n_ = 0;
};

// Page layout for an equal-scale x–y view. Returns the frame; page size in w, h.
Frame equal_scale_frame(Box b, const ScanPlotOptions& opt, double right_margin, double& w,
                        double& h);

std::string units_label(const std::string& u);

void polyline(Svg& svg, const Poly& p, Rgb c, double w, const char* extra = "");

// The runs of a path's segments with the same ∞ state (a segment is ∞ when either end is), in
// order: f(first, last, inf) with point indices first < last; consecutive runs share a point.
template <class F> void for_each_inf_run(const std::vector<PathPoint>& P, F&& f) {
    std::size_t i = 0;
    while (i + 1 < P.size()) {
        const bool inf = P[i].inf || P[i + 1].inf;
        std::size_t j = i;
        while (j + 1 < P.size() && (P[j].inf || P[j + 1].inf) == inf)
            ++j;
        f(i, j, inf);
        i = j;
    }
}

Rgb feature_colour(FeatureKind k);

// The path's id: its attribute path=, else its ordinal.
long long path_id(const Path& p, std::size_t ordinal);

std::string count_text(std::size_t n, const char* what);

// Mesh edges on a frame, one <path> per style.
void draw_mesh_edges(Svg& svg, const MeshData& m, const Frame& f, bool untagged);

} // namespace scanpath::plot
