#include "scanpath/fit/lsq_fit.hpp"

#include "scanpath/core/errors.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>

namespace scanpath::fit {

double greville(const std::vector<double>& k, int p, int i) {
    double s = 0;
    for (int r = 1; r <= p; ++r)
        s += k[static_cast<std::size_t>(i + r)];
    return s / p;
}

Surface make_frame(int p, int q, std::vector<double> U, std::vector<double> V,
                   std::vector<double> w, const Domain& dom) {
    Surface s;
    s.p = p;
    s.q = q;
    s.n = static_cast<int>(U.size()) - p - 1;
    s.m = static_cast<int>(V.size()) - q - 1;
    SCANPATH_ASSERT(valid_knots(U, s.n, p) && valid_knots(V, s.m, q), "make_frame: bad knots");
    s.U = std::move(U);
    s.V = std::move(V);
    const std::size_t nm = static_cast<std::size_t>(s.n) * static_cast<std::size_t>(s.m);
    s.w = w.empty() ? std::vector<double>(nm, 1.0) : std::move(w);
    SCANPATH_ASSERT(s.w.size() == nm, "make_frame: weight count");
    s.ctrl.resize(nm);
    for (int i = 0; i < s.n; ++i)
        for (int j = 0; j < s.m; ++j)
            s.ctrl[static_cast<std::size_t>(i * s.m + j)] = {dom.x(greville(s.U, p, i)),
                                                             dom.y(greville(s.V, q, j)), 0.0};
    return s;
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

// AᵀA in band form (each unknown's (2p+1)(2q+1) neighbours) and Aᵀz.
struct NormalBand {
    int n, m, p, q;
    std::vector<double> band, rhs;
    std::vector<std::uint8_t> touched;
    std::size_t width() const { return static_cast<std::size_t>((2 * p + 1) * (2 * q + 1)); }
};

NormalBand accumulate_normal(const Surface& s, const std::vector<std::array<double, 2>>& uv,
                             const std::vector<double>& z, const std::vector<double>& rw) {
    const std::size_t nm = static_cast<std::size_t>(s.n) * static_cast<std::size_t>(s.m);
    NormalBand nb{
        s.n, s.m, s.p, s.q, {}, std::vector<double>(nm, 0.0), std::vector<std::uint8_t>(nm, 0)};
    nb.band.assign(nm * nb.width(), 0.0);
    std::array<BasisRow, 3> nu{}, nv{};
    std::vector<double> r(static_cast<std::size_t>((s.p + 1) * (s.q + 1)));
    for (std::size_t k = 0; k < uv.size(); ++k) {
        const int su = find_span(s.U, s.n, s.p, uv[k][0]);
        const int sv = find_span(s.V, s.m, s.q, uv[k][1]);
        basis_derivs(s.U, s.p, su, uv[k][0], 0, nu);
        basis_derivs(s.V, s.q, sv, uv[k][1], 0, nv);
        double wsum = 0;
        for (int a = 0; a <= s.p; ++a)
            for (int b = 0; b <= s.q; ++b) {
                const std::size_t idx =
                    static_cast<std::size_t>((su - s.p + a) * s.m + sv - s.q + b);
                const double v = nu[0][static_cast<std::size_t>(a)] *
                                 nv[0][static_cast<std::size_t>(b)] * s.w[idx];
                r[static_cast<std::size_t>(a * (s.q + 1) + b)] = v;
                wsum += v;
            }
        const double row_w = rw.empty() ? 1.0 : rw[k];
        for (double& v : r)
            v /= wsum;
        for (int a = 0; a <= s.p; ++a)
            for (int b = 0; b <= s.q; ++b) {
                const double ra = r[static_cast<std::size_t>(a * (s.q + 1) + b)];
                const std::size_t row =
                    static_cast<std::size_t>((su - s.p + a) * s.m + sv - s.q + b);
                nb.rhs[row] += row_w * ra * z[k];
                nb.touched[row] |= ra > 0;
                double* band_row = &nb.band[row * nb.width()];
                for (int c = 0; c <= s.p; ++c)
                    for (int d = 0; d <= s.q; ++d) {
                        const std::size_t off =
                            static_cast<std::size_t>((c - a + s.p) * (2 * s.q + 1) + d - b + s.q);
                        band_row[off] +=
                            row_w * ra * r[static_cast<std::size_t>(c * (s.q + 1) + d)];
                    }
            }
    }
    return nb;
}

void band_triplets(const NormalBand& nb, Triplets& t, double& trace) {
    trace = 0;
    for (int i = 0; i < nb.n; ++i)
        for (int j = 0; j < nb.m; ++j) {
            const std::size_t row = static_cast<std::size_t>(i * nb.m + j);
            const double* band_row = &nb.band[row * nb.width()];
            for (int di = -nb.p; di <= nb.p; ++di)
                for (int dj = -nb.q; dj <= nb.q; ++dj) {
                    const double v = band_row[(di + nb.p) * (2 * nb.q + 1) + dj + nb.q];
                    if (v == 0.0)
                        continue;
                    t.emplace_back(static_cast<int>(row), (i + di) * nb.m + j + dj, v);
                    if (di == 0 && dj == 0)
                        trace += v;
                }
        }
}

// One difference row c · z (indices, coefficients) of the energy, as DᵀD triplets.
void add_difference(Triplets& t, const int* idx, const double* c, int len, double weight,
                    double& trace) {
    for (int a = 0; a < len; ++a) {
        trace += weight * c[a] * c[a];
        for (int b = 0; b < len; ++b)
            t.emplace_back(idx[a], idx[b], weight * c[a] * c[b]);
    }
}

// DᵀD of the thin-plate + 1 % membrane energy on the n × m control net (unit weight).
Triplets smoothing_triplets(int n, int m, double& trace) {
    Triplets t;
    trace = 0;
    const double kMembrane = 0.01;
    const auto id = [m](int i, int j) { return i * m + j; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            if (i + 2 < n) {
                const int ix[3] = {id(i, j), id(i + 1, j), id(i + 2, j)};
                const double c[3] = {1, -2, 1};
                add_difference(t, ix, c, 3, 1.0, trace);
            }
            if (j + 2 < m) {
                const int ix[3] = {id(i, j), id(i, j + 1), id(i, j + 2)};
                const double c[3] = {1, -2, 1};
                add_difference(t, ix, c, 3, 1.0, trace);
            }
            if (i + 1 < n && j + 1 < m) {
                const int ix[4] = {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)};
                const double c[4] = {1, -1, -1, 1};
                add_difference(t, ix, c, 4, 2.0, trace);
            }
            if (i + 1 < n) {
                const int ix[2] = {id(i, j), id(i + 1, j)};
                const double c[2] = {-1, 1};
                add_difference(t, ix, c, 2, kMembrane, trace);
            }
            if (j + 1 < m) {
                const int ix[2] = {id(i, j), id(i, j + 1)};
                const double c[2] = {-1, 1};
                add_difference(t, ix, c, 2, kMembrane, trace);
            }
        }
    return t;
}

} // namespace

