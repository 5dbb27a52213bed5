#pragma once
// A whole number read from outside JSON. nlohmann's get<int>() turns 1e35 into an int by a cast
// whose result is undefined (found by fuzz_grasp_json after 2.3 million inputs), so every integer
// of a file is read here instead. Private to core (see json_pose.h).
#include <nlohmann/json.hpp>
#include <string>

namespace semgrasp::json_io {

// `v` as an int: an integer, or a number with no fraction, within int's range. Otherwise throws
// std::runtime_error naming `what`; the readers turn it into a FileError naming their file.
int wholeNumber(const nlohmann::json& v, const std::string& what);

// object[key] as wholeNumber, or `fallback` when the key is absent.
int wholeNumber(const nlohmann::json& object, const char* key, int fallback);

}  // namespace semgrasp::json_io
