// The exact fallbacks of predicates.hpp, through CGAL's filtered exact predicates.
#include "scanpath/geom/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace scanpath::geom {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy) {
    const auto o = CGAL::orientation(K::Point_2(ax, ay), K::Point_2(bx, by), K::Point_2(cx, cy));
    return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

int incircle_exact(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                   double dy) {
    const auto s = CGAL::side_of_oriented_circle(K::Point_2(ax, ay), K::Point_2(bx, by),
                                                 K::Point_2(cx, cy), K::Point_2(dx, dy));
    return s == CGAL::ON_POSITIVE_SIDE ? 1 : s == CGAL::ON_NEGATIVE_SIDE ? -1 : 0;
}

} // namespace scanpath::geom
