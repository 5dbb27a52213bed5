#pragma once
// JSON text as every reader of outside files takes it: parsed, or a FileError naming the file and
// saying it is not JSON. Private to core (see json_pose.h).
#include <nlohmann/json.hpp>
#include <string>

namespace semgrasp::json_io {

nlohmann::json parseText(const std::string& text, const std::string& context);

}  // namespace semgrasp::json_io
