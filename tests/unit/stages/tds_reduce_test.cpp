#include "scanpath/core/errors.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_channel.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/tds_reduce.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace scanpath;

namespace {

struct TempFile {
    std::string name;
    explicit TempFile(const std::string& text = "") {
        char buf[] = "/tmp/scanpath_reduce_XXXXXX";
        const int fd = ::mkstemp(buf);
        REQUIRE(fd >= 0);
        ::close(fd);
        name = buf;
        std::ofstream(name) << text;
    }
    ~TempFile() { std::remove(name.c_str()); }
    std::string read() const {
        std::ifstream f(name);
        std::stringstream s;
        s << f.rdbuf();
        return s.str();
    }
};

std::string reduce_text(const std::string& input, const ReduceOptions& opt,
                        ReduceSummary* summary = nullptr) {
    TempFile in(input), out;
    io::LineReader lr(in.name);
    io::PathReader pr(lr);
    {
        io::Output o(out.name);
        auto s = run_tds_reduce(pr, o, opt, "tds-reduce test", nullptr, true);
        o.commit();
        if (summary)
            *summary = s;
    }
    return out.read();
}

const char* kInput = "# scanpath-paths v1\n"
                     "# columns: x y z inf feature value steiner q\n"
                     "# stats: units=mm phi=1 sigma=0.1 precision=0.001\n"
                     "# history: scanpath-split 0.1.0 --plate=auto\n"
                     "> path=0 pass=3\n"
                     "0 0 0 0 0 0 0 10\n"
                     "1 0 0 0 1 0.75 0 11\n"
                     "2 0 0 0 0 0 1 12\n"
                     "3 0 0 0 0 0 0 13\n"
                     "4 0 -1 1 0 0 0 14\n"
                     "5 0 -1 1 0 0 0 15\n"
                     "6 0 -1 1 0 0 0 16\n"
                     "7 0 0 0 0 0 0 17\n"
                     "8 0 0 0 -1 0.5 0 18\n"
                     "> path=1\n"
                     "0 1 0 0 0 0 0 20\n";

} // namespace

TEST_CASE("run_tds_reduce: header, columns and attributes carried through", "[stages][reduce]") {
    ReduceOptions opt;
    ReduceSummary s;
    const std::string out = reduce_text(kInput, opt, &s);
    const std::string want = "# scanpath-paths v1 end-line\n"
                             "# columns: x y z inf feature value steiner q\n"
                             "# stats: units=mm phi=1 sigma=0.1 precision=0.001 epsilon=0.01 "
                             "reduction_method=tds-inf\n"
                             "# history: scanpath-split 0.1.0 --plate=auto\n"
                             "# history: tds-reduce test\n"
                             "> path=0 pass=3\n"
                             "0 0 0 0 0 0 0 10\n"
                             "3 0 0 0 0 0 0 13\n"
                             "4 0 -1 1 0 0 0 14\n"
                             "6 0 -1 1 0 0 0 16\n"
                             "7 0 0 0 0 0 0 17\n"
                             "8 0 0 0 -1 0.5 0 18\n"
                             "> path=1\n"
                             "0 1 0 0 0 0 0 20\n"
                             "# end: paths=2 points=7\n";
    CHECK(out == want);
    CHECK(s.total.in == 10);
    CHECK(s.total.out == 7);
    CHECK(s.total.removed == 2);
    CHECK(s.total.removed_inf == 1);
    CHECK(s.total.inf_runs == 1);
    REQUIRE(s.per_path.size() == 2);
    CHECK(s.per_path[0].first == "0");
    CHECK(s.per_path[0].second.out == 6);
}

TEST_CASE("run_tds_reduce: --ignore-inf reduces across the inf-run", "[stages][reduce]") {
    ReduceOptions opt;
    opt.inf_aware = false;
    opt.epsilon = 5;
    const std::string out = reduce_text(kInput, opt);
    CHECK(out.find("reduction_method=tds\n") != std::string::npos);
    CHECK(out.find("> path=0 pass=3\n0 0 0 0 0 0 0 10\n8 0 0 0 -1 0.5 0 18\n") !=
          std::string::npos);
}

