#include "widgets/yaw_box.h"

#include <QDoubleSpinBox>

namespace semgrasp::widgets {

QDoubleSpinBox* makeYawBox(QWidget* parent, const QString& objectName, const QString& toolTip) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(objectName);
  box->setDecimals(1);  // a tenth of a degree: finer than any heading step 2 estimates
  box->setRange(0.0, 360.0);
  box->setWrapping(true);
  box->setSingleStep(5.0);
  box->setSuffix("°");
  box->setToolTip(toolTip);
  return box;
}

}  // namespace semgrasp::widgets
