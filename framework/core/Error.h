// Error: the one exception type for user-facing failures (bad scene, graph, VDB, glTF, EXR, command line,
// shader source). Programs catch it at the top, print what() and exit non-zero. Programming errors assert.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace ghost {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
template <typename... Args>
std::string concat(Args&&... args) {
    std::ostringstream os;
    (os << ... << std::forward<Args>(args));
    return os.str();
}
}  // namespace detail

// Throws ghost::Error with the arguments streamed together: fail("file '", path, "': expected ...").
template <typename... Args>
[[noreturn]] void fail(Args&&... args) {
    throw Error(detail::concat(std::forward<Args>(args)...));
}

}  // namespace ghost

// Internal invariant check that stays on in release builds; a failure is a bug in this program, not bad input.
#define GHOST_ASSERT(cond, ...)                                                                           \
    do {                                                                                                   \
        if (!(cond)) ::ghost::detail::assertFailed(#cond, __FILE__, __LINE__, ::ghost::detail::concat(__VA_ARGS__)); \
    } while (0)

namespace ghost::detail {
[[noreturn]] void assertFailed(const char* cond, const char* file, int line, const std::string& message);
}
