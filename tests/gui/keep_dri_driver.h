#pragma once
// Keeps Mesa's DRI driver loaded until exit in sanitizer builds (see the .cpp for why).
#include <string>

namespace semgrasp::test {

// `app` as a shell command that keeps the DRI driver loaded in that process too (sanitizer
// builds); `app` itself otherwise.
std::string sanitizedAppCommand(const std::string& app);

}  // namespace semgrasp::test
