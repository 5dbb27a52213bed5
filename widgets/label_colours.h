#pragma once
// The colour of a map entry by the label of its first grasp, shared by the 2-D and the 3-D view
// sphere so that both say the same thing: each label takes a palette colour from its name (so it
// keeps it as labels come and go; six colours, so two of many labels may share one), and an
// empty bag is grey.
#include <QColor>

#include "core/map/affordance_map.h"

namespace semgrasp::widgets {

inline const QColor kEmptyEntryColour(160, 160, 160);

QColor entryColour(const AffordanceMap& map, const MapEntry& entry);

}  // namespace semgrasp::widgets
