// tool_main.hpp: the one entry point every scanpath executable goes through.
//
// It declares the common options (input, -o, -v/-q, --log-level, --report, --progress,
// --strict, --units), parses, builds an stderr logger, runs the tool's function, and maps
// exceptions to messages and exit codes:
//   0 ok (also: broken pipe on stdout — `| head` is not an error)
//   1 data, processing or I/O error  ("tool: file:line: what is wrong")
//   2 usage error (bad options)
// Output opened through Context::output() is committed (renamed into place) only on success.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_channel.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace scanpath::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitData = 1;
inline constexpr int kExitUsage = 2;

enum class Memory { PerPath, WholeInput };

struct ToolInfo {
    std::string name;    // executable name
    std::string purpose; // one line
    std::string example; // a working example pipeline for --help
    Memory memory = Memory::PerPath;
    std::string notes;         // extra paragraphs for --help (method, defaults, formats)
    bool default_input = true; // declare the positional [INPUT]
};

struct CommonOptions {
    std::string input = "-";
    std::string output = "-";
    std::string report;
    int verbose = 0;
    bool quiet = false;
    std::string log_level;
    bool progress = false;
    bool strict = false;
    std::string units = "mm";
    bool units_given = false;
};

// Millimetres per unit for mm|um|m|in|ft. Throws UsageError for anything else.
double mm_per_unit(const std::string& units);

// Rate-limited progress on stderr ("tool: phase 42%"), only when enabled.
class Progress {
public:
    Progress(bool enabled, std::string tool, std::string phase, std::uint64_t total);
    ~Progress();
    void update(std::uint64_t done) {
        if (enabled_ && (done & 0xfff) == 0)
            draw(done);
    }
    void draw(std::uint64_t done);
    void set_total(std::uint64_t total) { total_ = total; }

private:
    bool enabled_;
    std::string tool_, phase_;
    std::uint64_t total_;
    double last_ = -1;
    bool drawn_ = false;
};

class Context {
public:
    Context(const ToolInfo& info, const CommonOptions& common, spdlog::logger& log,
            std::string history);
    const CommonOptions& common;
    spdlog::logger& log;
    io::Json report;           // written to --report FILE on success (and on data error)
    const std::string history; // "tool version options" for the stream header

    io::LineReader& input(); // common.input, opened on first use
    io::Output& output();    // common.output, opened on first use
    // Units: --units when given, else the stream's (when known), else mm.
    std::string units(const std::optional<std::string>& from_stream) const;
    Progress progress(const std::string& phase, std::uint64_t total) const;
    bool progress_enabled() const;
    std::uint64_t warnings() const;

    // internal
    void commit();
    std::unique_ptr<io::LineReader> in_;
    std::atomic<const io::LineReader*> reader_{nullptr};
    std::unique_ptr<io::Output> out_;
    const ToolInfo& info_;
};

// scanpath-paths: a stage running on this thread reads stdin from `in` and writes stdout to
// `out` (the paths handed on in memory, see io/path_channel.hpp); null: the real ones.
struct ChainLinks {
    io::PathChannel* in = nullptr;
    io::PathChannel* out = nullptr;
};
void set_chain_links(ChainLinks links); // for the calling thread

int tool_main(int argc, char** argv, const ToolInfo& info,
              const std::function<void(CLI::App&, CommonOptions&)>& setup,
              const std::function<void(Context&)>& run);

// A whole-mesh stage (path-triangulate, feature-graph, trim-boundary) as a unit that can run
// alone (stage_main: the tool) or in a chain in one process (chain_main: scanpath-mesh), the
// mesh handed on in memory instead of as text; the bytes written are the same either way.
struct MeshStage {
    ToolInfo info;
    std::function<void(CLI::App&, CommonOptions&)> setup; // the tool's own options
    // The stage's work: `in` is the previous stage's mesh (may be moved from), or null to
    // read ctx.input(). Returns the output mesh (history line appended).
    std::function<MeshData(Context&, MeshData* in)> run;
    // Writes the output to ctx.output() (and any side files the options ask for).
    std::function<void(Context&, MeshData&)> write;
};

int stage_main(int argc, char** argv, const MeshStage& stage);

// "STAGE [OPTIONS] [::: STAGE [OPTIONS]]...": every stage parsed first (usage errors exit 2
// before any work), then run in order; only the first reads INPUT, the last writes its
// output, an earlier one writes only with -o FILE. Each stage logs, reports and fails
// under its own name; the first failure stops the chain with its exit status.
int chain_main(int argc, char** argv, const ToolInfo& info, const std::vector<MeshStage>& stages);

// The history line of a parsed app: "name version --opt=value ..." without I/O and logging
// options (so the same options give the same bytes whatever the file names). Options whose
// type_name is "FILE" or "INPUT" are left out too: declare file-valued options of a tool with
// ->type_name("FILE"). Flags are written bare ("--literal").
std::string history_line(const CLI::App& app, const std::string& name);

} // namespace scanpath::cli
