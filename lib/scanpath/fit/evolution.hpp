// evolution.hpp: the (μ+λ) evolution strategy of [W] on the weights and inner knots of a
// height-field NURBS surface (SPEC §10), each candidate's heights re-solved by least squares.
//
// Genome:  log w_ij for every control point (w = e^x kept in [e^-3, e^3], so w > 0), and the
//          inner knots of U and V (sorted, then kept at least 0.1 / (spans) apart and inside
//          (0, 1)); one self-adaptive step size per gene (Schwefel 1995: σ' = σ e^(τ'N + τNᵢ),
//          τ' = 1/√(2n), τ = 1/√(2√n); then x' = x + σ' Nᵢ). Each offspring: two parents drawn
//          uniformly, discrete recombination of x, intermediate of σ.
// Candidate: the frame (knots, weights) → each point's own parameters (invert_xy; exact for
//          the x–y map of the weighted net) → least-squares heights (fit_heights, with the
//          stage's smoothing) → fitness Σ d², d the 3D point–surface distance (Newton
//          projection from those parameters).
// Selection: the μ best of parents and offspring (ties: the earlier); elitist, so the best
//          fitness never rises. Generation 0 holds the start surface and μ − 1 mutants of it.
// Determinism: offspring k of generation g draws from its own generator, seeded from
//          (seed, g, k) by SplitMix64, and is evaluated on any thread: the same seed gives the
//          same result on any thread count — unless the time limit stops the run first.
// Cost:    λ least-squares fits and λ·N projections per generation.
#pragma once

#include "scanpath/fit/bspline.hpp"
#include "scanpath/fit/lsq_fit.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace scanpath::fit {

struct EsOptions {
    int mu = 50, lambda = 200;
    int generations = 100;
    double time_limit = 30; // s; no generation starts that would end after it (judged by
                            // the previous generation's time); generation 0 always runs
    std::uint64_t seed = 1;
    double smooth = 1e-5; // the least-squares smoothing (lsq_fit.hpp)
    unsigned threads = 1; // evaluation threads (the result does not depend on it)
    std::function<void(int generation, double best)> progress; // after each generation
};

struct EsResult {
    Surface best;
    double start_fitness = 0, fitness = 0;
    int generations = 0;
    bool stopped_by_time = false;
};

// The least-squares surface for a frame (knots, weights of `frame`): parameters by invert_xy,
// heights by fit_heights. Fitness (optional): Σ d² over the points.
Surface refit(const Surface& frame, const Domain& dom, const std::vector<Vec3>& pts, double smooth,
              double* fitness = nullptr);

EsResult evolve_surface(const Surface& start, const Domain& dom, const std::vector<Vec3>& pts,
                        const EsOptions& opt);

} // namespace scanpath::fit
