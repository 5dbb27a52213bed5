#include "tools/shapes/catalog.h"

#include "tools/shapes/builder_table.h"
#include "tools/shapes/drill_builder.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/mug_builder.h"
#include "tools/shapes/phone_builder.h"

namespace semgrasp::shapes {
namespace {

GeneratedObject mugWide() {
  MugParams p;
  p.outline = {{0.050, 0.0}, {0.0505, 0.03}, {0.052, 0.064}};
  p.wall = 0.0045;
  p.floor = 0.007;
  p.handleTopZ = 0.052;
  p.handleBottomZ = 0.016;
  p.handleReach = 0.042;
  p.handleHalfWidth = 0.008;
  p.handleHalfThickness = 0.0055;
  return buildMug(p, "mug_wide", "target",
                  "A wide, short mug (10.4 cm across, 6.4 cm tall) with a big D handle that "
                  "fits several fingers.");
}

GeneratedObject mugThinConcave() {
  MugParams p;
  // Waisted: narrow in the middle, flaring to the rim (the paper's failure case).
  p.outline = {{0.034, 0.0}, {0.030, 0.03}, {0.026, 0.065}, {0.030, 0.10}, {0.036, 0.125}};
  p.wall = 0.0035;
  p.floor = 0.006;
  p.handleTopZ = 0.105;
  p.handleBottomZ = 0.035;
  p.handleReach = 0.03;
  p.handleHalfWidth = 0.006;
  p.handleHalfThickness = 0.0045;
  return buildMug(p, "mug_thin_concave", "target",
                  "A tall, thin mug (12.5 cm tall, 5.2 cm across at the waist, 7.2 cm at the "
                  "rim) with a concave, waisted profile, as in the paper's failure case.");
}

GeneratedObject phoneHandset() {
  PhoneParams p;
  p.ear = CupParams{0.028, 0.017, 0.036, 0.006, 8.0};
  p.mouth = CupParams{0.026, 0.016, 0.040, 0.009, 10.0};
  p.cupDistance = 0.15;
  p.gripHalfWidth = 0.015;
  p.gripHalfThickness = 0.011;
  return buildPhone(p, "phone_handset", "source",
                    "A classic telephone handset, about 21 cm long: earpiece and mouthpiece "
                    "cups joined by a 3 cm wide grip.");
}

GeneratedObject phoneThinGrip() {
  PhoneParams p;
  p.ear = CupParams{0.031, 0.023, 0.030, 0.004, 4.0};     // wide and flat
  p.mouth = CupParams{0.023, 0.012, 0.043, 0.010, 14.0};  // narrow foot, tall, conical
  p.cupDistance = 0.18;
  p.gripHalfWidth = 0.0095;
  p.gripHalfThickness = 0.008;
  p.gripSag = 0.004;
  return buildPhone(p, "phone_thin_grip", "target",
                    "A longer handset (about 24.5 cm) with a thin 1.9 cm grip, a wide flat "
                    "earpiece and a tall conical mouthpiece.");
}

GeneratedObject phoneFatShort() {
  PhoneParams p;
  p.ear = CupParams{0.027, 0.022, 0.045, 0.005, 5.0};
  p.mouth = CupParams{0.026, 0.021, 0.046, 0.007, 6.0};
  p.cupDistance = 0.095;
  p.gripHalfWidth = 0.021;
  p.gripHalfThickness = 0.016;
  p.gripLift = 0.004;
  p.gripSag = 0.0;
  return buildPhone(p, "phone_fat_short", "target",
                    "A fat, short handset (about 15.5 cm long) whose 4.2 cm wide grip is only "
                    "about as long as it is wide, as in the paper's failure case.");
}

GeneratedObject handleBar() {
  return buildBarHandle(BarHandleParams{}, "handle_bar", "target",
                        "A straight 15 cm pull bar (1.9 cm thick) on two standoffs 11 cm "
                        "apart, each on a round mounting plate.");
}

GeneratedObject handleLever() {
  return buildLeverHandle(LeverHandleParams{}, "handle_lever", "target",
                          "A lever handle on a 6 cm rose: the arm (2.2 x 1.2 cm rounded-"
                          "rectangle section, 13.5 cm from the pivot) curls toward the door "
                          "at its tip.");
}

GeneratedObject drillCompact() {
  return buildDrill(DrillParams{}, "drill_compact", "target",
                    "A compact pistol drill, 20 cm tall: battery block, cylindrical grip, "
                    "box-ish motor housing, chuck and a short bit toward +x.");
}

const BuilderTable& table() {
  static const BuilderTable t{
      {"mug_wide", mugWide},
      {"mug_thin_concave", mugThinConcave},
      {"phone_handset", phoneHandset},
      {"phone_thin_grip", phoneThinGrip},
      {"phone_fat_short", phoneFatShort},
      {"handle_bar", handleBar},
      {"handle_lever", handleLever},
      {"drill_compact", drillCompact}};
  return t;
}

}  // namespace

std::vector<std::string> generatedObjectNames() { return namesOf(table()); }

GeneratedObject buildGeneratedObject(const std::string& name) { return buildNamed(table(), name, "generated object"); }

}  // namespace semgrasp::shapes
