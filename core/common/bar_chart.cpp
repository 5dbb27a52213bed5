#include "core/common/bar_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace semgrasp {

RgbImage drawBarChart(const BarChart& c) {
  RgbImage img(c.width, c.height, 255, 255, 255);
  const int left = 20, right = 20, top = 40, bottom = 50;
  const int plotW = c.width - left - right, plotH = c.height - top - bottom;
  img.drawText(left, 12, c.title, 2, 20, 20, 20);
  img.fillRect(left, top + plotH, left + plotW, top + plotH + 2, 60, 60, 60);  // baseline
  const size_t n = c.values.size();
  if (n == 0) return img;
  const double vmax = std::max(1e-12, *std::max_element(c.values.begin(), c.values.end()));
  const double slot = static_cast<double>(plotW) / static_cast<double>(n);  // fractional: bars fill the width
  for (size_t i = 0; i < n; ++i) {
    const int x0 = left + static_cast<int>(std::lround(static_cast<double>(i) * slot + slot / 8));
    const int x1 = std::max(x0 + 1, left + static_cast<int>(std::lround(static_cast<double>(i + 1) * slot - slot / 8)));
    const int h = static_cast<int>(std::lround(plotH * std::max(0.0, c.values[i]) / vmax));
    img.fillRect(x0, top + plotH - h, x1, top + plotH, 52, 101, 164);
    if (!c.valueSuffix.empty()) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.0f%s", c.values[i], c.valueSuffix.c_str());
      img.drawText(x0, top + plotH - h - 10, buf, 1, 20, 20, 20);
    }
    if (i < c.labels.size()) img.drawText(x0, top + plotH + 8 + static_cast<int>(i % 2) * 12, c.labels[i], 1, 40, 40, 40);
  }
  return img;
}

}  // namespace semgrasp
