#pragma once
// The turn of a planning target about +z as a person gives it: degrees to a tenth, 0 to 360 and
// round again, as `semgrasp plan --yaw` takes it. The planning panel's and the frame window's.
#include <QString>

class QDoubleSpinBox;
class QWidget;

namespace semgrasp::widgets {

QDoubleSpinBox* makeYawBox(QWidget* parent, const QString& objectName, const QString& toolTip);

}  // namespace semgrasp::widgets
