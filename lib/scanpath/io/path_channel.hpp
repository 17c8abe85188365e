// path_channel.hpp: a path stream between two stages of one process (scanpath-paths): the
// writer's PathWriter hands each path on, the reader's PathReader takes it, instead of text
// through a pipe — the same paths and header as the text would give (the header and each
// path's '>' line go through their text form; point fields the header has no column for are
// left at their defaults, −0 becomes 0, as written and read back).
//
// Bounded (at most `depth` paths in flight), blocking. close(): end of stream (the writer is
// done); close(false): the writer failed — the reader sees the stream end there and failed()
// (a text reader would see a stream without its end line).
// abandon(): the reader is gone; the writer's next push fails (a broken pipe).
#pragma once

#include "scanpath/core/types.hpp"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace scanpath::io {

class PathChannel {
public:
    explicit PathChannel(std::size_t depth = 16) : depth_(depth < 1 ? 1 : depth) {}

    // writer side
    void put_header(std::string text);
    bool push(Path&& p);              // false: the reader is gone
    void close(bool complete = true); // the first call decides

    // reader side
    std::optional<std::string> header(); // nullopt: closed before any header
    bool pop(Path& p);                   // false: end of stream
    bool failed();                       // closed by a writer that failed
    void abandon();

private:
    std::mutex mu_;
    std::condition_variable cv_;
    std::deque<Path> q_;
    std::optional<std::string> header_;
    bool closed_ = false, abandoned_ = false, failed_ = false;
    std::size_t depth_;
};

} // namespace scanpath::io
