#include "scanpath/fit/bspline.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::fit {

std::vector<double> uniform_knots(int n, int p) {
    SCANPATH_ASSERT(p >= 1 && n >= p + 1, "uniform_knots: need n >= p + 1");
    std::vector<double> k(static_cast<std::size_t>(n + p + 1), 0.0);
    const int inner = n - p - 1;
    for (int i = 1; i <= inner; ++i)
        k[static_cast<std::size_t>(p + i)] = static_cast<double>(i) / static_cast<double>(n - p);
    for (int i = 0; i <= p; ++i)
        k[static_cast<std::size_t>(n + i)] = 1.0;
    return k;
}

bool valid_knots(const std::vector<double>& k, int n, int p) {
    if (p < 1 || n < p + 1 || k.size() != static_cast<std::size_t>(n + p + 1))
        return false;
    for (int i = 0; i <= p; ++i)
        if (k[static_cast<std::size_t>(i)] != 0.0 || k[static_cast<std::size_t>(n + i)] != 1.0)
            return false;
    int run = 1;
    for (int i = p + 1; i < n; ++i) {
        const double a = k[static_cast<std::size_t>(i - 1)], b = k[static_cast<std::size_t>(i)];
        if (!(b >= a) || !(b > 0.0 && b < 1.0))
            return false;
        run = (b == a && i > p + 1) ? run + 1 : 1;
        if (run > p)
            return false;
    }
    return true;
}

int find_span(const std::vector<double>& k, int n, int p, double u) {
    u = std::clamp(u, 0.0, 1.0);
    if (u >= k[static_cast<std::size_t>(n)])
        return n - 1;
    // the last s in [p, n − 1] with k[s] <= u
    const auto first = k.begin() + p + 1, last = k.begin() + n;
    const auto it = std::upper_bound(first, last, u);
    return static_cast<int>(it - k.begin()) - 1;
}

void basis_derivs(const std::vector<double>& k, int p, int span, double u, int d,
                  std::array<BasisRow, 3>& out) {
    SCANPATH_ASSERT(p <= kMaxDegree && d <= 2, "basis_derivs: degree or order too high");
    // The NURBS Book A2.3: ndu holds the basis functions (upper triangle) and the knot
    // differences (lower triangle).
    double ndu[kMaxDegree + 1][kMaxDegree + 1];
    double left[kMaxDegree + 1], right[kMaxDegree + 1];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - k[static_cast<std::size_t>(span + 1 - j)];
        right[j] = k[static_cast<std::size_t>(span + j)] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double t = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * t;
            saved = left[j - r] * t;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j)
        out[0][static_cast<std::size_t>(j)] = ndu[j][p];
    double a[2][kMaxDegree + 1];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int kk = 1; kk <= d; ++kk) {
            double dd = 0.0;
            const int rk = r - kk, pk = p - kk;
            if (r >= kk) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                dd = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? kk - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                dd += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][kk] = -a[s1][kk - 1] / ndu[pk + 1][r];
                dd += a[s2][kk] * ndu[r][pk];
            }
            out[static_cast<std::size_t>(kk)][static_cast<std::size_t>(r)] = dd;
            std::swap(s1, s2);
        }
    }
    double f = p;
    for (int kk = 1; kk <= d; ++kk) {
        for (int j = 0; j <= p; ++j)
            out[static_cast<std::size_t>(kk)][static_cast<std::size_t>(j)] *= f;
        f *= p - kk;
    }
}

bool Surface::rational() const {
    return std::any_of(w.begin(), w.end(), [&](double x) { return x != w.front(); });
}

namespace {

// Homogeneous sums A = Σ N N w P and W = Σ N N w for the derivative orders (a, b), a + b ≤ 2.
struct Homogeneous {
    Vec3 a[3][3];
    double w[3][3] = {};
};

Homogeneous homogeneous_derivs(const Surface& s, double u, double v, int d) {
    const int su = find_span(s.U, s.n, s.p, u), sv = find_span(s.V, s.m, s.q, v);
    std::array<BasisRow, 3> nu{}, nv{};
    basis_derivs(s.U, s.p, su, std::clamp(u, 0.0, 1.0), d, nu);
    basis_derivs(s.V, s.q, sv, std::clamp(v, 0.0, 1.0), d, nv);
    Homogeneous h;
    for (int r = 0; r <= s.p; ++r) {
        const std::size_t i = static_cast<std::size_t>(su - s.p + r);
        for (int c = 0; c <= s.q; ++c) {
            const std::size_t idx =
                i * static_cast<std::size_t>(s.m) + static_cast<std::size_t>(sv - s.q + c);
            const double wij = s.w[idx];
            const Vec3 pw = wij * s.ctrl[idx];
            for (int a = 0; a <= d; ++a)
                for (int b = 0; a + b <= d; ++b) {
                    const double f = nu[static_cast<std::size_t>(a)][static_cast<std::size_t>(r)] *
                                     nv[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)];
                    h.a[a][b] = h.a[a][b] + f * pw;
                    h.w[a][b] += f * wij;
                }
        }
    }
    return h;
}

} // namespace

Vec3 evaluate(const Surface& s, double u, double v) {
    const Homogeneous h = homogeneous_derivs(s, u, v, 0);
    return (1.0 / h.w[0][0]) * h.a[0][0];
}

SurfacePoint evaluate_derivs(const Surface& s, double u, double v) {
    const Homogeneous h = homogeneous_derivs(s, u, v, 2);
    // The NURBS Book A4.4 (the rational derivatives from the homogeneous ones), d = 2.
    Vec3 sk[3][3];
    for (int a = 0; a <= 2; ++a)
        for (int b = 0; a + b <= 2; ++b) {
            Vec3 t = h.a[a][b];
            for (int j = 1; j <= b; ++j)
                t = t - (b == 2 && j == 1 ? 2.0 : 1.0) * h.w[0][j] * sk[a][b - j];
            for (int i = 1; i <= a; ++i) {
                t = t - (a == 2 && i == 1 ? 2.0 : 1.0) * h.w[i][0] * sk[a - i][b];
                Vec3 t2{};
                for (int j = 1; j <= b; ++j)
                    t2 = t2 + (b == 2 && j == 1 ? 2.0 : 1.0) * h.w[i][j] * sk[a - i][b - j];
                t = t - (a == 2 && i == 1 ? 2.0 : 1.0) * t2;
            }
            sk[a][b] = (1.0 / h.w[0][0]) * t;
        }
    return {sk[0][0], sk[1][0], sk[0][1], sk[2][0], sk[1][1], sk[0][2]};
}

} // namespace scanpath::fit
