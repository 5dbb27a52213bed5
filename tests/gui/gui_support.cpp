#include "tests/gui/gui_support.h"

#include <cstdlib>

namespace semgrasp::test {

double changedFraction(const QImage& a, const QImage& b, int tol) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  long changed = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c) {
      const QRgb p = x.pixel(c, r), q = y.pixel(c, r);
      changed += std::abs(qRed(p) - qRed(q)) > tol || std::abs(qGreen(p) - qGreen(q)) > tol || std::abs(qBlue(p) - qBlue(q)) > tol;
    }
  return static_cast<double>(changed) / (static_cast<double>(x.width()) * x.height());
}

double bluishFraction(const QImage& image) {
  const QImage x = image.convertToFormat(QImage::Format_RGB32);
  long blue = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c) {
      const QRgb p = x.pixel(c, r);
      blue += qBlue(p) > qRed(p) + 40 && qBlue(p) > qGreen(p) + 15;
    }
  return static_cast<double>(blue) / (static_cast<double>(x.width()) * x.height());
}

}  // namespace semgrasp::test
