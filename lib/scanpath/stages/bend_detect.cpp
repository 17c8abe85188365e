#include "scanpath/stages/bend_detect.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/stages/path_filter.hpp"
#include "scanpath/stages/profile_input.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <thread>

namespace scanpath {

namespace {
const std::array<const char*, 4> kValCols = {"av", "cv", "uv", "nv"};
}

geom::BendParams make_bend_params(const BendDetectOptions& opt, const geom::ProfileStats& st) {
    if (!(opt.mm_per_unit > 0))
        throw UsageError("bad unit scale");
    geom::BendParams p = opt.params;
    p.mm_per_unit = opt.mm_per_unit;
    // a hair of slack so that a perfectly even spacing (σ = 0) is not cut by rounding
    p.max_gap = opt.max_gap ? *opt.max_gap : (st.phi + st.sigma) * (1 + 1e-9);
    p.max_dz = opt.max_dz ? *opt.max_dz : st.phi_z + st.sigma_z;
    if (p.angle_high_deg <= p.angle_low_deg)
        throw UsageError("--angle-high must be above --angle-low");
    if (p.curv_high <= p.curv_low)
        throw UsageError("--curv-high must be above --curv-low");
    return p;
}

namespace {

// The output columns: stale valuation columns dropped, feature and value added, and with
// --all-valuations av cv uv nv.
void set_output_columns(StreamHeader& h, bool all_valuations) {
    h.columns.erase(std::remove_if(h.columns.begin(), h.columns.end(),
                                   [](const std::string& c) {
                                       return std::find(kValCols.begin(), kValCols.end(), c) !=
                                              kValCols.end();
                                   }),
                    h.columns.end());
    h.add_column("feature");
    h.add_column("value");
    if (all_valuations)
        for (const char* c : kValCols)
            h.add_column(c);
}

// Per output extra column: its index among the input extras, or -1 - k for valuation k.
std::vector<long> extra_column_map(const std::vector<std::string>& out_extra,
                                   const std::vector<std::string>& in_extra) {
    std::vector<long> map(out_extra.size(), 0);
    for (std::size_t c = 0; c < out_extra.size(); ++c) {
        const auto vk = std::find(kValCols.begin(), kValCols.end(), out_extra[c]);
        if (vk != kValCols.end()) {
            map[c] = -1 - static_cast<long>(vk - kValCols.begin());
            continue;
        }
        const auto it = std::find(in_extra.begin(), in_extra.end(), out_extra[c]);
        SCANPATH_ASSERT(it != in_extra.end(), "extra column lost");
        map[c] = static_cast<long>(it - in_extra.begin());
    }
    return map;
}

// The work on one path (any thread; each worker id has its own scratch): detect the bends
// (with --filter-z on path-filter's z, the output keeping the input's z) and lay out the
// extra columns.
class BendWork {
  public:
    BendWork(const BendDetectOptions& opt, const geom::BendParams& prm,
             const PathFilterParams& fprm, const std::vector<std::string>& in_extra,
             const std::vector<std::string>& out_extra, unsigned workers)
        : opt_(opt), prm_(prm), fprm_(fprm), ni_(in_extra.size()), no_(out_extra.size()),
          same_extra_(out_extra == in_extra), map_(extra_column_map(out_extra, in_extra)),
          scratch_(std::max(1u, workers)) {}

    void run(Path& p, unsigned id) {
        Scratch& S = scratch_[id];
        if (opt_.filter_z) {
            S.filtered.points = p.points;
            filter_path(S.filtered, fprm_, S.fscratch);
            geom::detect_bends(S.filtered.points, prm_, S.vals);
            for (std::size_t i = 0; i < p.points.size(); ++i) {
                p.points[i].feature = S.filtered.points[i].feature;
                p.points[i].value = S.filtered.points[i].value;
            }
        } else {
            geom::detect_bends(p.points, prm_, S.vals);
        }
        if (!same_extra_)
            lay_out_extras(p, S);
    }

  private:
    struct Scratch {
        geom::BendValuations vals;
        std::vector<double> extra;
        PathFilterScratch fscratch;
        Path filtered;
    };

