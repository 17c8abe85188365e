// path_channel_test.cpp: paths handed on through a PathChannel read back exactly as the same
// paths written as text and parsed (header, attributes, every point field, extra columns,
// −0, columns the header lacks, empty paths), and the channel's end and broken-pipe rules.
#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_channel.hpp"
#include "scanpath/io/path_stream.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <thread>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::io;

namespace {

struct Got {
    StreamHeader header;
    std::vector<Path> paths;
    std::uint64_t empty = 0;
};

void write_all(Output& out, const StreamHeader& h, const std::vector<Path>& paths) {
    PathWriter w(out, h);
    for (const auto& p : paths)
        w.write(p);
    w.finish();
    out.commit();
}

Got read_all(LineReader& in) {
    Got g;
    PathReader r(in);
    g.header = r.header();
    Path p;
    while (r.next(p))
        g.paths.push_back(p);
    g.empty = r.empty_paths();
    return g;
}

Got via_text(const StreamHeader& h, const std::vector<Path>& paths) {
    const auto f = scanpath::testing::temp_name("chan");
    {
        Output out(f);
        write_all(out, h, paths);
    }
    LineReader in(f);
    Got g = read_all(in);
    std::remove(f.c_str());
    return g;
}

Got via_channel(const StreamHeader& h, const std::vector<Path>& paths, std::size_t depth) {
    PathChannel ch(depth);
    Got g;
    std::thread writer([&] {
        Output out(ch, "<stdout>");
        write_all(out, h, paths);
    });
    {
        LineReader in(ch, "<stdin>");
        g = read_all(in);
    }
    writer.join();
    return g;
}

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void check_same(const Got& a, const Got& b) {
    CHECK(a.header.columns == b.header.columns);
    CHECK(a.header.stats == b.header.stats);
    CHECK(a.header.history == b.header.history);
    CHECK(a.header.ours == b.header.ours);
    CHECK(a.empty == b.empty);
    REQUIRE(a.paths.size() == b.paths.size());
    for (std::size_t k = 0; k < a.paths.size(); ++k) {
        const Path &p = a.paths[k], &q = b.paths[k];
        CHECK(p.attrs == q.attrs);
        REQUIRE(p.points.size() == q.points.size());
        REQUIRE(p.extra.size() == q.extra.size());
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            const auto &u = p.points[i], &v = q.points[i];
            CHECK(same_bits(u.x, v.x));
            CHECK(same_bits(u.y, v.y));
            CHECK(same_bits(u.z, v.z));
            CHECK(same_bits(u.value, v.value));
            CHECK(u.inf == v.inf);
            CHECK(u.feature == v.feature);
            CHECK(u.steiner == v.steiner);
        }
        for (std::size_t i = 0; i < p.extra.size(); ++i)
            CHECK(same_bits(p.extra[i], q.extra[i]));
    }
}

std::vector<Path> sample_paths() {
    std::vector<Path> paths;
    Path a;
    a.attrs = {{"path", "0"}, {"kind", "inf"}, {"lone", ""}};
    for (int i = 0; i < 5; ++i) {
        PathPoint p;
        p.x = i == 0 ? -0.0 : 0.1 * i;
        p.y = -1e-90 * i; // tiny (coordinates below 1e-100 are refused)
        p.z = i % 2 ? 1.0 / 3 : -0.0;
        p.inf = i % 2;
        p.feature = i == 2 ? FeatureKind::Upper : i == 3 ? FeatureKind::Lower : FeatureKind::None;
        p.value = i == 1 ? -0.0 : 0.25 * i;
        p.steiner = i == 4;
        a.points.push_back(p);
        a.extra.push_back(i == 0 ? -0.0 : 1e10 * i); // one extra per point (header has two)
    }
    paths.push_back(a);
    Path empty;
    empty.attrs = {{"path", "1"}};
    paths.push_back(empty);
    Path b;
    b.attrs = {{"path", "2"}, {"odd", "a=b"}};
    b.points.resize(3);
    b.points[1].x = 12345.678;
    b.extra = {1, 2, 3, 4, 5, 6};
    paths.push_back(b);
    paths.push_back(empty);
    return paths;
}

} // namespace

TEST_CASE("PathChannel: the paths a text stream would give, bit for bit", "[io]") {
    StreamHeader full;
    full.columns = {"x", "y", "z", "inf", "feature", "value", "steiner", "t", "i"};
    full.stats = {{"units", "mm"}, {"phi", "0.25"}};
    full.history = {"scanpath-split 0.1.0 --plate=auto", "tds-reduce 0.1.0"};
    StreamHeader bare; // x y z only: inf, feature, value, steiner and extras dropped
    bare.history = {"a b"};
    for (const auto& h : {full, bare})
        for (std::size_t depth : {std::size_t{1}, std::size_t{16}}) {
            const auto paths = sample_paths();
            check_same(via_text(h, paths), via_channel(h, paths, depth));
        }
    // nothing written at all: an empty stream either way
    check_same(via_text(full, {}), via_channel(full, {}, 4));
}

TEST_CASE("PathChannel: a reader that stops makes the writer's push fail; close ends the stream",
          "[io]") {
    PathChannel ch(2);
    ch.put_header("# scanpath-paths v1\n");
    Path p;
    p.points.resize(1);
    CHECK(ch.push(Path(p)));
    ch.abandon();
    CHECK_FALSE(ch.push(Path(p)));
    PathChannel c2(2);
    c2.close();
    CHECK_FALSE(c2.header().has_value()); // closed before a header: an empty stream
    Path q;
    CHECK_FALSE(c2.pop(q));
    // a writer whose reader is gone: OutputError with broken_pipe(), as on a closed pipe
    PathChannel c3(1);
    { LineReader gone(c3, "<stdin>"); } // abandons
    Output out(c3, "<stdout>");
    PathWriter w(out, StreamHeader{});
    CHECK_THROWS_AS(w.write(p), OutputError);
    try {
        w.write(p);
    } catch (const OutputError& e) {
        CHECK(e.broken_pipe());
    }
}
