// The app's responsiveness: one hand-slider move in the real main window, until the 3-D view,
// contacts, tactile panel and epsilon all show the new state (evaluation + one rendered frame),
// at full and at half resolution. Cases run in the order they are registered: the floors last.
// Needs an X display: run by hand as
//   xvfb-run -a -s "-screen 0 1920x1200x24" build/release/tests/bench/semgrasp_gui_bench
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSlider>
#include <QTest>
#include <cstdio>

#include "app/gui/main_window.h"
#include "widgets/hand_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp {
namespace {

app::MainWindow& window() {
  static app::MainWindow* w = [] {
    auto* m = new app::MainWindow(HandModel::loadDefault());
    m->show();
    if (!QTest::qWaitForWindowExposed(m)) std::fprintf(stderr, "gui_bench: the window was never exposed (no X display?)\n");
    m->openObject("ycb_025_mug", true);
    return m;
  }();
  return *w;
}

// Finger 1 swept back and forth across its range near the mug: each step changes the contacts.
void BM_SliderToFrame(benchmark::State& state) {
  app::MainWindow& w = window();
  QSlider* slider = w.handPanel()->dofSlider(static_cast<int>(state.range(0)));
  int step = 0;
  double evalMs = 0.0, frameMs = 0.0, contactMs = 0.0, tactileMs = 0.0, qualityMs = 0.0;
  for (auto _ : state) {
    const int frames = w.sceneView()->framesRendered();
    QElapsedTimer t;
    t.start();
    // A person's drag, 1/40 of the range per step and always a new value: the evaluation runs here.
    const int span = slider->maximum() - slider->minimum();
    const int phase = step++ % 80;
    slider->setValue(slider->minimum() + span * (phase < 40 ? phase : 80 - phase) / 40 + (phase == 0 ? 1 : 0));
    const double e = static_cast<double>(t.nsecsElapsed()) * 1e-6;
    QElapsedTimer guard;
    guard.start();
    while (w.sceneView()->framesRendered() == frames && guard.elapsed() < 2000)
      QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    if (w.sceneView()->framesRendered() == frames) {
      state.SkipWithError("no frame within 2 s of a slider move");
      break;
    }
    evalMs += e;
    frameMs += w.sceneView()->lastFrameMs();
    contactMs += 1e3 * w.session()->outcome().graspSeconds;
    tactileMs += 1e3 * w.session()->outcome().tactileSeconds;
    qualityMs += 1e3 * w.session()->outcome().qualitySeconds;
  }
  state.counters["evaluate_ms"] = evalMs / static_cast<double>(state.iterations());
  state.counters["paint_ms"] = frameMs / static_cast<double>(state.iterations());
  state.counters["contacts_ms"] = contactMs / static_cast<double>(state.iterations());
  state.counters["tactile_ms"] = tactileMs / static_cast<double>(state.iterations());
  state.counters["quality_ms"] = qualityMs / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SliderToFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);

// The same sweep with VTK rendering half the pixels per axis (a quarter of them), its frame scaled
// up to the view: what a lower-resolution render while dragging would give.
void BM_HalfPixels(benchmark::State& state) {
  app::MainWindow& w = window();
  w.sceneView()->setRenderScale(0.5);
  BM_SliderToFrame(state);
  w.sceneView()->setRenderScale(1.0);
}
BENCHMARK(BM_HalfPixels)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);

// The floor under the figures above: the same slider move with nothing drawn but the table (no
// object, hand or handles). What is left is the evaluation, VTK's fixed cost per frame and Qt's
// composition of the window, none of which the scene's content can remove.
void BM_FrameFloor(benchmark::State& state) {
  app::MainWindow& w = window();
  w.sceneView()->clearObject();
  w.sceneView()->setHandVisible(false);
  w.sceneView()->setWristHandlesVisible(false);
  BM_SliderToFrame(state);
}
BENCHMARK(BM_FrameFloor)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);

// The floor at half the pixels per axis: what no resolution can take away (runs after the floor,
// whose scene it keeps).
void BM_HalfPixelsFloor(benchmark::State& state) { BM_HalfPixels(state); }
BENCHMARK(BM_HalfPixelsFloor)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);

}  // namespace
}  // namespace semgrasp

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
