// path_tools.hpp: the streaming path stages' entry points (tools/<name>/main.cpp), callable
// by their own executables and by scanpath-paths, which runs them side by side on threads
// of one process with the paths handed on in memory (cli::set_chain_links).
#pragma once

namespace scanpath::cli {

int scanpath_split_main(int argc, char** argv);
int tds_reduce_main(int argc, char** argv);
int path_filter_main(int argc, char** argv);
int bend_detect_main(int argc, char** argv);

} // namespace scanpath::cli
