// Asserting on error messages: the message of the exception a call throws,
// and EXPECT_CONTAINS(text, part). Header-only.
#pragma once

#include <exception>
#include <functional>
#include <string>

#include <gtest/gtest.h>

namespace mh::test {

// The message of the exception `fn` throws; a test failure if it throws none.
inline std::string message_of(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const std::exception& e) {
        return e.what();
    }
    ADD_FAILURE() << "no exception";
    return {};
}

}  // namespace mh::test

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << "message: " << (text)
