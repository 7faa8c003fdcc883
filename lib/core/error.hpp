#pragma once
// Errors shared by every tool. A tool prints them as `TOOL: error: WHAT (WHERE)`.
#include <stdexcept>
#include <string>

namespace sslkit {

// A runtime or data error: exit status 1.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, std::string where = {})
      : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }
  // "WHAT (WHERE)", or just "WHAT".
  std::string message() const;

 private:
  std::string where_;
};

// Bad input data (corrupt log, garbage datagram): exit status 1.
class DataError : public Error {
 public:
  using Error::Error;
};

// Bad command line or configuration given by the user: exit status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

// The downstream pipe closed; the tool ends quietly.
class BrokenPipe : public std::runtime_error {
 public:
  BrokenPipe() : std::runtime_error("broken pipe") {}
};

}  // namespace sslkit
