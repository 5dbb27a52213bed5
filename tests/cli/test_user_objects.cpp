// An object a person saved in the app (in userModelsDir(), the XDG data folder) is found by name
// from the command line too, after the bundled ones, as the app finds it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/cli/commands.h"
#include "core/mesh/object_model.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/object_writer.h"

namespace semgrasp {
namespace {

TEST(UserObjects, AnObjectSavedInTheAppIsNamedFromTheCli) {
  const std::string data = test::tempDir("user-objects");
  const char* before = std::getenv("XDG_DATA_HOME");
  const std::string saved = before != nullptr ? before : "";
  setenv("XDG_DATA_HOME", data.c_str(), 1);
  EXPECT_EQ(userModelsDir(), data + "/SemGrasp/SemGrasp");
  EXPECT_TRUE(test::refused({"grasp", "--object", "my_bar", "--approach", "0,270"}, cli::kExitInput, "nor one of yours in"));
  shapes::writeGeneratedObject(shapes::buildBarHandle({}, "my_bar", "target", "test object"), userModelsDir() + "/objects");
  EXPECT_EQ(loadObject("my_bar", defaultModelsDir()).info.objectClass, "handle");
  EXPECT_EQ(cli::runSemgrasp({"grasp", "--object", "my_bar", "--approach", "0,270", "--roll", "90"}), 0);
  // A bundled name still means the bundled object.
  shapes::writeGeneratedObject(shapes::buildBarHandle({}, "handle_bar", "target", "test object"), userModelsDir() + "/objects");
  EXPECT_EQ(loadObject("handle_bar", defaultModelsDir()).info.meshPath.rfind(defaultModelsDir(), 0), 0u);
  if (before != nullptr) setenv("XDG_DATA_HOME", saved.c_str(), 1);
  else unsetenv("XDG_DATA_HOME");
}

}  // namespace
}  // namespace semgrasp
