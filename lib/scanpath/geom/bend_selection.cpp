#include "scanpath/geom/bend_selection.hpp"

#include <cmath>

namespace scanpath::geom {

std::vector<BendFeature> select_bends(const std::vector<PathPoint>& pts, const BendValuations& v,
                                      const BendParams& P) {
    std::vector<BendFeature> out;
    const std::size_t n = pts.size();
    if (v.nv_up.size() != n)
        return out;
    auto kind_of = [&](std::size_t i) {
        if (pts[i].inf)
            return FeatureKind::None;
        const double s = v.nv(i);
        if (std::fabs(s) < P.threshold || s == 0)
            return FeatureKind::None;
        return s > 0 ? FeatureKind::Upper : FeatureKind::Lower;
    };
    const double zr = P.z_rate * P.mm_per_unit * P.mm_per_unit;
    std::size_t i = 0;
    while (i < n) {
        const FeatureKind k = kind_of(i);
        if (k == FeatureKind::None) {
            ++i;
            continue;
        }
        std::size_t e = i + 1;
        while (e < n && kind_of(e) == k)
            ++e;
        double zu = pts[i].z;
        for (std::size_t j = i; j < e; ++j)
            zu = k == FeatureKind::Upper ? std::max(zu, pts[j].z) : std::min(zu, pts[j].z);
        BendFeature f;
        f.kind = k;
        f.begin = i;
        f.end = e;
        bool first = true;
        for (std::size_t j = i; j < e; ++j) {
            const double dz = pts[j].z - zu;
            const double fv = P.xi * std::fabs(v.nv(j)) + (1 - P.xi) * std::exp(-zr * dz * dz);
            if (first || fv > f.fv) {
                f.fv = fv;
                f.index = j;
                first = false;
            }
        }
        out.push_back(f);
        i = e;
    }
    return out;
}

void detect_bends(std::vector<PathPoint>& pts, const BendParams& P, BendValuations& vals) {
    bend_valuations(pts, P, vals);
    for (auto& p : pts) {
        p.feature = FeatureKind::None;
        p.value = 0;
    }
    for (const auto& f : select_bends(pts, vals, P)) {
        pts[f.index].feature = f.kind;
        pts[f.index].value = f.fv;
    }
}

} // namespace scanpath::geom
