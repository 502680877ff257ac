// ErrorOf: the message of the ghost::Error a piece of code throws, for tests of bad input (header only).
#pragma once

#include <functional>
#include <string>

#include "core/Error.h"

namespace ghost::test {

// The message of the ghost::Error that `f` throws ("" when it does not throw).
inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace ghost::test
