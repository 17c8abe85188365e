#include "scanpath/core/errors.hpp"
#include "scanpath/io/output.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <dirent.h>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::io;

namespace {
bool exists(const std::string& f) {
    struct stat st {};
    return ::stat(f.c_str(), &st) == 0;
}
// Files in the build directory whose name starts with `prefix`.
int count_with_prefix(const std::string& prefix) {
    const std::string dir = SCANPATH_BINARY_DIR;
    int n = 0;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            n += std::string(e->d_name).rfind(prefix, 0) == 0;
        ::closedir(d);
    }
    return n;
}
} // namespace

TEST_CASE("Output: a file appears only on commit; a failed run leaves nothing", "[io]") {
    const auto f = scanpath::testing::temp_name("out");
    {
        Output out(f);
        out.write("abc\n");
        out.flush();
        CHECK_FALSE(exists(f));
        CHECK(exists(f + ".tmp." + std::to_string(::getpid())));
    }
    CHECK_FALSE(exists(f));
    CHECK_FALSE(exists(f + ".tmp." + std::to_string(::getpid())));
    {
        Output out(f);
        out.write("abc\n");
        out.commit();
    }
    CHECK(exists(f));
    std::remove(f.c_str());
}

TEST_CASE("Output: /dev/full is written directly and its error reported", "[io]") {
    struct stat before {};
    if (::stat("/dev/full", &before) != 0 || !S_ISCHR(before.st_mode)) {
        WARN("no /dev/full device here: not tested");
        return;
    }
    bool threw = false;
    try {
        Output out("/dev/full");
        out.write("some data\n");
        out.commit();
    } catch (const OutputError& e) {
        threw = true;
        CHECK(std::string(e.what()) == "cannot write /dev/full: No space left on device");
        CHECK_FALSE(e.broken_pipe());
    }
    CHECK(threw);
    // the device is still there, not replaced by a renamed temporary
    struct stat st {};
    REQUIRE(::stat("/dev/full", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    CHECK_FALSE(exists("/dev/full.tmp." + std::to_string(::getpid())));
}

TEST_CASE("Output: /dev/null takes the output without a temporary", "[io]") {
    struct stat before {};
    if (::stat("/dev/null", &before) != 0 || !S_ISCHR(before.st_mode)) {
        WARN("/dev/null is not a device here (replaced by another program): not tested");
        return;
    }
    Output out("/dev/null");
    out.write("x\n");
    CHECK_NOTHROW(out.commit());
    struct stat st {};
    REQUIRE(::stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
}

TEST_CASE("Output: a missing directory is an OutputError naming the file", "[io]") {
    const std::string f = std::string(SCANPATH_BINARY_DIR) + "/no/such/dir/out.txt";
    try {
        Output out(f);
        FAIL("no error");
    } catch (const OutputError& e) {
        CHECK(std::string(e.what()) == "cannot create " + f + ": No such file or directory");
    }
}

TEST_CASE("Output: SIGTERM and SIGINT remove the temporaries", "[io]") {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
        const std::string tag = "tmp_sig_" + std::to_string(sig) + "_";
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            std::signal(sig, SIG_DFL); // as a shell's foreground job has it
            install_signal_cleanup();
            Output a(std::string(SCANPATH_BINARY_DIR) + "/" + tag + "a.txt");
            Output b(std::string(SCANPATH_BINARY_DIR) + "/" + tag + "b.txt");
            a.write("partial");
            a.flush();
            std::raise(sig);
            ::_exit(0); // not reached
        }
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == sig);
        CHECK(count_with_prefix(tag) == 0);
    }
}