    void lay_out_extras(Path& p, Scratch& S) const {
        const std::size_t n = p.points.size();
        const geom::BendValuations& vals = S.vals;
        std::vector<double>& extra = S.extra;
        extra.assign(n * no_, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < no_; ++c) {
                const long m = map_[c];
                double v = 0;
                if (m >= 0)
                    v = p.extra[i * ni_ + static_cast<std::size_t>(m)];
                else if (m == -1)
                    v = vals.av[i];
                else if (m == -2)
                    v = vals.cv[i];
                else if (m == -3)
                    v = vals.uv[i];
                else
                    v = vals.nv(i);
                extra[i * no_ + c] = v;
            }
        p.extra.swap(extra);
    }

    const BendDetectOptions& opt_;
    const geom::BendParams& prm_;
    const PathFilterParams& fprm_;
    const std::size_t ni_, no_;
    const bool same_extra_;
    const std::vector<long> map_;
    std::vector<Scratch> scratch_;
};

void report_bends(io::Json& report, const BendDetectSummary& sum, const geom::BendParams& prm,
                  bool batch) {
    auto& R = report["bends"];
    R["paths"] = static_cast<unsigned long long>(sum.paths);
    R["points"] = static_cast<unsigned long long>(sum.points);
    R["upper"] = static_cast<unsigned long long>(sum.upper);
    R["lower"] = static_cast<unsigned long long>(sum.lower);
    R["max_gap"] = prm.max_gap;
    R["max_dz"] = prm.max_dz;
    R["stats_from_header"] = !batch;
}

} // namespace

BendDetectSummary run_bend_detect(io::PathReader& in, io::Output& out, const BendDetectOptions& opt,
                                  const std::string& history, spdlog::logger& log,
                                  io::Json* report) {
    const std::vector<std::string> in_extra = in.header().extra_columns();
    ProfileInput pin = open_profile_input(in, opt.recompute_stats, opt.units, log);
    StreamHeader& h = pin.header;
    const geom::ProfileStats& st = pin.stats;
    const geom::BendParams prm = make_bend_params(opt, st);
    log.info("regression sides: steps <= {}, accumulated |dz| <= {}, <= {} points", prm.max_gap,
             prm.max_dz, prm.max_points);
    set_output_columns(h, opt.all_valuations);
    const std::vector<std::string> out_extra = h.extra_columns();
    h.history.push_back(history);
    io::PathWriter writer(out, h);
    // --filter-z: the valuations see path-filter's z filter, the output keeps the input's z
    PathFilterOptions fopt;
    fopt.xy = false;
    fopt.mm_per_unit = opt.mm_per_unit;
    const PathFilterParams fprm =
        make_path_filter_params(fopt, st, h.stat_number("precision").value_or(0.0),
                                h.stat_number("sigma_xy").value_or(0.0));
    // Paths are independent: worked on by other threads while this one reads and writes (in
    // order: the output does not depend on the number of threads). One by default: in a pipe
    // the other stages keep the cores busy, and on the 1M bench scan a second worker only
    // adds CPU time.
    const unsigned workers =
        opt.threads > 0 ? opt.threads - 1 : std::min(1u, std::thread::hardware_concurrency() / 2);
    BendWork work(opt, prm, fprm, in_extra, out_extra, workers);
    BendDetectSummary sum;
    auto write = [&](Path& p) {
        for (const auto& q : p.points) {
            if (q.feature == FeatureKind::Upper)
                ++sum.upper;
            else if (q.feature == FeatureKind::Lower)
                ++sum.lower;
        }
        ++sum.paths;
        sum.points += p.points.size();
        writer.write(p);
    };
    std::size_t next_batch = 0;
    auto read = [&](Path& p) {
        if (pin.batch) {
            if (next_batch >= pin.all.size())
                return false;
            p = std::move(pin.all[next_batch++]);
            return true;
        }
        return in.next(p);
    };
    ordered_pipeline<Path>(workers, 2 * std::max(1u, workers) + 2, read,
                           [&](Path& p, unsigned id) { work.run(p, id); }, write);
    writer.finish();
    log.info("{} paths, {} points: {} upper and {} lower feature points", sum.paths, sum.points,
             sum.upper, sum.lower);
    if (report)
        report_bends(*report, sum, prm, pin.batch);
    return sum;
}

} // namespace scanpath
