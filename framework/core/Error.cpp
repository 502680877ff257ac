#include "Error.h"

#include <cstdio>
#include <cstdlib>

namespace ghost::detail {

void assertFailed(const char* cond, const char* file, int line, const std::string& message) {
    std::fprintf(stderr, "internal error: %s:%d: assertion '%s' failed%s%s\n", file, line, cond,
                 message.empty() ? "" : ": ", message.c_str());
    std::abort();
}

}  // namespace ghost::detail
