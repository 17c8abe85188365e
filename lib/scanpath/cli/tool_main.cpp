#include "scanpath/cli/tool_main.hpp"

#include "scanpath/core/errors.hpp"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>
#include <unistd.h>

#ifndef SCANPATH_VERSION
#define SCANPATH_VERSION "0.0.0"
#endif

namespace scanpath::cli {

namespace {

void report_error(const std::string& tool, const std::string& msg) {
    std::fprintf(stderr, "%s: %s\n", tool.c_str(), msg.c_str());
}

// Counts warnings so --strict can turn them into exit 1.
class CountingSink : public spdlog::sinks::base_sink<std::mutex> {
public:
    std::atomic<std::uint64_t> warnings{0};

protected:
    void sink_it_(const spdlog::details::log_msg& msg) override {
        if (msg.level == spdlog::level::warn)
            ++warnings;
    }
    void flush_() override {}
};

// per thread: the stages of scanpath-paths run side by side on threads of one process
thread_local std::shared_ptr<CountingSink> g_counter;
thread_local ChainLinks g_links;

double now_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

} // namespace

double mm_per_unit(const std::string& u) {
    if (u == "mm")
        return 1.0;
    if (u == "um")
        return 0.001;
    if (u == "m")
        return 1000.0;
    if (u == "in")
        return 25.4;
    if (u == "ft")
        return 304.8;
    throw UsageError("--units: unknown unit '" + u + "' (mm, um, m, in, ft)");
}

Progress::Progress(bool enabled, std::string tool, std::string phase, std::uint64_t total)
    : enabled_(enabled), tool_(std::move(tool)), phase_(std::move(phase)), total_(total) {}

Progress::~Progress() {
    if (drawn_)
        std::fprintf(stderr, "\r\033[K");
}

void Progress::draw(std::uint64_t done) {
    const double t = now_s();
    if (last_ >= 0 && t - last_ < 0.5)
        return;
    last_ = t;
    drawn_ = true;
    if (total_)
        std::fprintf(stderr, "\r%s: %s %3.0f%%", tool_.c_str(), phase_.c_str(),
                     100.0 * static_cast<double>(done) / static_cast<double>(total_));
    else
        std::fprintf(stderr, "\r%s: %s %llu", tool_.c_str(), phase_.c_str(),
                     static_cast<unsigned long long>(done));
    std::fflush(stderr);
}

Context::Context(const ToolInfo& info, const CommonOptions& c, spdlog::logger& l, std::string h)
    : common(c), log(l), history(std::move(h)), info_(info) {}

io::LineReader& Context::input() {
    if (!in_) {
        if (g_links.in && (common.input.empty() || common.input == "-"))
            in_ = std::make_unique<io::LineReader>(*g_links.in, "<stdin>");
        else
            in_ = std::make_unique<io::LineReader>(common.input);
        in_->set_warning_sink([this](const std::string& m) { log.warn("{}", m); });
        reader_.store(in_.get());
    }
    return *in_;
}

io::Output& Context::output() {
    if (!out_) {
        if (g_links.out && (common.output.empty() || common.output == "-"))
            out_ = std::make_unique<io::Output>(*g_links.out, "<stdout>");
        else
            out_ = std::make_unique<io::Output>(common.output);
    }
    return *out_;
}

std::string Context::units(const std::optional<std::string>& from_stream) const {
    if (common.units_given || !from_stream)
        return common.units;
    mm_per_unit(*from_stream);
    return *from_stream;
}

bool Context::progress_enabled() const {
    return !common.quiet && (common.progress || ::isatty(STDERR_FILENO));
}

Progress Context::progress(const std::string& phase, std::uint64_t total) const {
    return Progress(progress_enabled(), info_.name, phase, total);
}

std::uint64_t Context::warnings() const {
    return g_counter ? g_counter->warnings.load() : 0;
}

void Context::commit() {
    if (out_)
        out_->commit();
}

void set_chain_links(ChainLinks links) {
    g_links = links;
}

std::string history_line(const CLI::App& app, const std::string& name) {
    static const std::set<std::string> skip = {"--output", "--report",    "--verbose",
                                               "--quiet",  "--log-level", "--progress",
                                               "--help",   "--version",   "--help-all"};
    std::string s = name + " " + SCANPATH_VERSION;
    for (const CLI::Option* o : app.get_options()) {
        if (o->get_positional() && o->get_lnames().empty())
            continue;
        if (o->count() == 0 || o->get_lnames().empty())
            continue;
        const std::string lname = "--" + o->get_lnames().front();
        if (skip.count(lname))
            continue;
        // File names do not belong in the data: options typed FILE or INPUT are left out.
        const std::string tn = o->get_type_name();
        if (tn == "FILE" || tn == "INPUT")
            continue;
        if (o->get_expected_max() == 0) { // a flag
            s += " " + lname;
            continue;
        }
        std::string v;
        for (const auto& r : o->results())
            v += (v.empty() ? "" : ",") + r;
        s += " " + lname + "=" + v;
    }
    return s;
}

namespace {

// The options every tool has; returns --units (to know whether it was given).
CLI::Option* declare_common(CLI::App& app, const ToolInfo& info, CommonOptions& common) {
    app.set_version_flag("--version", info.name + " " + SCANPATH_VERSION);
    if (info.default_input)
        app.add_option("input", common.input, "Input file; '-' or absent reads stdin")
            ->type_name("INPUT");
    app.add_option("-o,--output", common.output, "Output file; '-' or absent writes stdout")
        ->type_name("FILE");
    app.add_flag("-v,--verbose", common.verbose, "More log output on stderr (-v info, -vv debug)");
    app.add_flag("-q,--quiet", common.quiet, "Errors only on stderr");
    app.add_option("--log-level", common.log_level, "trace|debug|info|warn|error|off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
    app.add_option("--report", common.report, "Write a JSON summary of the run to FILE")
        ->type_name("FILE");
    app.add_flag("--progress", common.progress,
                 "Progress on stderr even when it is not a terminal");
    app.add_flag("--strict", common.strict, "Turn data warnings into exit status 1");
    return app
        .add_option("--units", common.units,
                    "Units of the data: mm|um|m|in|ft (scales the mm constants; "
                    "default: the stream's, else mm)")
        ->check(CLI::IsMember({"mm", "um", "m", "in", "ft"}));
}

std::string help_footer(const ToolInfo& info) {
    std::string footer;
    if (!info.notes.empty())
        footer += info.notes + "\n\n";
    footer += "Example:\n  " + info.example + "\n\n";
    footer += std::string("Memory: ") +
              (info.memory == Memory::PerPath ? "per path (streaming)" : "whole input") + "\n";
    footer += "Exit status: 0 ok, 1 data or I/O error, 2 usage error.\n";
    return footer;
}

// A logger named after the tool on stderr, with a fresh warning counter.
std::shared_ptr<spdlog::logger> make_logger(const ToolInfo& info, const CommonOptions& common) {
    auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    g_counter = std::make_shared<CountingSink>();
    auto log =
        std::make_shared<spdlog::logger>(info.name, spdlog::sinks_init_list{sink, g_counter});
    log->set_pattern("%n: %l: %v");
    spdlog::level::level_enum lvl = spdlog::level::warn;
    if (common.verbose == 1)
        lvl = spdlog::level::info;
    else if (common.verbose >= 2)
        lvl = spdlog::level::debug;
    if (common.quiet)
        lvl = spdlog::level::err;
    if (!common.log_level.empty())
        lvl = spdlog::level::from_str(common.log_level);
    log->set_level(lvl);
    // (not in a scanpath-paths stage: the stages on other threads would swap it under each
    // other; nothing logs through the default logger anyway)
    if (!g_links.in && !g_links.out)
        spdlog::set_default_logger(log);
    return log;
}

// The input's name for messages about it: the reader's, else the option's.
std::string input_name(const Context& ctx) {
    if (ctx.in_)
        return ctx.in_->name();
    const std::string& in = ctx.common.input;
    return in.empty() || in == "-" ? std::string("<stdin>") : in;
}

// Runs one parsed tool: context, input progress, report, exceptions → messages and codes.
int run_parsed(const ToolInfo& info, const CommonOptions& common, const std::string& history,
               const std::function<void(Context&)>& run) {
    auto log = make_logger(info, common);
    Context ctx(info, common, *log, history);
    ctx.report["tool"] = info.name;
    ctx.report["version"] = SCANPATH_VERSION;
    ctx.report["options"] = ctx.history;
    auto write_report = [&](const char* status) {
        if (common.report.empty())
            return;
        ctx.report["status"] = status;
        ctx.report["warnings"] = static_cast<unsigned long long>(ctx.warnings());
        try {
            io::write_file_atomic(common.report, ctx.report.dump());
        } catch (const std::exception& e) {
            report_error(info.name, e.what());
        }
    };
    // Input progress for every tool: a watcher thread shows how much of the input has been
    // read, on stderr, only when enabled (terminal or --progress). Tools with long phases of
    // their own add Context::progress on top.
    std::mutex pm;
    std::condition_variable pcv;
    bool pdone = false;
    std::thread watcher;
    if (ctx.progress_enabled()) {
        watcher = std::thread([&] {
            Progress p(true, info.name, "reading input", 0);
            std::unique_lock<std::mutex> lk(pm);
            std::uint64_t seen = 0; // no redraw once reading stops (the compute phases draw)
            while (!pcv.wait_for(lk, std::chrono::milliseconds(500), [&] { return pdone; })) {
                const io::LineReader* r = ctx.reader_.load();
                if (!r || r->bytes_read() == 0 || r->bytes_read() == seen)
                    continue;
                seen = r->bytes_read();
                if (r->size() && r->bytes_read() >= r->size())
                    continue;
                p.set_total(r->size());
                p.draw(r->size() ? r->bytes_read() : r->bytes_read() >> 20);
            }
        });
    }
    auto stop_watcher = [&] {
        if (watcher.joinable()) {
            {
                std::lock_guard<std::mutex> lk(pm);
                pdone = true;
            }
            pcv.notify_all();
            watcher.join();
        }
    };
    struct Joiner {
        std::function<void()> f;
        ~Joiner() { f(); }
    } joiner{stop_watcher};
    try {
        mm_per_unit(common.units);
        run(ctx);
        stop_watcher();
        if (common.strict && ctx.warnings() > 0) { // before the commit: no output file then
            report_error(info.name, std::to_string(ctx.warnings()) + " warning(s) with --strict");
            write_report("error");
            return kExitData;
        }
        ctx.commit();
        write_report("ok");
        return kExitOk;
    } catch (const OutputError& e) {
        if (e.broken_pipe())
            return kExitOk;
        report_error(info.name, e.what());
    } catch (const InputError& e) {
        // a check on the data in memory (a mesh's topology) names no file: it is the input's
        const std::string where =
            e.file().empty() ? InputError(input_name(ctx), e.line(), "").where() : e.where();
        report_error(info.name, where + ": " + e.what());
        write_report("error");
    } catch (const UsageError& e) {
        report_error(info.name, std::string(e.what()) + " (see --help)");
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        report_error(info.name, input_name(ctx) + ": out of memory");
    } catch (const std::exception& e) {
        report_error(info.name, e.what());
        write_report("error");
    }
    return kExitData;
}

} // namespace

int tool_main(int argc, char** argv, const ToolInfo& info,
              const std::function<void(CLI::App&, CommonOptions&)>& setup,
              const std::function<void(Context&)>& run) {
    std::signal(SIGPIPE, SIG_IGN);
    io::install_signal_cleanup();
    CLI::App app{info.purpose, info.name};
    CommonOptions common;
    auto* units = declare_common(app, info, common);
    setup(app, common);
    app.footer(help_footer(info));
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        report_error(info.name, std::string(e.what()) + " (see --help)");
        return kExitUsage;
    }
    common.units_given = units->count() > 0;
    return run_parsed(info, common, history_line(app, info.name), run);
}

int stage_main(int argc, char** argv, const MeshStage& stage) {
    return tool_main(argc, argv, stage.info, stage.setup, [&](Context& ctx) {
        MeshData m = stage.run(ctx, nullptr);
        stage.write(ctx, m);
    });
}

int chain_main(int argc, char** argv, const ToolInfo& info, const std::vector<MeshStage>& stages) {
    std::signal(SIGPIPE, SIG_IGN);
    io::install_signal_cleanup();
    std::vector<std::string> args(argv + 1, argv + argc);
    std::string names;
    for (const auto& st : stages)
        names += (names.empty() ? "" : ", ") + st.info.name;
    if (args.empty() || args[0] == "-h" || args[0] == "--help") {
        std::printf("%s\nUsage: %s STAGE [OPTIONS] [::: STAGE [OPTIONS]]...\n  STAGE: %s, in "
                    "this order, each at most once\n\n%s",
                    info.purpose.c_str(), info.name.c_str(), names.c_str(),
                    help_footer(info).c_str());
        return args.empty() ? kExitUsage : kExitOk;
    }
    if (args[0] == "--version") {
        std::printf("%s %s\n", info.name.c_str(), SCANPATH_VERSION);
        return kExitOk;
    }
    // Segments between ":::", each "STAGE options...".
    struct Segment {
        std::size_t stage;
        std::vector<std::string> args;
        std::unique_ptr<CLI::App> app;
        CommonOptions common;
        std::string history;
        bool write = false;
    };
    std::vector<Segment> seg;
    for (std::size_t i = 0; i < args.size();) {
        std::size_t j = i;
        while (j < args.size() && args[j] != ":::")
            ++j;
        if (j == i) {
            report_error(info.name, "empty stage between ':::' (see --help)");
            return kExitUsage;
        }
        std::size_t k = 0;
        while (k < stages.size() && stages[k].info.name != args[i])
            ++k;
        if (k == stages.size()) {
            report_error(info.name, "unknown stage '" + args[i] + "' (" + names + ")");
            return kExitUsage;
        }
        if (!seg.empty() && k <= seg.back().stage) {
            report_error(info.name, "stage " + args[i] + " out of order (" + names + ")");
            return kExitUsage;
        }
        Segment s;
        s.stage = k;
        s.args.assign(args.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                      args.begin() + static_cast<std::ptrdiff_t>(j));
        seg.push_back(std::move(s));
        i = j < args.size() ? j + 1 : j;
        if (j + 1 == args.size()) {
            report_error(info.name, "nothing after the last ':::' (see --help)");
            return kExitUsage;
        }
    }
    // Parse every stage before any work: a usage error anywhere stops the chain at once.
    for (std::size_t n = 0; n < seg.size(); ++n) {
        auto& s = seg[n];
        const MeshStage& st = stages[s.stage];
        s.app = std::make_unique<CLI::App>(st.info.purpose, st.info.name);
        auto* units = declare_common(*s.app, st.info, s.common);
        st.setup(*s.app, s.common);
        s.app->footer(help_footer(st.info));
        std::vector<std::string> rev(s.args.rbegin(), s.args.rend());
        try {
            s.app->parse(rev);
        } catch (const CLI::Success& e) {
            return s.app->exit(e);
        } catch (const CLI::ParseError& e) {
            report_error(st.info.name, std::string(e.what()) + " (see --help)");
            return kExitUsage;
        }
        s.common.units_given = units->count() > 0;
        if (n > 0 && s.common.input != "-") {
            report_error(st.info.name, "in a chain only the first stage reads INPUT (see --help)");
            return kExitUsage;
        }
        // The last stage writes its output (stdout by default); an earlier one only with -o.
        s.write = n + 1 == seg.size() || s.common.output != "-";
        s.history = history_line(*s.app, st.info.name);
    }
    MeshData carry;
    for (std::size_t n = 0; n < seg.size(); ++n) {
        auto& s = seg[n];
        const MeshStage& st = stages[s.stage];
        const int rc = run_parsed(st.info, s.common, s.history, [&](Context& ctx) {
            MeshData m = st.run(ctx, n ? &carry : nullptr);
            if (s.write)
                st.write(ctx, m);
            carry = std::move(m);
        });
        if (rc != kExitOk)
            return rc;
    }
    return kExitOk;
}

} // namespace scanpath::cli
