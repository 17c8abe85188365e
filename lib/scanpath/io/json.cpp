#include "scanpath/io/json.hpp"

#include "scanpath/io/format_number.hpp"

#include <cmath>

namespace scanpath::io {

Json& Json::operator[](std::string_view key) {
    if (is_null())
        v_ = Object{};
    auto& o = std::get<Object>(v_);
    for (auto& [k, v] : o)
        if (k == key)
            return v;
    o.emplace_back(std::string(key), Json());
    return o.back().second;
}

void Json::push_back(Json v) {
    if (is_null())
        v_ = Array{};
    std::get<Array>(v_).push_back(std::move(v));
}

namespace {
void escape(std::string& out, const std::string& s) {
    out += '"';
    for (unsigned char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        default:
            if (c < 0x20) {
                static const char* hex = "0123456789abcdef";
                out += "\\u00";
                out += hex[c >> 4];
                out += hex[c & 15];
            } else {
                out += static_cast<char>(c);
            }
        }
    }
    out += '"';
}
} // namespace

void Json::dump_to(std::string& out, int indent, int depth) const {
    const std::string pad =
        indent ? "\n" + std::string(static_cast<std::size_t>(indent * (depth + 1)), ' ') : "";
    const std::string pad_end =
        indent ? "\n" + std::string(static_cast<std::size_t>(indent * depth), ' ') : "";
    if (std::holds_alternative<std::nullptr_t>(v_)) {
        out += "null";
    } else if (auto b = std::get_if<bool>(&v_)) {
        out += *b ? "true" : "false";
    } else if (auto d = std::get_if<double>(&v_)) {
        if (std::isfinite(*d))
            append_number(out, *d);
        else
            out += "null";
    } else if (auto i = std::get_if<std::int64_t>(&v_)) {
        append_int(out, *i);
    } else if (auto s = std::get_if<std::string>(&v_)) {
        escape(out, *s);
    } else if (auto a = std::get_if<Array>(&v_)) {
        if (a->empty()) {
            out += "[]";
            return;
        }
        out += '[';
        for (std::size_t k = 0; k < a->size(); ++k) {
            if (k)
                out += ',';
            out += pad;
            (*a)[k].dump_to(out, indent, depth + 1);
        }
        out += pad_end;
        out += ']';
    } else if (auto o = std::get_if<Object>(&v_)) {
        if (o->empty()) {
            out += "{}";
            return;
        }
        out += '{';
        for (std::size_t k = 0; k < o->size(); ++k) {
            if (k)
                out += ',';
            out += pad;
            escape(out, (*o)[k].first);
            out += indent ? ": " : ":";
            (*o)[k].second.dump_to(out, indent, depth + 1);
        }
        out += pad_end;
        out += '}';
    }
}

std::string Json::dump(int indent) const {
    std::string s;
    dump_to(s, indent, 0);
    s += '\n';
    return s;
}

} // namespace scanpath::io