TEST_CASE("run_tds_reduce: regression methods write gamma and noise floor", "[stages][reduce]") {
    ReduceOptions opt;
    opt.method = ReduceMethod::Ulreg;
    opt.gamma = 0.01;
    opt.noise_floor = 0.001;
    const std::string out = reduce_text(kInput, opt);
    CHECK(out.find(" gamma=0.01") != std::string::npos);
    CHECK(out.find(" noise_floor=0.001") != std::string::npos);
    CHECK(out.find(" reduction_method=ulreg") != std::string::npos);
    CHECK(out.find("epsilon=") == std::string::npos);
}

TEST_CASE("run_tds_reduce: mlreg writes one-point paths and inf-paths", "[stages][reduce]") {
    ReduceOptions opt;
    opt.method = ReduceMethod::Mlreg;
    opt.gamma = 0.03;
    ReduceSummary s;
    const std::string out = reduce_text(kInput, opt, &s);
    TempFile f(out);
    io::LineReader lr(f.name);
    io::PathReader pr(lr);
    const auto paths = pr.read_all();
    REQUIRE(!paths.empty());
    std::size_t inf_paths = 0;
    for (const auto& p : paths) {
        if (get_attr(p.attrs, "kind") == std::string("inf")) {
            ++inf_paths;
            CHECK(p.points.size() == 2);
            CHECK(p.points[0].inf);
        } else {
            CHECK(p.points.size() == 1);
            CHECK(!p.points[0].inf);
        }
    }
    CHECK(inf_paths == 1);
    CHECK(s.total.out == paths.size() - 1 + 2);
}

TEST_CASE("run_tds_reduce: bad tolerances are usage errors", "[stages][reduce]") {
    ReduceOptions opt;
    opt.epsilon = -1;
    CHECK_THROWS_AS(reduce_text(kInput, opt), UsageError);
    CHECK_THROWS_AS(parse_reduce_method("rdp"), UsageError);
    CHECK(parse_reduce_method("2dtds") == ReduceMethod::Tds2d);
    CHECK(parse_reduce_method("dtpss") == ReduceMethod::Dtpss);
    opt.epsilon = -1;
    opt.method = ReduceMethod::Tds2d;
    CHECK_THROWS_AS(reduce_text(kInput, opt), UsageError);
    CHECK(parse_reduce_method("atdsz") == ReduceMethod::Atdsz);
}

TEST_CASE("run_tds_reduce: 2dtds and dtpss keep the paths and their inf-runs", "[stages][reduce]") {
    for (auto m : {ReduceMethod::Tds2d, ReduceMethod::Dtpss}) {
        ReduceOptions opt;
        opt.method = m;
        opt.epsilon = 0.05;
        ReduceSummary s;
        const std::string out = reduce_text(kInput, opt, &s);
        INFO(out);
        // every surface point here is on the convex hull or pinned: nothing but the inner
        // inf-point goes
        const std::string body = "> path=0 pass=3\n"
                                 "0 0 0 0 0 0 0 10\n"
                                 "1 0 0 0 1 0.75 0 11\n"
                                 "2 0 0 0 0 0 1 12\n"
                                 "3 0 0 0 0 0 0 13\n"
                                 "4 0 -1 1 0 0 0 14\n"
                                 "6 0 -1 1 0 0 0 16\n"
                                 "7 0 0 0 0 0 0 17\n"
                                 "8 0 0 0 -1 0.5 0 18\n"
                                 "> path=1\n"
                                 "0 1 0 0 0 0 0 20\n";
        CHECK(out.find(body) != std::string::npos);
        CHECK(s.paths_out == 2);
        CHECK(s.total.removed_inf == 1);
        CHECK(s.total.out == 9);
        if (m == ReduceMethod::Tds2d) {
            CHECK(out.find(" epsilon=0.05 reduction_method=2dtds\n") != std::string::npos);
        } else {
            CHECK(out.find(" tac_epsilon=0.05 reduction_method=dtpss\n") != std::string::npos);
            CHECK(out.find(" epsilon=") == std::string::npos);
        }
        const auto j = summary_json(s, opt);
        CHECK(j.dump(0).find("\"method\":\"" + std::string(to_string(m)) + "\"") !=
              std::string::npos);
    }
}

