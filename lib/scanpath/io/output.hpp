// output.hpp: buffered output to stdout or to a file that appears only when complete.
//
// For a named file the data goes to "<name>.tmp.<pid>" in the same directory and is renamed
// over <name> by commit(); if commit() is never reached (an error, an exception) the temporary
// is removed, so a failed run never leaves a half-written file.
// A name that is not a regular file (a device such as /dev/full or /dev/null, a FIFO) is
// written directly, never replaced: its write errors are OutputErrors like any other.
// Writing to a closed pipe throws OutputError with broken_pipe() = true.
// SIGINT, SIGTERM and SIGHUP remove the temporaries of the Outputs still open, then end the
// process as the signal would (install_signal_cleanup, called by cli::tool_main).
#pragma once

#include <string>
#include <string_view>

namespace scanpath::io {

class PathChannel;

class Output {
public:
    // name "-" or "" = stdout.
    explicit Output(std::string name);
    // No text: a PathWriter on this output hands its paths to `channel` (scanpath-paths);
    // commit() or destruction ends the stream. Other text written here is dropped.
    Output(PathChannel& channel, std::string display);
    PathChannel* channel() const { return channel_; }
    ~Output();
    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;

    // The buffer to append to; call maybe_flush() now and then.
    std::string& buf() { return buf_; }
    void write(std::string_view s) {
        buf_.append(s);
        maybe_flush();
    }
    void maybe_flush() {
        if (buf_.size() >= kFlushAt)
            flush();
    }
    void flush();
    // Flush, close, and rename the temporary into place. Idempotent.
    void commit();
    bool is_stdout() const { return fd_ == 1; }
    const std::string& name() const { return name_; }

private:
    static constexpr std::size_t kFlushAt = 1u << 20;
    std::string name_, tmp_; // tmp_ empty: written directly (stdout, a device, a FIFO)
    int fd_ = -1;
    int temp_slot_ = -1; // in the signal handler's list of temporaries
    bool committed_ = false;
    std::string buf_;
    PathChannel* channel_ = nullptr;
};

// Install (once per process) the SIGINT/SIGTERM/SIGHUP handler that unlinks the temporaries
// of all open Outputs and then ends the process with the same signal (status 128 + signal in
// a shell). Async-signal-safe: the handler only calls unlink, signal and raise.
void install_signal_cleanup();

// Write a whole string to a file atomically (temporary + rename). Throws OutputError.
void write_file_atomic(const std::string& name, std::string_view data);

} // namespace scanpath::io
