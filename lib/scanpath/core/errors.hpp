// errors.hpp: the exception types of scanpath. The library never prints and never exits;
// only cli::tool_main turns these into messages and exit codes.
//
// InputError   bad data, located: file name and 1-based line (0 = whole file) → exit 1
// UsageError   bad options or option combinations → exit 2
// OutputError  cannot write; broken_pipe() is true for EPIPE (ends quietly, exit 0)
// InternalError a broken invariant (SCANPATH_ASSERT) → exit 1, "please report"
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace scanpath {

class InputError : public std::runtime_error {
public:
    InputError(std::string file, std::uint64_t line, const std::string& what)
        : std::runtime_error(what), file_(std::move(file)), line_(line) {}
    const std::string& file() const { return file_; }
    std::uint64_t line() const { return line_; }
    // "file:line" (or "file" when line is 0)
    std::string where() const { return line_ ? file_ + ":" + std::to_string(line_) : file_; }

private:
    std::string file_;
    std::uint64_t line_;
};

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class OutputError : public std::runtime_error {
public:
    OutputError(const std::string& what, bool broken_pipe)
        : std::runtime_error(what), broken_pipe_(broken_pipe) {}
    bool broken_pipe() const { return broken_pipe_; }

private:
    bool broken_pipe_;
};

class InternalError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

[[noreturn]] void throw_internal(const char* cond, const std::string& msg, const char* file,
                                 int line);

} // namespace scanpath

#define SCANPATH_ASSERT(cond, msg)                                                                 \
    do {                                                                                           \
        if (!(cond))                                                                               \
            ::scanpath::throw_internal(#cond, (msg), __FILE__, __LINE__);                          \
    } while (0)
