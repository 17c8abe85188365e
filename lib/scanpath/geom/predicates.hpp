// predicates.hpp: exact 2D orientation and in-circle tests.
//
// orient2d(a, b, c) > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 collinear.
// incircle(a, b, c, d) > 0 when d lies inside the circle through a, b, c (a, b, c ccw).
// Both are exact for all finite doubles: a floating-point evaluation with a static error
// bound (Shewchuk's stage-A bound) answers almost every call; the rest go to CGAL's exact
// filtered predicates (Epick), compiled in predicates.cpp only.
// Cost: O(1); the exact path is rare on real data.
#pragma once

#include <cmath>

namespace scanpath::geom {

int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy);
int incircle_exact(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                   double dy);

inline int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
    const double detleft = (ax - cx) * (by - cy);
    const double detright = (ay - cy) * (bx - cx);
    const double det = detleft - detright;
    constexpr double kEps = 1.1102230246251565e-16; // 2^-53
    constexpr double kBound = (3.0 + 16.0 * kEps) * kEps;
    const double errbound = kBound * (std::fabs(detleft) + std::fabs(detright));
    if (det > errbound)
        return 1;
    if (-det > errbound)
        return -1;
    return orient2d_exact(ax, ay, bx, by, cx, cy);
}

inline int incircle(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                    double dy) {
    const double adx = ax - dx, bdx = bx - dx, cdx = cx - dx;
    const double ady = ay - dy, bdy = by - dy, cdy = cy - dy;
    const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    const double alift = adx * adx + ady * ady;
    const double cdxady = cdx * ady, adxcdy = adx * cdy;
    const double blift = bdx * bdx + bdy * bdy;
    const double adxbdy = adx * bdy, bdxady = bdx * ady;
    const double clift = cdx * cdx + cdy * cdy;
    const double det =
        alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                             (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                             (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
    constexpr double kEps = 1.1102230246251565e-16;
    constexpr double kBound = (10.0 + 96.0 * kEps) * kEps;
    const double errbound = kBound * permanent;
    if (det > errbound)
        return 1;
    if (-det > errbound)
        return -1;
    return incircle_exact(ax, ay, bx, by, cx, cy, dx, dy);
}

} // namespace scanpath::geom
