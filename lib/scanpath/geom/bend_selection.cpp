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
    // one feature for the piece [b, e) of kind k: the point of largest fv
    auto select = [&](std::size_t b, std::size_t e, FeatureKind k, std::size_t ib, std::size_t ie) {
        double zu = pts[b].z;
        for (std::size_t j = b; j < e; ++j)
            zu = k == FeatureKind::Upper ? std::max(zu, pts[j].z) : std::min(zu, pts[j].z);
        BendFeature f;
        f.kind = k;
        f.begin = ib;
        f.end = ie;
        bool first = true;
        for (std::size_t j = b; j < e; ++j) {
            const double dz = pts[j].z - zu;
            const double fv = P.xi * std::fabs(v.nv(j)) + (1 - P.xi) * std::exp(-zr * dz * dz);
            if (first || fv > f.fv) {
                f.fv = fv;
                f.index = j;
                first = false;
            }
        }
        out.push_back(f);
    };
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
        const std::vector<double>& own = k == FeatureKind::Upper ? v.v_up : v.v_low;
        bool strong = false;
        for (std::size_t j = i; j < e && own.size() == n; ++j)
            strong = strong || own[j] >= P.split_level;
        if (P.split_gap <= 0 || !strong || own.size() != n) {
            select(i, e, k, i, e); // [A]: one feature per interval
        } else {
            // pieces: maximal runs not containing split_gap consecutive weak points; pieces
            // without a strong point are flanks and give no feature
            std::size_t b = i;
            while (b < e) {
                while (b < e && own[b] < P.split_level)
                    ++b; // skip leading weak points (flank)
                if (b >= e)
                    break;
                std::size_t j = b, last_strong = b;
                int weak = 0;
                for (; j < e; ++j) {
                    if (own[j] >= P.split_level) {
                        last_strong = j;
                        weak = 0;
                    } else if (++weak >= P.split_gap) {
                        break;
                    }
                }
                select(b, last_strong + 1, k, i, e);
                b = last_strong + 1;
            }
        }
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
