#include "scanpath/core/errors.hpp"

namespace scanpath {

void throw_internal(const char* cond, const std::string& msg, const char* file, int line) {
    std::string f = file;
    const auto pos = f.find("lib/scanpath/");
    if (pos != std::string::npos)
        f = f.substr(pos);
    throw InternalError("internal error (please report): " + msg + " [" + cond + "] at " + f + ":" +
                        std::to_string(line));
}

} // namespace scanpath
