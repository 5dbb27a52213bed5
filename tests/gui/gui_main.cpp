// One QApplication for every GUI test. With no X display Qt's offscreen platform is used, which
// is enough for widgets without GL; the tests with a 3-D view then fail with a message saying to
// run under xvfb-run (scripts/run-tests.sh does).
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <cstdlib>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') setenv("QT_QPA_PLATFORM", "offscreen", 0);
  // Each test process gets its own settings and app data (CTest runs several at once), and never
  // touches the person's: the window remembers recent files, its layout and its database.
  QTemporaryDir home;
  setenv("XDG_DATA_HOME", (home.path() + "/data").toLocal8Bit().constData(), 1);
  setenv("XDG_CONFIG_HOME", (home.path() + "/config").toLocal8Bit().constData(), 1);
  QApplication app(argc, argv);
  QApplication::setApplicationName("SemGrasp");
  QApplication::setOrganizationName("SemGrasp");
  return RUN_ALL_TESTS();
}
