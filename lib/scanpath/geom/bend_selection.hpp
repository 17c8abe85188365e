// bend_selection.hpp: selection of sharp feature points from the reinforced valuations
// (SPEC §4 step 6, [A] §4).
//
// A selection interval is a maximal run of consecutive non-∞ points of one kind (their stronger
// channel) whose nv ≥ t. Within it the point maximising
//     fv_i = ξ · nv_i + (1 − ξ) · exp(−0.693 (z_i − z_u)²)     (z in mm)
// is the feature point, p_u the interval's highest point for an upper bend, its lowest for a
// lower bend. Ties go to the first point.
//
// Going beyond [A] (split_gap > 0, default 2): [A] picks one point per interval, so two sharp
// bends of one kind closer than about 2 mm (a 1 mm chamfer, an eave next to a hip) share one
// interval and one of them is lost. An interval that holds points with an own valuation
// v ≥ split_level (0.25) is cut wherever split_gap consecutive points have v below it; each
// piece from its first to its last such strong point gives a feature point, the weak flanks
// none. An interval without any strong point (a bend smeared over many points, reinforcement
// only) keeps [A]'s single choice. split_gap = 0 is [A] exactly.
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/geom/bend_valuation.hpp"

#include <vector>

namespace scanpath::geom {

struct BendFeature {
    std::size_t index = 0;
    FeatureKind kind = FeatureKind::None;
    double fv = 0;
    std::size_t begin = 0, end = 0; // the selection interval [begin, end)
};

// select_bends: step 6.
// Input:   pts and their valuations (bend_valuations), params (threshold, xi, z_rate,
//          mm_per_unit)
// Output:  the feature points in path order
// Cost:    O(n)
std::vector<BendFeature> select_bends(const std::vector<PathPoint>& pts, const BendValuations& v,
                                      const BendParams& params);

// detect_bends: bend_valuations + select_bends, writing feature/value into the points (all
// other points get kind None and value 0). `vals` receives the valuations.
void detect_bends(std::vector<PathPoint>& pts, const BendParams& params, BendValuations& vals);

} // namespace scanpath::geom
