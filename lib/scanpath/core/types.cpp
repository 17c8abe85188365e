#include "scanpath/core/types.hpp"

#include "scanpath/io/format_number.hpp"

#include <charconv>

namespace scanpath {

std::optional<std::string> get_attr(const Attributes& a, std::string_view key) {
    for (const auto& [k, v] : a)
        if (k == key)
            return v;
    return std::nullopt;
}

void set_attr(Attributes& a, std::string_view key, std::string value) {
    for (auto& [k, v] : a)
        if (k == key) {
            v = std::move(value);
            return;
        }
    a.emplace_back(std::string(key), std::move(value));
}

bool StreamHeader::is_known_column(std::string_view n) {
    return n == "x" || n == "y" || n == "z" || n == "inf" || n == "feature" || n == "value" ||
           n == "steiner";
}

std::vector<std::string> StreamHeader::extra_columns() const {
    std::vector<std::string> out;
    for (const auto& c : columns)
        if (!is_known_column(c))
            out.push_back(c);
    return out;
}

bool StreamHeader::has_column(std::string_view name) const {
    for (const auto& c : columns)
        if (c == name)
            return true;
    return false;
}

void StreamHeader::add_column(std::string_view name) {
    if (!has_column(name))
        columns.emplace_back(name);
}

std::optional<std::string> StreamHeader::stat(std::string_view key) const {
    for (const auto& [k, v] : stats)
        if (k == key)
            return v;
    return std::nullopt;
}

std::optional<double> StreamHeader::stat_number(std::string_view key) const {
    auto s = stat(key);
    if (!s)
        return std::nullopt;
    double v = 0;
    if (!io::parse_double(*s, v))
        return std::nullopt;
    return v;
}

void StreamHeader::set_stat(std::string_view key, std::string value) {
    for (auto& [k, v] : stats)
        if (k == key) {
            v = std::move(value);
            return;
        }
    stats.emplace_back(std::string(key), std::move(value));
}

void StreamHeader::set_stat(std::string_view key, double value) {
    set_stat(key, io::format_number(value));
}

void StreamHeader::erase_stat(std::string_view key) {
    for (auto it = stats.begin(); it != stats.end(); ++it)
        if (it->first == key) {
            stats.erase(it);
            return;
        }
}

} // namespace scanpath
