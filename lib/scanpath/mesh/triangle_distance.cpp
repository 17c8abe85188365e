#include "scanpath/mesh/triangle_distance.hpp"

namespace scanpath::mesh {

V3 closest_point_on_triangle(V3 p, V3 a, V3 b, V3 c) {
    const V3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0)
        return a; // vertex region a
    const V3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3)
        return b; // vertex region b
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double den = d1 - d3;
        return den > 0 ? a + (d1 / den) * ab : a; // edge ab
    }
    const V3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6)
        return c; // vertex region c
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double den = d2 - d6;
        return den > 0 ? a + (d2 / den) * ac : a; // edge ac
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double den = (d4 - d3) + (d5 - d6);
        return den > 0 ? b + ((d4 - d3) / den) * (c - b) : b; // edge bc
    }
    const double sum = va + vb + vc;
    if (!(sum > 0)) {
        // Degenerate (collinear) triangle that reached the face case: take the best edge.
        V3 best = a;
        double bd = dot(p - a, p - a);
        const V3 e[3][2] = {{a, b}, {b, c}, {c, a}};
        for (const auto& s : e) {
            const V3 d = s[1] - s[0];
            const double l2 = dot(d, d);
            double t = l2 > 0 ? dot(p - s[0], d) / l2 : 0;
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            const V3 q = s[0] + t * d;
            const double qd = dot(p - q, p - q);
            if (qd < bd) {
                bd = qd;
                best = q;
            }
        }
        return best;
    }
    const double v = vb / sum, w = vc / sum;
    return a + v * ab + w * ac; // face interior
}

} // namespace scanpath::mesh