TEST_CASE("run_tds_reduce: a second pass keeps a subset and appends its history",
          "[stages][reduce]") {
    ReduceOptions opt;
    opt.method = ReduceMethod::Atdso;
    auto data_lines = [](const std::string& s) {
        std::size_t n = 0;
        std::istringstream in(s);
        for (std::string l; std::getline(in, l);)
            n += !l.empty() && l[0] != '#' && l[0] != '>';
        return n;
    };
    const std::string once = reduce_text(kInput, opt);
    const std::string twice = reduce_text(once, opt);
    CHECK(data_lines(twice) <= data_lines(once));
    CHECK(data_lines(once) < data_lines(kInput));
    CHECK(twice.find("# history: tds-reduce test\n# history: tds-reduce test\n") !=
          std::string::npos);
}

namespace {

// A wavy raster: 30 paths of 200 points each.
std::vector<Path> wavy_paths() {
    std::vector<Path> paths;
    for (int j = 0; j < 30; ++j) {
        Path p;
        for (int i = 0; i < 200; ++i) {
            PathPoint q;
            q.x = 0.2 * i;
            q.y = 0.5 * j;
            q.z = std::sin(0.13 * i) * std::cos(0.2 * j) + 0.3 * std::sin(0.031 * i * j);
            p.points.push_back(q);
        }
        paths.push_back(p);
    }
    return paths;
}

} // namespace

TEST_CASE("search_tolerance: finds a tolerance keeping the target +-1 % for every method",
          "[stages][reduce]") {
    const auto paths = wavy_paths();
    StreamHeader h;
    ReduceOptions opt;
    opt.method = GENERATE(ReduceMethod::Tds, ReduceMethod::Atdso, ReduceMethod::Atdsz,
                          ReduceMethod::Ulreg, ReduceMethod::Mlreg);
    const std::size_t target = 1500;
    const ToleranceSearch s = search_tolerance(paths, h, opt, target);
    INFO(std::string(to_string(opt.method)) << " tolerance " << s.tolerance);
    CHECK(s.reached);
    CHECK(s.points >= 1485);
    CHECK(s.points <= 1515);
    CHECK(s.trials <= 80);
    // reducing with the tolerance found keeps that many points
    (tolerance_is_gamma(opt.method) ? opt.gamma : opt.epsilon) = s.tolerance;
    io::PathChannel sink(1u << 20);
    io::Output out(sink, "<test>");
    CHECK(reduce_paths(paths, h, out, opt, "", nullptr, false).total.out == s.points);
}

TEST_CASE("search_tolerance: an unreachable target is reported, not looped on",
          "[stages][reduce]") {
    const auto paths = wavy_paths();
    ReduceOptions opt;
    const ToleranceSearch s = search_tolerance(paths, StreamHeader{}, opt, 100000);
    CHECK_FALSE(s.reached);
    CHECK(s.tolerance < 1e-5);
    CHECK(s.points <= 6000);
    const ToleranceSearch few = search_tolerance(paths, StreamHeader{}, opt, 10); // < path ends
    CHECK_FALSE(few.reached);
    CHECK(few.points >= 60);
}

TEST_CASE("search_tolerance: a count that jumps (2dtds) gives the nearest tolerance",
          "[stages][reduce]") {
    ReduceOptions opt;
    opt.method = ReduceMethod::Tds2d;
    const ToleranceSearch s = search_tolerance(wavy_paths(), StreamHeader{}, opt, 1500);
    CHECK(s.points >= 1400);
    CHECK(s.points <= 1600);
    CHECK(s.trials <= 80);
}
