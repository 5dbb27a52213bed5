#pragma once
// SemGrasp's one exception hierarchy. Bad user input (files, parameters) throws one of these
// with a message that names the file and the problem; programmer errors are asserts.
#include <stdexcept>
#include <string>

namespace semgrasp {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that cannot be read, parsed or trusted. what() is "<path>: <problem>".
class FileError : public Error {
 public:
  FileError(const std::string& path, const std::string& problem)
      : Error(path + ": " + problem), path_(path), problem_(problem) {}
  const std::string& path() const { return path_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  std::string problem_;
};

// A parameter out of its valid range or an unknown name.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A command line that cannot be read as the command's: an unknown option or subcommand, a
// missing or malformed value, options that exclude each other. (The CLI exits 2 for these and
// 3 for an InvalidArgument or FileError about what a well-formed command line names.)
class UsageError : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

// Work stopped because the caller asked (progress callback returned false).
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace semgrasp
