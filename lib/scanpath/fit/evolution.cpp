#include "scanpath/fit/evolution.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/fit/project.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

namespace scanpath::fit {

Surface refit(const Surface& frame, const Domain& dom, const std::vector<Vec3>& pts, double smooth,
              double* fitness) {
    Surface s = frame;
    // control x, y at the Greville abscissae of the (possibly moved) knots
    for (int i = 0; i < s.n; ++i)
        for (int j = 0; j < s.m; ++j) {
            auto& c = s.ctrl[static_cast<std::size_t>(i * s.m + j)];
            c.x = dom.x(greville(s.U, s.p, i));
            c.y = dom.y(greville(s.V, s.q, j));
        }
    std::vector<std::array<double, 2>> uv(pts.size());
    std::vector<double> z(pts.size());
    const bool bent = s.rational();
    for (std::size_t k = 0; k < pts.size(); ++k) {
        const double u0 = dom.u(pts[k].x), v0 = dom.v(pts[k].y);
        uv[k] = bent ? invert_xy(s, pts[k].x, pts[k].y, u0, v0)
                     : std::array<double, 2>{std::clamp(u0, 0.0, 1.0), std::clamp(v0, 0.0, 1.0)};
        z[k] = pts[k].z;
    }
    fit_heights(s, uv, z, smooth, {});
    if (fitness) {
        double f = 0;
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const double d = project_point(s, pts[k], uv[k][0], uv[k][1]).distance;
            f += d * d;
        }
        *fitness = f;
    }
    return s;
}

namespace {

constexpr double kMaxLogWeight = 3.0;

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double unit(std::mt19937_64& g) { // (0, 1)
    return (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
}

double normal(std::mt19937_64& g) { // Box–Muller, one value
    const double a = unit(g), b = unit(g);
    return std::sqrt(-2.0 * std::log(a)) * std::cos(2.0 * M_PI * b);
}

struct Individual {
    std::vector<double> x, sigma;
    double fitness = 0;
    Surface surface;
    bool failed = false;
};

// The genome layout of a surface.
struct Layout {
    int n, m, p, q;
    std::size_t weights() const { return static_cast<std::size_t>(n * m); }
    std::size_t inner_u() const { return static_cast<std::size_t>(n - p - 1); }
    std::size_t inner_v() const { return static_cast<std::size_t>(m - q - 1); }
    std::size_t size() const { return weights() + inner_u() + inner_v(); }
};

// Sorted, at least gap apart, strictly inside (0, 1).
void repair_knots(double* k, std::size_t count, double gap) {
    std::sort(k, k + count);
    for (std::size_t i = 0; i < count; ++i) {
        const double lo = (static_cast<double>(i) + 1) * gap;
        const double hi = 1.0 - (static_cast<double>(count - i)) * gap;
        k[i] = std::clamp(k[i], lo, hi);
        if (i && k[i] < k[i - 1] + gap)
            k[i] = std::min(hi, k[i - 1] + gap);
    }
}

std::vector<double> encode(const Surface& s, const Layout& L) {
    std::vector<double> x;
    x.reserve(L.size());
    for (double w : s.w)
        x.push_back(std::log(w));
    for (std::size_t i = 0; i < L.inner_u(); ++i)
        x.push_back(s.U[static_cast<std::size_t>(s.p) + 1 + i]);
    for (std::size_t i = 0; i < L.inner_v(); ++i)
        x.push_back(s.V[static_cast<std::size_t>(s.q) + 1 + i]);
    return x;
}

// The frame of genome x (repairs x in place).
Surface decode(std::vector<double>& x, const Surface& like, const Layout& L) {
    Surface s = like;
    for (std::size_t k = 0; k < L.weights(); ++k) {
        x[k] = std::clamp(x[k], -kMaxLogWeight, kMaxLogWeight);
        s.w[k] = std::exp(x[k]);
    }
    double* ku = x.data() + L.weights();
    double* kv = ku + L.inner_u();
    repair_knots(ku, L.inner_u(), 0.1 / (L.n - L.p));
    repair_knots(kv, L.inner_v(), 0.1 / (L.m - L.q));
    for (std::size_t i = 0; i < L.inner_u(); ++i)
        s.U[static_cast<std::size_t>(s.p) + 1 + i] = ku[i];
    for (std::size_t i = 0; i < L.inner_v(); ++i)
        s.V[static_cast<std::size_t>(s.q) + 1 + i] = kv[i];
    return s;
}

void evaluate(Individual& ind, const Surface& like, const Layout& L, const Domain& dom,
              const std::vector<Vec3>& pts, double smooth) {
    try {
        ind.surface = refit(decode(ind.x, like, L), dom, pts, smooth, &ind.fitness);
        ind.failed = !std::isfinite(ind.fitness);
    } catch (const InputError&) { // a singular candidate: never selected
        ind.failed = true;
    }
    if (ind.failed)
        ind.fitness = std::numeric_limits<double>::infinity();
}

// Offspring from two parents of pop (drawn with g), recombined and mutated.
Individual make_offspring(const std::vector<Individual>& pop, std::mt19937_64& g) {
    const auto pick = [&] {
        return &pop[std::min(pop.size() - 1, static_cast<std::size_t>(unit(g) * pop.size()))];
    };
    const Individual* a = pick();
    const Individual* b = pick();
    Individual c;
    const std::size_t n = a->x.size();
    c.x.resize(n);
    c.sigma.resize(n);
    const double tau0 = 1.0 / std::sqrt(2.0 * n), tau = 1.0 / std::sqrt(2.0 * std::sqrt(n));
    const double common = tau0 * normal(g);
    for (std::size_t k = 0; k < n; ++k) {
        c.x[k] = unit(g) < 0.5 ? a->x[k] : b->x[k];
        c.sigma[k] = 0.5 * (a->sigma[k] + b->sigma[k]) * std::exp(common + tau * normal(g));
        c.sigma[k] = std::clamp(c.sigma[k], 1e-12, 1.0);
        c.x[k] += c.sigma[k] * normal(g);
    }
    return c;
}

// Evaluate batch[k] for every k on `threads` threads (strided: the result does not depend on
// the thread count).
void evaluate_all(std::vector<Individual>& batch, const Surface& like, const Layout& L,
                  const Domain& dom, const std::vector<Vec3>& pts, double smooth,
                  unsigned threads) {
    const unsigned t =
        std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(batch.size())));
    run_threads(t, [&](unsigned id) {
        for (std::size_t k = id; k < batch.size(); k += t)
            evaluate(batch[k], like, L, dom, pts, smooth);
    });
}

