#include "scanpath/io/path_stream.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_channel.hpp"
#include "scanpath/io/points_reader.hpp"

#include <charconv>
#include <cmath>

namespace scanpath::io {

namespace {

constexpr int kX = 0, kY = 1, kZ = 2, kInf = 3, kFeature = 4, kValue = 5, kSteiner = 6, kExtra = 7;

int known_slot(std::string_view n) {
    if (n == "x")
        return kX;
    if (n == "y")
        return kY;
    if (n == "z")
        return kZ;
    if (n == "inf")
        return kInf;
    if (n == "feature")
        return kFeature;
    if (n == "value")
        return kValue;
    if (n == "steiner")
        return kSteiner;
    return -1;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t'))
            ++i;
        std::size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t')
            ++j;
        if (j > i)
            out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

std::string shorten(std::string_view s) {
    if (s.size() > 40)
        return std::string(s.substr(0, 37)) + "...";
    return std::string(s);
}

} // namespace

Attributes parse_attributes(std::string_view text) {
    Attributes a;
    for (auto w : words(text)) {
        const auto eq = w.find('=');
        if (eq == std::string_view::npos || eq == 0)
            a.emplace_back(std::string(w), std::string());
        else
            a.emplace_back(std::string(w.substr(0, eq)), std::string(w.substr(eq + 1)));
    }
    return a;
}

PathReader::PathReader(LineReader& in) : in_(in) {
    header_.kind = "paths";
    bool first = true;
    // one header line; false: not a header line (the data begins)
    auto take = [&](std::string_view line) {
        std::string_view t = trim(line);
        if (t.empty()) {
            first = false;
            return true;
        }
        if (t.front() != '#')
            return false;
        t.remove_prefix(1);
        t = trim(t);
        if (first && t.rfind("scanpath-", 0) == 0) {
            const auto w = words(t);
            const std::string_view kind = w[0].substr(9);
            if (kind != "paths")
                throw InputError(in_.name(), in_.line_number(),
                                 "expected a path stream, found a '" + std::string(kind) +
                                     "' stream");
            long long v = 0;
            if (w.size() < 2 || w[1].size() < 2 || w[1][0] != 'v' || !parse_int(w[1].substr(1), v))
                throw InputError(in_.name(), in_.line_number(), "malformed stream header");
            if (v != 1)
                throw InputError(in_.name(), in_.line_number(),
                                 "path stream version " + std::to_string(v) +
                                     " is not supported (this build reads v1)");
            header_.ours = true;
            header_.version = static_cast<int>(v);
            for (std::size_t k = 2; k < w.size(); ++k)
                end_promised_ = end_promised_ || w[k] == "end-line";
        } else if (header_.ours) {
            parse_header_line(t);
        }
        first = false;
        return true;
    };
    if (PathChannel* ch = in_.channel()) {
        // the upstream stage's header text (none when it stopped before writing one: an
        // empty stream, as from a pipe)
        const std::optional<std::string> head = ch->header();
        if (!head && ch->failed())
            throw InputError(in_.name(), 0, "no path stream: the stage before failed");
        const std::string text = head.value_or(std::string());
        const std::string_view all(text);
        for (std::size_t at = 0; at < all.size();) {
            std::size_t e = all.find('\n', at);
            if (e == std::string_view::npos)
                e = all.size();
            take(all.substr(at, e - at));
            at = e + 1;
        }
    } else {
        std::string_view line;
        while (in_.next(line))
            if (!take(line)) {
                in_.unread();
                break;
            }
    }
    setup_columns();
}

void PathReader::parse_header_line(std::string_view t) {
    if (t.rfind("columns:", 0) == 0) {
        header_.columns.clear();
        for (auto w : words(t.substr(8)))
            header_.columns.emplace_back(w);
        bool x = false, y = false, z = false;
        for (const auto& c : header_.columns) {
            x = x || c == "x";
            y = y || c == "y";
            z = z || c == "z";
        }
        if (!x || !y || !z)
            throw InputError(in_.name(), in_.line_number(), "columns must include x, y and z");
    } else if (t.rfind("stats:", 0) == 0) {
        for (auto w : words(t.substr(6))) {
            const auto eq = w.find('=');
            if (eq == std::string_view::npos || eq == 0)
                throw InputError(in_.name(), in_.line_number(),
                                 "malformed statistic '" + shorten(w) + "' (expected key=value)");
            header_.set_stat(w.substr(0, eq), std::string(w.substr(eq + 1)));
        }
    } else if (t.rfind("history:", 0) == 0) {
        header_.history.emplace_back(trim(t.substr(8)));
    } else if (t.rfind("end:", 0) == 0) { // an empty stream: the end line right after the header
        check_end_line(t.substr(4), in_.line_number());
    }
}

void PathReader::setup_columns() {
    slot_.clear();
    n_extra_ = 0;
    for (const auto& c : header_.columns) {
        int s = known_slot(c);
        if (s < 0)
            s = kExtra + static_cast<int>(n_extra_++);
        slot_.push_back(s);
    }
    need_ = header_.columns.size();
    vals_.assign(need_, 0.0);
}

bool PathReader::store_field(std::size_t c, double v, PathPoint& p, double* extra) const {
    switch (slot_[c]) {
    case kX:
        p.x = v;
        break;
    case kY:
        p.y = v;
        break;
    case kZ:
        p.z = v;
        break;
    case kInf:
        p.inf = v != 0;
        break;
    case kFeature:
        if (v != 0 && v != 1 && v != -1)
            return false;
        p.feature = static_cast<FeatureKind>(static_cast<int>(v));
        break;
    case kValue:
        p.value = v;
        break;
    case kSteiner:
        p.steiner = v != 0;
        break;
    default:
        extra[static_cast<std::size_t>(slot_[c] - kExtra)] = v;
        break;
    }
    return true;
}

void PathReader::parse_point(std::string_view t, PathPoint& p, double* extra) {
    t = strip_comment(t);
    const std::size_t nf = split_fields(t, f_);
    if (nf < need_ || (header_.ours && nf > need_)) {
        std::string names;
        for (const auto& c : header_.columns)
            names += (names.empty() ? "" : " ") + c;
        throw InputError(in_.name(), in_.line_number(),
                         "expected " + std::to_string(need_) + " columns (" + names + "), found " +
                             std::to_string(nf));
    }
    for (std::size_t c = 0; c < need_; ++c) {
        double v = 0;
        if (!parse_number_field(f_[c], v) || !std::isfinite(v))
            throw InputError(in_.name(), in_.line_number(),
                             "column " + std::to_string(c + 1) + " (" + header_.columns[c] +
                                 "): not a " + (parse_double(f_[c], v) ? "finite " : "") +
                                 "number: '" + shorten(f_[c]) + "'");
        if (slot_[c] >= kX && slot_[c] <= kZ && !in_coordinate_range(v)) // x, y, z
            throw InputError(in_.name(), in_.line_number(),
                             "column " + std::to_string(c + 1) + " (" + header_.columns[c] +
                                 "): value out of range (|v| > 1e100 or < 1e-100): '" +
                                 shorten(f_[c]) + "'");
        if (!store_field(c, v, p, extra))
            throw InputError(in_.name(), in_.line_number(),
                             "feature must be -1, 0 or 1, found '" + shorten(f_[c]) + "'");
    }
}

bool PathReader::next(Path& path) {
    path.attrs.clear();
    path.points.clear();
    path.extra.clear();
    path.line = 0;
    if (done_)
        return false;
    if (PathChannel* ch = in_.channel()) {
        while (ch->pop(path)) {
            if (path.points.empty()) {
                ++empty_paths_; // as a '>' line without points
                continue;
            }
            // what the text would have refused
            auto finite = [&](double v) {
                if (!std::isfinite(v))
                    throw InputError(in_.name(), 0, "not a finite number in the path stream");
            };
            for (const auto& p : path.points) {
                finite(p.x);
                finite(p.y);
                finite(p.z);
                finite(p.value);
            }
            for (double v : path.extra)
                finite(v);
            return true;
        }
        path = Path{};
        done_ = true;
        if (ch->failed())
            throw InputError(in_.name(), 0, "the path stream ends early: the stage before failed");
        return false;
    }
    bool have_segment = pending_segment_;
    if (have_segment) {
        path.attrs = std::move(pending_attrs_);
        path.line = pending_line_;
        pending_segment_ = false;
    }
    std::string_view line;
    while (in_.next(line)) {
        std::string_view t = trim(line);
        if (t.empty())
            continue;
        if (t.front() == '#' || t.front() == '%') {
            const std::string_view c = trim(t.substr(1));
            if (header_.ours && t.front() == '#' && c.rfind("end:", 0) == 0)
                check_end_line(c.substr(4), in_.line_number());
            continue;
        }
        if (end_seen_)
            throw InputError(in_.name(), in_.line_number(), "data after the '# end:' line");
        if (t.front() == '>') {
            ++segments_;
            if (!path.points.empty()) {
                pending_segment_ = true;
                pending_attrs_ = parse_attributes(t.substr(1));
                pending_line_ = in_.line_number();
                return true;
            }
            if (have_segment)
                ++empty_paths_;
            path.attrs = parse_attributes(t.substr(1));
            path.line = in_.line_number();
            have_segment = true;
            continue;
        }
        if (path.line == 0)
            path.line = in_.line_number();
        ++rows_;
        PathPoint p;
        const std::size_t base = path.extra.size();
        path.extra.resize(base + n_extra_);
        double* extra = path.extra.data() + base;
        // Our own streams: one pass over the line (parse_plain_fields); anything else, or a
        // value store_field refuses, takes the general path below, which names the error.
        bool fast = parse_plain_fields(t, need_, vals_.data());
        for (std::size_t c = 0; fast && c < need_; ++c)
            fast = (slot_[c] > kZ || slot_[c] < kX || in_coordinate_range(vals_[c])) &&
                   store_field(c, vals_[c], p, extra);
        if (!fast) {
            p = PathPoint{};
            parse_point(t, p, extra);
        }
        path.points.push_back(p);
    }
    done_ = true;
    check_stream_end();
    if (have_segment && path.points.empty())
        ++empty_paths_;
    return !path.points.empty();
}

void PathReader::check_end_line(std::string_view text, std::uint64_t at) {
    if (end_seen_)
        throw InputError(in_.name(), at, "a second '# end:' line");
    long long paths = -1, points = -1;
    for (const auto& [k, v] : parse_attributes(text)) {
        long long n = -1;
        if (!parse_int(v, n) || n < 0)
            n = -1;
        if (k == "paths")
            paths = n;
        else if (k == "points")
            points = n;
    }
    if (paths < 0 || points < 0)
        throw InputError(in_.name(), at, "malformed end line (expected '# end: paths=N points=M')");
    if (static_cast<std::uint64_t>(paths) != segments_ ||
        static_cast<std::uint64_t>(points) != rows_)
        throw InputError(in_.name(), at,
                         "the end line counts " + std::to_string(paths) + " paths and " +
                             std::to_string(points) + " points, the stream has " +
                             std::to_string(segments_) + " and " + std::to_string(rows_) +
                             " (lines lost or added)");
    end_seen_ = true;
}

void PathReader::check_stream_end() {
    if (!header_.ours && in_.line_number() == 0)
        in_.warn(0, "empty input: no path stream (did an upstream stage fail?)");
    if (!header_.ours || end_seen_)
        return;
    const std::string counts =
        std::to_string(segments_) + " paths and " + std::to_string(rows_) + " points";
    if (end_promised_)
        throw InputError(in_.name(), in_.line_number(),
                         "truncated path stream: it ends after " + counts +
                             " without the '# end:' line its header promises");
    in_.warn(in_.line_number(), "no '# end:' line (a stream written before end lines existed?): " +
                                    counts + " read; cannot tell whether the stream is complete");
}

std::vector<Path> PathReader::read_all() {
    std::vector<Path> out;
    Path p;
    while (next(p))
        out.push_back(std::move(p));
    return out;
}

std::string header_lines(const StreamHeader& h, const std::string& prefix) {
    std::string s;
    s += prefix + "scanpath-" + h.kind + " v" + std::to_string(h.version);
    if (h.kind == "paths")
        s += " end-line"; // PathWriter::finish() writes the end line
    s += "\n";
    if (h.kind == "paths") {
        s += prefix + "columns:";
        for (const auto& c : h.columns)
            s += " " + c;
        s += "\n";
    }
    // stats, at most 6 per line for readability
    for (std::size_t i = 0; i < h.stats.size(); i += 6) {
        s += prefix + "stats:";
        for (std::size_t k = i; k < h.stats.size() && k < i + 6; ++k)
            s += " " + h.stats[k].first + "=" + h.stats[k].second;
        s += "\n";
    }
    for (const auto& l : h.history)
        s += prefix + "history: " + l + "\n";
    return s;
}

PathWriter::PathWriter(Output& out, StreamHeader header) : out_(out), header_(std::move(header)) {
    header_.kind = "paths";
    header_.version = 1;
    std::size_t n_extra = 0;
    for (const auto& c : header_.columns) {
        int s = known_slot(c);
        if (s < 0)
            s = kExtra + static_cast<int>(n_extra++);
        slot_.push_back(s);
    }
}

void PathWriter::write_header() {
    if (PathChannel* ch = out_.channel())
        ch->put_header(header_lines(header_, "# "));
    else
        out_.write(header_lines(header_, "# "));
    header_written_ = true;
}

void PathWriter::hand_on(PathChannel& ch, const Path& path) {
    Path q;
    // the '>' line through its text form, the points as written and read back
    std::string line;
    for (const auto& [k, v] : path.attrs) {
        line += ' ';
        line += k;
        if (!v.empty()) {
            line += '=';
            line += v;
        }
    }
    q.attrs = parse_attributes(line);
    const std::size_t n = path.points.size();
    const std::size_t n_extra = n ? path.extra.size() / n : 0;
    std::size_t nh = 0; // extra columns of the header
    for (int sl : slot_)
        nh += sl >= kExtra;
    q.points.resize(n);
    q.extra.assign(n * nh, 0.0);
    auto fold = [](double v) { return v == 0.0 ? 0.0 : v; }; // −0 is written "0"
    for (std::size_t i = 0; i < n; ++i) {
        const PathPoint& p = path.points[i];
        PathPoint& o = q.points[i];
        for (int sl : slot_) {
            switch (sl) {
            case kX:
                o.x = fold(p.x);
                break;
            case kY:
                o.y = fold(p.y);
                break;
            case kZ:
                o.z = fold(p.z);
                break;
            case kInf:
                o.inf = p.inf;
                break;
            case kFeature:
                o.feature = p.feature;
                break;
            case kValue:
                o.value = fold(p.value);
                break;
            case kSteiner:
                o.steiner = p.steiner;
                break;
            default: {
                const std::size_t k = static_cast<std::size_t>(sl - kExtra);
                q.extra[i * nh + k] = fold(k < n_extra ? path.extra[i * n_extra + k] : 0.0);
            }
            }
        }
    }
    if (!ch.push(std::move(q)))
        throw OutputError("cannot write " + out_.name() + ": Broken pipe", true);
}

namespace {

// The path's "> key=value ..." line.
void append_attrs(std::string& b, const Path& path) {
    b += '>';
    for (const auto& [k, v] : path.attrs) {
        b += ' ';
        b += k;
        if (!v.empty()) {
            b += '=';
            b += v;
        }
    }
    b += '\n';
}

// Point i's row (columns in slot order, blank separated, newline ended) at q, the usual case:
// at most 1024 bytes (34 per column).
char* put_row(char* q, const std::vector<int>& slot, const Path& path, std::size_t i,
              std::size_t n_extra) {
    const PathPoint& p = path.points[i];
    for (std::size_t c = 0; c < slot.size(); ++c) {
        if (c)
            *q++ = ' ';
        switch (slot[c]) {
        case kX:
            q = put_number(q, p.x);
            break;
        case kY:
            q = put_number(q, p.y);
            break;
        case kZ:
            q = put_number(q, p.z);
            break;
        case kInf:
            *q++ = p.inf ? '1' : '0';
            break;
        case kFeature:
            q = std::to_chars(q, q + 8, static_cast<int>(p.feature)).ptr;
            break;
        case kValue:
            q = put_number(q, p.value);
            break;
        case kSteiner:
            *q++ = p.steiner ? '1' : '0';
            break;
        default: {
            const std::size_t k = static_cast<std::size_t>(slot[c] - kExtra);
            q = put_number(q, k < n_extra ? path.extra[i * n_extra + k] : 0.0);
        }
        }
    }
    *q++ = '\n';
    return q;
}

// The same row appended to b, for any number of columns.
void append_row(std::string& b, const std::vector<int>& slot, const Path& path, std::size_t i,
                std::size_t n_extra) {
    const PathPoint& p = path.points[i];
    for (std::size_t c = 0; c < slot.size(); ++c) {
        if (c)
            b += ' ';
        switch (slot[c]) {
        case kX:
            append_number(b, p.x);
            break;
        case kY:
            append_number(b, p.y);
            break;
        case kZ:
            append_number(b, p.z);
            break;
        case kInf:
            b += p.inf ? '1' : '0';
            break;
        case kFeature:
            append_int(b, static_cast<int>(p.feature));
            break;
        case kValue:
            append_number(b, p.value);
            break;
        case kSteiner:
            b += p.steiner ? '1' : '0';
            break;
        default: {
            const std::size_t k = static_cast<std::size_t>(slot[c] - kExtra);
            append_number(b, k < n_extra ? path.extra[i * n_extra + k] : 0.0);
        }
        }
    }
    b += '\n';
}

} // namespace

void PathWriter::write(const Path& path) {
    if (!header_written_)
        write_header();
    if (PathChannel* ch = out_.channel()) {
        hand_on(*ch, path);
        return;
    }
    ++paths_;
    points_ += path.points.size();
    std::string& b = out_.buf();
    append_attrs(b, path);
    const std::size_t n_extra = path.points.empty() ? 0 : path.extra.size() / path.points.size();
    // Usual case: each row formatted into a local buffer and appended once (the same text as
    // append_row).
    constexpr std::size_t kRow = 1024;
    const bool fits = slot_.size() * 34 + 2 <= kRow;
    char row[kRow];
    for (std::size_t i = 0; i < path.points.size(); ++i) {
        if (fits)
            b.append(row, put_row(row, slot_, path, i, n_extra));
        else
            append_row(b, slot_, path, i, n_extra);
        if (b.size() >= (1u << 20))
            out_.flush();
    }
    out_.maybe_flush();
}

void PathWriter::finish() {
    if (!header_written_)
        write_header();
    if (!out_.channel())
        out_.write("# end: paths=" + std::to_string(paths_) + " points=" + std::to_string(points_) +
                   "\n");
    out_.flush();
}

} // namespace scanpath::io
