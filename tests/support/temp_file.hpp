// temp_file.hpp: unique temporary file names for tests (ctest runs test cases in parallel
// processes, so names carry the pid).
#pragma once

#include <fstream>
#include <string>
#include <unistd.h>

namespace scanpath::testing {

inline std::string temp_name(const std::string& tag, const std::string& ext = ".txt") {
    static int k = 0;
    return std::string(SCANPATH_BINARY_DIR) + "/tmp_" + tag + "_" + std::to_string(::getpid()) +
           "_" + std::to_string(k++) + ext;
}

inline std::string temp_file(const std::string& content, const std::string& tag = "t") {
    const auto name = temp_name(tag);
    std::ofstream(name, std::ios::binary) << content;
    return name;
}

} // namespace scanpath::testing
