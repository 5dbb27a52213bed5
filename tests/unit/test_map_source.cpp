// One check of a map against the object it is used with (core/map/map_source.h), and one content
// hash: an object's is its canonical mesh's, computed, so nothing can set it by hand.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/map/map_source.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

TEST(MapSource, AMapIsBuiltOnTheMeshWhoseHashItRecorded) {
  const ObjectModel box = test::boxObject();
  MapMetadata meta;
  meta.objectName = "box";
  meta.objectHash = box.mesh.contentHash();
  EXPECT_EQ(box.contentHash(), box.mesh.contentHash()) << "the object's hash is its mesh's";
  EXPECT_TRUE(builtOn(meta, box));
  EXPECT_EQ(notBuiltOn(meta, box), "");
  EXPECT_NO_THROW(requireBuiltOn(meta, box, "box.sgmap"));

  ObjectModel moved = box;  // the same name, another mesh: a re-scan, an edit, another scale
  moved.mesh.vertices[0].z() += 0.001;
  EXPECT_NE(moved.contentHash(), box.contentHash()) << "the hash follows the mesh, never a stored copy";
  EXPECT_FALSE(builtOn(meta, moved));
  const std::string why = notBuiltOn(meta, moved);
  EXPECT_NE(why.find(meta.objectHash), std::string::npos) << why;
  EXPECT_NE(why.find(moved.contentHash()), std::string::npos) << why;
  EXPECT_NE(why.find("rebuild the map"), std::string::npos) << why;
  try {
    requireBuiltOn(meta, moved, "box.sgmap");
    ADD_FAILURE() << "accepted a map of another mesh";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("box.sgmap: was built on another mesh of box", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace semgrasp