void select_best(std::vector<Individual>& pop, std::size_t mu) {
    std::stable_sort(pop.begin(), pop.end(), [](const Individual& a, const Individual& b) {
        return a.fitness < b.fitness;
    });
    pop.resize(std::min(mu, pop.size()));
}

std::vector<Individual> first_generation(const Surface& start, const Layout& L,
                                         const EsOptions& opt) {
    Individual base;
    base.x = encode(start, L);
    base.sigma.assign(L.size(), 0.05);
    for (std::size_t k = L.weights(); k < L.size(); ++k)
        base.sigma[k] = 0.02 / std::max(1, std::max(L.n - L.p, L.m - L.q));
    std::vector<Individual> pop{base};
    for (int k = 1; k < opt.mu; ++k) {
        std::mt19937_64 g(splitmix(opt.seed ^ splitmix(static_cast<std::uint64_t>(k))));
        std::vector<Individual> one{base};
        pop.push_back(make_offspring(one, g));
    }
    return pop;
}

} // namespace

EsResult evolve_surface(const Surface& start, const Domain& dom, const std::vector<Vec3>& pts,
                        const EsOptions& opt) {
    SCANPATH_ASSERT(opt.mu >= 1 && opt.lambda >= 1, "evolve_surface: mu, lambda >= 1");
    const auto t0 = std::chrono::steady_clock::now();
    const Layout L{start.n, start.m, start.p, start.q};
    std::vector<Individual> pop = first_generation(start, L, opt);
    evaluate_all(pop, start, L, dom, pts, opt.smooth, opt.threads);
    EsResult r;
    r.start_fitness = pop.front().fitness;
    select_best(pop, static_cast<std::size_t>(opt.mu));
    double last = 0; // the last generation's time: no generation starts that would end late
    for (int gen = 1; gen <= opt.generations; ++gen) {
        const auto g0 = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(g0 - t0).count();
        if (elapsed + last > opt.time_limit) {
            r.stopped_by_time = true;
            break;
        }
        std::vector<Individual> kids(static_cast<std::size_t>(opt.lambda));
        for (std::size_t k = 0; k < kids.size(); ++k) {
            std::mt19937_64 g(splitmix(splitmix(opt.seed + static_cast<std::uint64_t>(gen)) ^
                                       static_cast<std::uint64_t>(k)));
            kids[k] = make_offspring(pop, g);
        }
        evaluate_all(kids, start, L, dom, pts, opt.smooth, opt.threads);
        for (auto& k : kids)
            pop.push_back(std::move(k));
        select_best(pop, static_cast<std::size_t>(opt.mu));
        r.generations = gen;
        last = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
        if (opt.progress)
            opt.progress(gen, pop.front().fitness);
    }
    r.best = pop.front().surface;
    r.fitness = pop.front().fitness;
    return r;
}

} // namespace scanpath::fit
