// path_stream.hpp: the path stream — a GMT-compatible multisegment table (docs/formats.md).
//
//   # scanpath-paths v1 end-line
//   # columns: x y z inf
//   # stats: units=mm phi=0.2 sigma=0.01 ...
//   # history: scanpath-split 0.1.0 --plate=auto
//   > path=0
//   12.5 3.25 0.125 0
//   # end: paths=1 points=1
//
// The end line, written last by PathWriter::finish(), counts the '>' lines and point rows; a
// header whose first line says "end-line" promises it, and PathReader then refuses a stream
// that ends without it or whose counts differ (a cut copy, a killed upstream stage). A stream
// of ours without the promise (written before the end line existed) reads with a warning.
// PathReader reads the header block (leading '#' lines) on construction, then one path per
// next(). It also accepts plain GMT multisegment files with no header of ours: columns x y z,
// further numeric columns and trailing text ignored, points before the first '>' form a path.
// PathWriter writes the header before the first path; numbers in shortest round-trip form.
// Memory: one path at a time.
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/output.hpp"

#include <string>
#include <vector>

namespace scanpath::io {

class PathChannel;

class PathReader {
public:
    explicit PathReader(LineReader& in);
    const StreamHeader& header() const { return header_; }
    StreamHeader& header() { return header_; }
    // Next non-empty path; false at end of input.
    bool next(Path& path);
    // Reads every remaining path.
    std::vector<Path> read_all();
    const std::string& name() const { return in_.name(); }
    std::uint64_t empty_paths() const { return empty_paths_; }
    LineReader& line_reader() { return in_; }

private:
    void parse_header_line(std::string_view line);
    // The "# end:" line at line number `at`: its counts against what was read.
    void check_end_line(std::string_view text, std::uint64_t at);
    // At the end of the text: the end line promised, present and last.
    void check_stream_end();
    void setup_columns();
    // Store the value of input column c in p or extra (the point's extra columns); false when
    // the value is not allowed there (a feature other than -1, 0, 1).
    bool store_field(std::size_t c, double v, PathPoint& p, double* extra) const;
    // The general data line parser (separators, comments, extra columns); throws on a bad line.
    void parse_point(std::string_view line, PathPoint& p, double* extra);
    LineReader& in_;
    StreamHeader header_;
    std::vector<int> slot_; // per input column: 0..6 known field, 7+k extra k, -1 ignore
    std::size_t n_extra_ = 0;
    std::size_t need_ = 3;
    bool pending_segment_ = false;
    Attributes pending_attrs_;
    std::uint64_t pending_line_ = 0;
    std::uint64_t empty_paths_ = 0;
    bool done_ = false;
    bool end_promised_ = false, end_seen_ = false;
    std::uint64_t segments_ = 0, rows_ = 0; // '>' lines and point rows read
    std::vector<std::string_view> f_;
    std::vector<double> vals_; // one data line's values (fast path)
};

// Parse the text after '>' into attributes (key=value tokens; bare tokens kept with "").
Attributes parse_attributes(std::string_view text);

class PathWriter {
public:
    PathWriter(Output& out, StreamHeader header);
    void write(const Path& path);
    // Writes the header if nothing was written yet, then the end line; flushes. Does not
    // commit the Output. Call it once, after the last path.
    void finish();
    const StreamHeader& header() const { return header_; }

private:
    void write_header();
    void hand_on(PathChannel& ch, const Path& path); // scanpath-paths: no text
    Output& out_;
    StreamHeader header_;
    std::vector<int> slot_;
    bool header_written_ = false;
    std::uint64_t paths_ = 0, points_ = 0; // for the end line
};

// Header block text (shared by paths and the header comments of other streams).
// prefix is "# " for path streams and "comment " for PLY.
std::string header_lines(const StreamHeader& h, const std::string& prefix);

} // namespace scanpath::io
