#include "tools/shapes/trial_catalog.h"

#include "tools/shapes/builder_table.h"
#include "tools/shapes/drill_builder.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/mug_builder.h"
#include "tools/shapes/phone_builder.h"

namespace semgrasp::shapes {
namespace {

constexpr const char* kTrial = "trial";  // the role: neither a source nor a bundled target

GeneratedObject knob() {
  return buildKnobHandle(KnobHandleParams{}, "trial_knob", kTrial,
                         "A round door knob, 5.6 cm across, on a short neck and a 5.6 cm rose.");
}

GeneratedObject leverWideRose() {
  LeverHandleParams p;
  p.roseRadius = 0.05;
  p.roseThickness = 0.012;
  return buildLeverHandle(p, "trial_lever_wide_rose", kTrial,
                          "A lever handle on a 10 cm rose, nearly as wide as its 13.5 cm arm is long.");
}

GeneratedObject pullBackplate() {
  BarHandleParams p;
  p.barLength = 0.16;
  p.barRadius = 0.007;
  p.barHeight = 0.036;
  p.postSpacing = 0.128;
  p.postRadius = 0.005;
  p.plateThickness = 0.004;
  p.backplateLength = 0.18;
  p.backplateWidth = 0.032;
  return buildBarHandle(p, "trial_pull_backplate", kTrial,
                        "A cabinet pull (128 mm centres, 1.4 cm bar) on one 18 x 3.2 cm backplate.");
}

GeneratedObject barLong() {
  BarHandleParams p;
  p.barLength = 0.2;
  p.postSpacing = 0.16;
  p.barRadius = 0.011;
  p.barHeight = 0.06;
  return buildBarHandle(p, "trial_bar_long", kTrial, "A 20 cm pull bar, 2.2 cm thick, on posts 16 cm apart, 6 cm off the door.");
}

GeneratedObject leverLong() {
  LeverHandleParams p;
  p.armLength = 0.16;
  p.armHeight = 0.07;
  return buildLeverHandle(p, "trial_lever_long", kTrial, "A lever handle with a 16 cm arm 7 cm off the door.");
}

GeneratedObject mugStraight() {
  MugParams p;
  p.outline = {{0.039, 0.0}, {0.040, 0.05}, {0.041, 0.11}};
  p.wall = 0.004;
  p.floor = 0.008;
  p.handleTopZ = 0.095;
  p.handleBottomZ = 0.03;
  p.handleReach = 0.028;
  p.handleHalfWidth = 0.0065;
  p.handleHalfThickness = 0.0045;
  return buildMug(p, "trial_mug_straight", kTrial, "A straight, tall mug (8.2 cm across, 11 cm tall) with a narrow handle.");
}

GeneratedObject phoneLong() {
  PhoneParams p;
  p.ear = CupParams{0.025, 0.015, 0.032, 0.005, 12.0};
  p.mouth = CupParams{0.029, 0.019, 0.038, 0.008, 6.0};
  p.cupDistance = 0.19;
  p.gripHalfWidth = 0.013;
  p.gripHalfThickness = 0.01;
  p.gripSag = 0.006;
  return buildPhone(p, "trial_phone_long", kTrial, "A long handset (about 24 cm) with a 2.6 cm grip that sags between its cups.");
}

GeneratedObject drillTall() {
  DrillParams p;
  p.batterySize = {0.09, 0.065, 0.05};
  p.gripHalfX = 0.017;
  p.gripHalfY = 0.015;
  p.bodySize = {0.14, 0.06, 0.066};
  p.bodyBottomZ = 0.15;
  return buildDrill(p, "trial_drill_tall", kTrial, "A pistol drill with a long grip (about 10 cm) and a long motor housing.");
}

const BuilderTable& table() {
  static const BuilderTable t{
      {"trial_knob", knob},           {"trial_lever_wide_rose", leverWideRose}, {"trial_pull_backplate", pullBackplate},
      {"trial_bar_long", barLong},    {"trial_lever_long", leverLong},          {"trial_mug_straight", mugStraight},
      {"trial_phone_long", phoneLong}, {"trial_drill_tall", drillTall}};
  return t;
}

}  // namespace

std::vector<std::string> trialObjectNames() { return namesOf(table()); }

GeneratedObject buildTrialObject(const std::string& name) { return buildNamed(table(), name, "trial object"); }

}  // namespace semgrasp::shapes
