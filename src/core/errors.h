#pragma once
#include <stdexcept>
#include <string>

namespace seamline {

// An error a user can act on; what() is the whole message, in plain words.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// The user cancelled long work; not a failure of the input.
class CancelledError : public Error {
 public:
  CancelledError() : Error("cancelled by the user") {}
};

}  // namespace seamline
