#include "scanpath/geom/profile_synth.hpp"

#include <cmath>

namespace scanpath::geom {

namespace {
constexpr double kDeg = 0.017453292519943295;
}

double ProfileRng::normal() {
    if (have_spare_) {
        have_spare_ = false;
        return spare_;
    }
    const double u = 1.0 - uniform01(); // (0, 1]
    const double v = uniform01();
    const double r = std::sqrt(-2.0 * std::log(u));
    const double t = 6.283185307179586 * v;
    spare_ = r * std::sin(t);
    have_spare_ = true;
    return r * std::cos(t);
}

const TestProfileTruth& test_profile_truth() {
    static const TestProfileTruth t = [] {
        TestProfileTruth r;
        r.creases = {{8, FeatureKind::Lower, 30},
                     {12, FeatureKind::Upper, 30},
                     {26, FeatureKind::Upper, 20},
                     {32, FeatureKind::Lower, 20}};
        r.flats = {{0, 8}, {12, 20}, {20, 26}, {32, 40}};
        return r;
    }();
    return t;
}

double test_profile_height(double x) {
    const double s1 = std::tan(30 * kDeg), s2 = std::tan(20 * kDeg);
    const double top = 4 * s1; // level after the first slope
    if (x < 8)
        return 0;
    if (x < 12)
        return (x - 8) * s1;
    if (x < 20)
        return top;
    if (x < 26)
        return top + 1;
    if (x < 32)
        return top + 1 - (x - 26) * s2;
    return top + 1 - 6 * s2;
}

Path make_test_profile(const TestProfileSpec& s, std::vector<double>* truth_z,
                       std::vector<double>* truth_x) {
    Path p;
    p.attrs.emplace_back("path", "0");
    ProfileRng rng(s.seed);
    const double len = test_profile_truth().length;
    if (truth_z)
        truth_z->clear();
    if (truth_x)
        truth_x->clear();
    for (std::size_t k = 0;; ++k) {
        double x = s.x0 + static_cast<double>(k) * s.spacing;
        if (x > len + 1e-9)
            break;
        if (s.jitter > 0 && k > 0)
            x += s.spacing * s.jitter * (2 * rng.uniform01() - 1);
        PathPoint q;
        const double z = test_profile_height(x);
        q.x = x + (s.noise_xy > 0 ? s.noise_xy * rng.normal() : 0.0);
        q.y = s.y + (s.noise_xy > 0 ? s.noise_xy * rng.normal() : 0.0);
        q.z = z + (s.noise_z > 0 ? s.noise_z * rng.normal() : 0.0);
        p.points.push_back(q);
        if (truth_z)
            truth_z->push_back(z);
        if (truth_x)
            truth_x->push_back(x);
    }
    return p;
}

} // namespace scanpath::geom
