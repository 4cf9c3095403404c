#pragma once
/// @file expect_input_error.hpp
/// expect_input_error(f): runs f, which must throw hamr::InputError, and
/// returns the error so that the test can check its file, element and problem.

#include <gtest/gtest.h>

#include <exception>

#include "hamr/core/error.hpp"

namespace hamr::test {

template <class F>
InputError expect_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected hamr::InputError, got another exception: " << e.what();
    return InputError("", "", "");
  }
  ADD_FAILURE() << "expected hamr::InputError, nothing was thrown";
  return InputError("", "", "");
}

}  // namespace hamr::test
