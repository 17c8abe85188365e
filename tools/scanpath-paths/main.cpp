// scanpath-paths: the streaming path stages (scanpath-split, tds-reduce, path-filter,
// bend-detect) side by side on threads of one process, each stage's paths handed to the next
// in memory instead of as text through a pipe: the same bytes as the pipe, without formatting
// and parsing every number two or three times. scan2mesh runs it.
//
//   scanpath-paths scanpath-split scan.xyz --plate auto ::: tds-reduce ::: path-filter \
//       ::: bend-detect -o paths.txt
//
// Each stage takes its own options, as the tool would (the history lines are the tools'),
// and logs, reports and fails under its own name. Only the first stage reads INPUT; a later
// stage's -o FILE writes its stream there instead of handing it on (the chain ends there).
// Like a pipe: a stage that stops ends its output stream where it is (the next stage sees the
// end), a stage whose reader stopped ends quietly. Exit status: the first stage's (in chain
// order) that was not 0; 0 when all were.
#include "scanpath/cli/path_tools.hpp"
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/io/path_channel.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

struct StageFn {
    const char* name;
    int (*main)(int, char**);
};
const StageFn kStages[] = {{"scanpath-split", scanpath::cli::scanpath_split_main},
                           {"tds-reduce", scanpath::cli::tds_reduce_main},
                           {"path-filter", scanpath::cli::path_filter_main},
                           {"bend-detect", scanpath::cli::bend_detect_main}};
constexpr int kStageCount = 4;

void usage(std::FILE* f) {
    std::fprintf(f,
                 "scanpath-paths: the streaming path stages side by side in one process, the "
                 "paths handed on in memory\n"
                 "Usage: scanpath-paths STAGE [OPTIONS] [::: STAGE [OPTIONS]]...\n"
                 "  STAGE: scanpath-split, tds-reduce, path-filter, bend-detect, in this order, "
                 "each at most once\n\n"
                 "Each stage takes the options of its tool (see STAGE --help); only the first "
                 "reads INPUT, the last\nwrites stdout (or -o FILE). The output is the same, "
                 "byte for byte, as the tools' in a pipe.\n\n"
                 "Example:\n  scanpath-paths scanpath-split scan.xyz --plate auto ::: tds-reduce "
                 "::: path-filter ::: bend-detect | scanpath-mesh path-triangulate ::: "
                 "feature-graph ::: trim-boundary -o mesh.ply\n\n"
                 "Exit status: 0 ok, 1 data or I/O error, 2 usage error (the first stage's, in "
                 "chain order, that was not 0).\n");
}

} // namespace

int main(int argc, char** argv) {
    std::signal(SIGPIPE, SIG_IGN);
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "-h" || args[0] == "--help") {
        usage(args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        std::printf("scanpath-paths %s\n", SCANPATH_VERSION);
        return 0;
    }
    struct Segment {
        int stage = 0;
        std::vector<std::string> args; // args[0]: the stage's name (its argv[0])
    };
    std::vector<Segment> seg;
    for (std::size_t i = 0; i < args.size();) {
        std::size_t j = i;
        while (j < args.size() && args[j] != ":::")
            ++j;
        if (j == i || (j + 1 == args.size())) {
            std::fprintf(stderr, "scanpath-paths: empty stage around ':::' (see --help)\n");
            return 2;
        }
        int k = 0;
        while (k < kStageCount && args[i] != kStages[k].name)
            ++k;
        if (k == kStageCount) {
            std::fprintf(stderr,
                         "scanpath-paths: unknown stage '%s' (scanpath-split, tds-reduce, "
                         "path-filter, bend-detect)\n",
                         args[i].c_str());
            return 2;
        }
        if (!seg.empty() && k <= seg.back().stage) {
            std::fprintf(stderr, "scanpath-paths: stage %s out of order (see --help)\n",
                         args[i].c_str());
            return 2;
        }
        Segment s;
        s.stage = k;
        s.args.assign(args.begin() + static_cast<std::ptrdiff_t>(i),
                      args.begin() + static_cast<std::ptrdiff_t>(j));
        seg.push_back(std::move(s));
        i = j < args.size() ? j + 1 : j;
    }
    const std::size_t n = seg.size();
    std::vector<std::unique_ptr<scanpath::io::PathChannel>> ch;
    for (std::size_t k = 0; k + 1 < n; ++k)
        ch.push_back(std::make_unique<scanpath::io::PathChannel>());
    std::vector<int> rc(n, 1);
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < n; ++k)
        threads.emplace_back([&, k] {
            scanpath::io::PathChannel* in = k ? ch[k - 1].get() : nullptr;
            scanpath::io::PathChannel* out = k + 1 < n ? ch[k].get() : nullptr;
            scanpath::cli::set_chain_links({in, out});
            std::vector<char*> av;
            for (auto& a : seg[k].args)
                av.push_back(a.data());
            av.push_back(nullptr);
            try {
                rc[k] = kStages[seg[k].stage].main(static_cast<int>(av.size() - 1), av.data());
            } catch (const std::exception& e) {
                std::fprintf(stderr, "%s: %s\n", kStages[seg[k].stage].name, e.what());
                rc[k] = 1;
            }
            // whatever the stage did: its stream ends (complete only when the stage succeeded:
            // a failed one's reader must not take a shorter stream for the whole), its reader
            // is gone
            if (out)
                out->close(rc[k] == 0);
            if (in)
                in->abandon();
        });
    for (auto& t : threads)
        t.join();
    for (int r : rc)
        if (r != 0)
            return r;
    return 0;
}
