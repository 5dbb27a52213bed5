// One QApplication for every GUI test. With no X display Qt's offscreen platform is used, which
// is enough for widgets without GL; the tests with a 3-D view then fail with a message saying to
// run under xvfb-run (scripts/run-tests.sh does).
#include <gtest/gtest.h>

#include <QApplication>
#include <cstdlib>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') setenv("QT_QPA_PLATFORM", "offscreen", 0);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
