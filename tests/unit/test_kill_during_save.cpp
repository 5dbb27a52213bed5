// Every save under SIGKILL at random points: a child process saves two versions of one file in
// turn, and is killed after a seeded random delay, again and again. Afterwards the file is the
// old version or the new one, never a torn one. A kill in the instant between naming the
// temporary and renaming it leaves the name behind (counted and printed); the next save of that
// file removes it, and the test checks that none is left then.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "app/cli/output.h"
#include "core/common/atomic_file.h"
#include "core/common/image_png.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "core/mesh/object_model.h"
#include "core/mesh/object_setup.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
namespace fs = std::filesystem;

constexpr int kKills = 20;

struct KillCounts {
  int kills = 0, torn = 0, leftovers = 0;
};

// Kills a child that alternates save(0) and save(1) kKills times; `files` are what must be whole.
KillCounts killWhileSaving(const std::string& dir, const std::vector<std::string>& files, const std::function<void(int)>& save,
                           unsigned seed) {
  save(0);
  std::vector<std::string> version0, version1;
  for (const auto& f : files) version0.push_back(readFileBytes(f));
  save(1);
  for (const auto& f : files) version1.push_back(readFileBytes(f));
  bool differ = false;  // a file both versions share (an object's mesh) must stay whole too
  for (size_t i = 0; i < files.size(); ++i) differ = differ || version0[i] != version1[i];
  EXPECT_TRUE(differ) << dir << ": the two versions must differ";
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> delayUs(500, 30000);
  KillCounts k;
  std::set<std::string> left;  // by name: the next child may be killed before its first save sweeps
  for (int round = 0; round < kKills; ++round) {
    const pid_t child = fork();
    if (child == 0) {
      for (int i = 0;; ++i) save(i % 2);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(delayUs(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ++k.kills;
    for (size_t i = 0; i < files.size(); ++i) {
      const std::string now = readFileBytes(files[i]);
      if (now != version0[i] && now != version1[i]) ++k.torn;
    }
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      bool known = false;
      for (const auto& f : files) known = known || fs::path(f).filename() == name;
      if (!known && name.find(".tmp.") != std::string::npos) left.insert(name);
    }
  }
  k.leftovers = static_cast<int>(left.size());
  // One left in the instant between naming and renaming goes with the next save's sweep.
  for (const auto& f : files) removeStaleTemporaries(f);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  std::printf("[ kills    ] %s: %d kills, %d torn, %d temporaries left until the next save\n", dir.c_str(), k.kills, k.torn,
              k.leftovers);
  return k;
}

AffordanceMap mapOf(int grasps) {
  MapBuildParams p;
  p.sphere.stepDeg = 5;
  p.camera.width = p.camera.height = 16;
  AffordanceMap m = buildMap(test::boxObject(), p);
  for (int i = 0; i < grasps; ++i) {
    MapEntry& e = m.entries[static_cast<size_t>(i)];
    e.grasps.push_back(test::placedGrasp("pour-water", e.direction));
    e.grasps.back().object = std::string(2000, 'r');  // a record of some 2 kB
  }
  return m;
}

}  // namespace

TEST(KillDuringSave, MapsAndAutosavesAreOldOrNew) {
  const std::string dir = test::tempDir("kill-map");
  const AffordanceMap a = mapOf(0), b = mapOf(40);
  for (const char* name : {"/m.sgmap", "/m.sgmap.autosave"}) {  // the app's autosave is saveMap to its own path
    const std::string path = dir + name;
    const KillCounts k = killWhileSaving(dir, {path}, [&](int v) { saveMap(v ? b : a, path); }, 11);
    EXPECT_EQ(k.torn, 0);
  }
}

TEST(KillDuringSave, GraspJsonAndPicturesAreOldOrNew) {
  const std::string dir = test::tempDir("kill-json");
  const std::string json = dir + "/g.json", png = dir + "/shot.png";
  EXPECT_EQ(killWhileSaving(dir, {json}, [&](int v) { cli::writeJson(json, {{"v", v}, {"pad", std::string(400000, 'x')}}); }, 12).torn, 0);
  RgbImage img0(640, 480, 10, 20, 30), img1(640, 480);
  std::mt19937 noise(3);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) img1.set(x, y, static_cast<uint8_t>(noise()), static_cast<uint8_t>(noise()), static_cast<uint8_t>(noise()));
  EXPECT_EQ(killWhileSaving(dir, {png}, [&](int v) { (v ? img1 : img0).savePng(png); }, 13).torn, 0);
}

TEST(KillDuringSave, ObjectsAreOldOrNew) {
  const std::string dir = test::tempDir("kill-object");
  ObjectModel a = loadObject("mujoco_mug", test::modelsDir()), b = a;
  a.info.name = b.info.name = "my_mug";
  b.info.parts.push_back({"extra", Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.01))});
  const std::string folder = dir + "/my_mug";
  const std::string mesh = folder + "/" + fs::path(a.info.meshPath).filename().string();
  const KillCounts k = killWhileSaving(folder, {folder + "/object.json", mesh},
                                       [&](int v) { saveObject(v ? b : a, dir, true); }, 14);
  EXPECT_EQ(k.torn, 0);
}

}  // namespace semgrasp