void fit_heights(Surface& s, const std::vector<std::array<double, 2>>& uv,
                 const std::vector<double>& z, double smooth, const std::vector<double>& row_weight,
                 LsqStats* stats) {
    SCANPATH_ASSERT(uv.size() == z.size() && smooth >= 0 &&
                        (row_weight.empty() || row_weight.size() == z.size()),
                    "fit_heights: bad arguments");
    if (uv.empty())
        throw InputError("", 0, "no points to fit");
    const NormalBand nb = accumulate_normal(s, uv, z, row_weight);
    Triplets t;
    double trace_a = 0, trace_d = 0;
    band_triplets(nb, t, trace_a);
    double lambda = 0;
    if (smooth > 0) {
        Triplets d = smoothing_triplets(s.n, s.m, trace_d);
        lambda = trace_d > 0 ? smooth * trace_a / trace_d : 0.0;
        for (auto& e : d)
            t.emplace_back(e.row(), e.col(), lambda * e.value());
    }
    const int nm = s.n * s.m;
    SpMat a(nm, nm);
    a.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<SpMat> ldlt(a);
    const Eigen::VectorXd dvec =
        ldlt.info() == Eigen::Success ? Eigen::VectorXd(ldlt.vectorD()) : Eigen::VectorXd();
    const double dmax = dvec.size() ? dvec.cwiseAbs().maxCoeff() : 0.0;
    const double dmin = dvec.size() ? dvec.minCoeff() : 0.0;
    if (ldlt.info() != Eigen::Success || !(dmin > 1e-13 * dmax))
        throw InputError("", 0,
                         "the points do not determine the " + std::to_string(s.n) + "x" +
                             std::to_string(s.m) + " control net (singular least-squares system)" +
                             (smooth > 0 ? "" : "; use --smooth > 0"));
    Eigen::VectorXd b(nm);
    for (int k = 0; k < nm; ++k)
        b[k] = nb.rhs[static_cast<std::size_t>(k)];
    const Eigen::VectorXd x = ldlt.solve(b);
    for (int k = 0; k < nm; ++k) {
        if (!std::isfinite(x[k]))
            throw InputError("", 0, "the least-squares solve gave a non-finite height");
        s.ctrl[static_cast<std::size_t>(k)].z = x[k];
    }
    if (stats) {
        stats->lambda = lambda;
        stats->condition = dmax / dmin;
        stats->empty_controls = static_cast<std::size_t>(
            std::count(nb.touched.begin(), nb.touched.end(), std::uint8_t{0}));
    }
}

} // namespace scanpath::fit
