#pragma once
// The form that names a sensor's depth frame (as estimate --depth's options do): its PNG, its
// camera file (the one beside the PNG, same name ending .json, by default), the depth scale in
// metres per unit, the cut that keeps the object (none: only the table is cut away; a depth
// range; a box in the table frame; a mask PNG) and the one-view method that estimates from it.
// It only asks: its owner reads the frame.
#include <QString>
#include <QWidget>
#include <string>
#include <vector>

#include "core/map/frame_source.h"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QStackedWidget;

namespace semgrasp::widgets {

class FrameInputs : public QWidget {
  Q_OBJECT

 public:
  enum class Cut { None, DepthRange, Box, Mask };  // the order of the cut box's entries

  explicit FrameInputs(QWidget* parent = nullptr);

  FrameSource source() const;  // as the fields say now
  QString missing() const;     // what the chosen cut still needs (a mask cut's PNG); empty when nothing
  // Fills the fields from `source` (its first cut: the mask, else the box, else the range).
  void setSource(const FrameSource& source);
  // The PNG; the camera field follows to the file beside it, unless a person chose another.
  void setDepthFile(const QString& path);
  void setMethods(const std::vector<std::string>& names);  // the first is the default
  std::string method() const;
  void setMethod(const std::string& name);
  void setCut(Cut cut);
  Cut cut() const;

  QLineEdit* depthEdit() const { return depth_; }
  QLineEdit* cameraEdit() const { return camera_; }
  QDoubleSpinBox* scaleBox() const { return scale_; }
  QComboBox* cutBox() const { return cut_; }
  QComboBox* methodBox() const { return method_; }
  QLineEdit* maskEdit() const { return mask_; }

 private:
  QWidget* fileRow(QLineEdit* edit, const QString& title, const QString& filter);
  QDoubleSpinBox* metresBox(double min, double max, double value);

  QString autoCamera_;  // the camera field as setDepthFile last filled it: a person's own stays
  QLineEdit* depth_ = nullptr;
  QLineEdit* camera_ = nullptr;
  QLineEdit* mask_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QDoubleSpinBox* near_ = nullptr;
  QDoubleSpinBox* far_ = nullptr;
  QDoubleSpinBox* box_[6] = {};  // x0, y0, z0, x1, y1, z1
  QComboBox* cut_ = nullptr;
  QComboBox* method_ = nullptr;
  QStackedWidget* cutFields_ = nullptr;
};

}  // namespace semgrasp::widgets
