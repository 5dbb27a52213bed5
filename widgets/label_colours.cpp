#include "widgets/label_colours.h"

#include <array>
#include <cstdint>

namespace semgrasp::widgets {

QColor entryColour(const AffordanceMap&, const MapEntry& entry) {
  if (entry.grasps.empty()) return kEmptyEntryColour;
  // Distinct on a light background and from the hand's blue (Okabe-Ito's warm and green hues).
  static const std::array<QColor, 6> palette = {QColor(255, 140, 0), QColor(0, 158, 115), QColor(204, 121, 167),
                                                QColor(213, 94, 0),  QColor(86, 180, 233), QColor(153, 153, 51)};
  // FNV-1a of the label: a label keeps its colour whatever other labels the map holds.
  uint32_t h = 2166136261u;
  for (const unsigned char c : entry.grasps.front().label) h = (h ^ c) * 16777619u;
  return palette[h % palette.size()];
}

}  // namespace semgrasp::widgets
