#pragma once
/// @file error.hpp
/// The one exception type hamr throws for bad input. Its message is a single
/// line "FILE: ELEMENT: PROBLEM" so that the command-line tool (and the Python
/// module's hamr.InputError) can print it as is and exit non-zero: the parts
/// are joined and then made one line (hamr::one_line, escape.hpp), whatever
/// bytes a file name, a key or a name brought into them; file(), element()
/// and problem() keep the parts as given.

#include <stdexcept>
#include <string>

#include "hamr/core/escape.hpp"

namespace hamr {

/// Bad input: names the file, the element inside it and the problem.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string element, std::string problem)
      : std::runtime_error(compose(file, element, problem)),
        file_(std::move(file)),
        element_(std::move(element)),
        problem_(std::move(problem)) {}

  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string compose(const std::string& f, const std::string& e, const std::string& p) {
    std::string out = f.empty() ? std::string("<input>") : f;
    if (!e.empty()) out += ": " + e;
    return one_line(out + ": " + p);
  }
  std::string file_, element_, problem_;
};

/// A numerical failure of a well-posed computation (a divergent simulation,
/// a Riccati equation without a stabilising solution, ...).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hamr
