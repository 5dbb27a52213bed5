#include "core/common/internal/json_text.h"

#include "core/common/error.h"

namespace semgrasp::json_io {

nlohmann::json parseText(const std::string& text, const std::string& context) {
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw FileError(context, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace semgrasp::json_io
