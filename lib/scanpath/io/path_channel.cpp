#include "scanpath/io/path_channel.hpp"

namespace scanpath::io {

void PathChannel::put_header(std::string text) {
    {
        std::lock_guard<std::mutex> lock(mu_);
        header_ = std::move(text);
    }
    cv_.notify_all();
}

bool PathChannel::push(Path&& p) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return abandoned_ || q_.size() < depth_; });
    if (abandoned_)
        return false;
    q_.push_back(std::move(p));
    lock.unlock();
    cv_.notify_all();
    return true;
}

void PathChannel::close(bool complete) {
    {
        std::lock_guard<std::mutex> lock(mu_);
        if (!closed_)
            failed_ = !complete;
        closed_ = true;
    }
    cv_.notify_all();
}

bool PathChannel::failed() {
    std::lock_guard<std::mutex> lock(mu_);
    return failed_;
}

std::optional<std::string> PathChannel::header() {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return header_.has_value() || closed_; });
    return header_;
}

bool PathChannel::pop(Path& p) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return !q_.empty() || closed_; });
    if (q_.empty())
        return false;
    p = std::move(q_.front());
    q_.pop_front();
    lock.unlock();
    cv_.notify_all();
    return true;
}

void PathChannel::abandon() {
    {
        std::lock_guard<std::mutex> lock(mu_);
        abandoned_ = true;
        q_.clear();
    }
    cv_.notify_all();
}

} // namespace scanpath::io
