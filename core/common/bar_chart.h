#pragma once
// A bar chart as a PNG-ready image: for error histograms and shape-context features.
#include <string>
#include <vector>

#include "core/common/image_png.h"

namespace semgrasp {

struct BarChart {
  std::string title;
  std::vector<double> values;
  std::vector<std::string> labels;  // one per bar (may be empty strings); drawn under the bars
  std::string valueSuffix;          // drawn above each bar after its value, e.g. "%"; empty: no values
  int width = 720;
  int height = 360;
};

RgbImage drawBarChart(const BarChart& chart);

}  // namespace semgrasp
