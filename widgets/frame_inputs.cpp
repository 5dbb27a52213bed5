#include "widgets/frame_inputs.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStackedWidget>

namespace semgrasp::widgets {

namespace {

// The box's fields reach this far from the table frame's origin: past a table top a sensor sees.
constexpr double kBoxReachM = 1.5;
// The default box: the README's cut of the mug on the table (resources/frames).
constexpr double kDefaultBox[6] = {-0.07, -0.08, 0.0, 0.07, 0.08, 0.15};
constexpr double kFarthestM = 10.0;  // beyond any depth sensor's reach

}  // namespace

FrameInputs::FrameInputs(QWidget* parent) : QWidget(parent) {
  setObjectName("frameInputs");
  depth_ = new QLineEdit(this);
  depth_->setObjectName("frameDepth");
  depth_->setPlaceholderText("FRAME.png: 16-bit grey, depth units, 0 = no reading");
  camera_ = new QLineEdit(this);
  camera_->setObjectName("frameCamera");
  camera_->setPlaceholderText("CAMERA.json: intrinsics and pose in the table frame");
  scale_ = new QDoubleSpinBox(this);
  scale_->setObjectName("frameScale");
  scale_->setDecimals(6);
  scale_->setRange(1e-6, 1.0);
  scale_->setSingleStep(0.0001);
  scale_->setValue(kMillimetre);
  scale_->setSuffix(" m per unit");
  scale_->setToolTip("0.001: millimetres, as Kinect, RealSense and TUM RGB-D write depth");
  cut_ = new QComboBox(this);
  cut_->setObjectName("frameCut");
  cut_->addItems({"none (the table is cut away)", "depth range", "box in the table frame", "mask PNG"});
  cutFields_ = new QStackedWidget(this);
  cutFields_->addWidget(new QLabel("points under 5 mm above the table go", this));
  auto* range = new QWidget(this);
  auto* rangeRow = new QHBoxLayout(range);
  rangeRow->setContentsMargins(0, 0, 0, 0);
  near_ = metresBox(0.0, kFarthestM, 0.0);
  far_ = metresBox(0.0, kFarthestM, 2.0);
  near_->setObjectName("frameNear");
  far_->setObjectName("frameFar");
  rangeRow->addWidget(new QLabel("near", range));
  rangeRow->addWidget(near_, 1);
  rangeRow->addWidget(new QLabel("far", range));
  rangeRow->addWidget(far_, 1);
  cutFields_->addWidget(range);
  auto* box = new QWidget(this);
  auto* boxGrid = new QGridLayout(box);
  boxGrid->setContentsMargins(0, 0, 0, 0);
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 6; ++i) {
    box_[i] = metresBox(-kBoxReachM, kBoxReachM, kDefaultBox[i]);
    box_[i]->setObjectName(QString("frameBox%1").arg(i));
    boxGrid->addWidget(box_[i], i / 3, 1 + i % 3);
  }
  boxGrid->addWidget(new QLabel("min", box), 0, 0);
  boxGrid->addWidget(new QLabel("max", box), 1, 0);
  for (int a = 0; a < 3; ++a) box_[a]->setToolTip(QString("%1 min (m, table frame)").arg(axes[a]));
  for (int a = 0; a < 3; ++a) box_[3 + a]->setToolTip(QString("%1 max (m, table frame)").arg(axes[a]));
  cutFields_->addWidget(box);
  mask_ = new QLineEdit(this);
  mask_->setObjectName("frameMask");
  mask_->setPlaceholderText("MASK.png: the frame's size, non-zero for the object");
  cutFields_->addWidget(fileRow(mask_, "A mask of the frame", "PNG images (*.png);;All files (*)"));
  method_ = new QComboBox(this);
  method_->setObjectName("frameMethod");
  method_->setToolTip("A one-view method: the extra views of the others need hand motions a frame does not have");
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow("depth frame", fileRow(depth_, "A depth frame", "PNG images (*.png);;All files (*)"));
  form->addRow("camera", fileRow(camera_, "The frame's camera file", "Camera files (*.json);;All files (*)"));
  form->addRow("depth scale", scale_);
  form->addRow("cut", cut_);
  form->addRow("", cutFields_);
  form->addRow("method", method_);
  connect(cut_, &QComboBox::currentIndexChanged, cutFields_, &QStackedWidget::setCurrentIndex);
  connect(depth_, &QLineEdit::editingFinished, this, [this] { setDepthFile(depth_->text()); });
}

QWidget* FrameInputs::fileRow(QLineEdit* edit, const QString& title, const QString& filter) {
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* browse = new QPushButton("Browse…", row);
  browse->setObjectName(edit->objectName() + "Browse");
  layout->addWidget(edit, 1);
  layout->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this, edit, title, filter] {
    const QString path = QFileDialog::getOpenFileName(this, title, QFileInfo(edit->text()).absolutePath(), filter);
    if (path.isEmpty()) return;
    if (edit == depth_) setDepthFile(path);
    else edit->setText(path);
  });
  return row;
}

QDoubleSpinBox* FrameInputs::metresBox(double min, double max, double value) {
  auto* box = new QDoubleSpinBox(this);
  box->setDecimals(3);
  box->setRange(min, max);
  box->setSingleStep(0.01);
  box->setValue(value);
  box->setSuffix(" m");
  return box;
}

FrameSource FrameInputs::source() const {
  FrameSource s{.depthPng = depth_->text().toStdString(), .cameraJson = camera_->text().toStdString(), .metresPerUnit = scale_->value()};
  switch (cut()) {
    case Cut::None: break;
    case Cut::DepthRange: s.depthRangeM = std::make_pair(near_->value(), far_->value()); break;
    case Cut::Box:
      s.box = Eigen::AlignedBox3d(Eigen::Vector3d(box_[0]->value(), box_[1]->value(), box_[2]->value()),
                                  Eigen::Vector3d(box_[3]->value(), box_[4]->value(), box_[5]->value()));
      break;
    case Cut::Mask: s.maskPng = mask_->text().toStdString(); break;
  }
  return s;
}

QString FrameInputs::missing() const {
  return cut() == Cut::Mask && mask_->text().isEmpty() ? QString("choose the mask PNG, or another cut") : QString();
}

void FrameInputs::setSource(const FrameSource& s) {
  depth_->setText(QString::fromStdString(s.depthPng));
  camera_->setText(QString::fromStdString(s.cameraJson));
  autoCamera_.clear();
  scale_->setValue(s.metresPerUnit);
  if (s.depthRangeM) {
    near_->setValue(s.depthRangeM->first);
    far_->setValue(s.depthRangeM->second);
  }
  if (s.box)
    for (int i = 0; i < 3; ++i) {
      box_[i]->setValue(s.box->min()[i]);
      box_[3 + i]->setValue(s.box->max()[i]);
    }
  mask_->setText(QString::fromStdString(s.maskPng));
  setCut(!s.maskPng.empty() ? Cut::Mask : s.box ? Cut::Box : s.depthRangeM ? Cut::DepthRange : Cut::None);
}

void FrameInputs::setDepthFile(const QString& path) {
  depth_->setText(path);
  const QString beside = QString::fromStdString(cameraFileBeside(path.toStdString()));
  if (!beside.isEmpty() && (camera_->text().isEmpty() || camera_->text() == autoCamera_)) {
    camera_->setText(beside);
    autoCamera_ = beside;
  }
}

void FrameInputs::setMethods(const std::vector<std::string>& names) {
  method_->clear();
  for (const std::string& n : names) method_->addItem(QString::fromStdString(n));
}

std::string FrameInputs::method() const { return method_->currentText().toStdString(); }

void FrameInputs::setMethod(const std::string& name) { method_->setCurrentText(QString::fromStdString(name)); }

void FrameInputs::setCut(Cut cut) { cut_->setCurrentIndex(static_cast<int>(cut)); }

FrameInputs::Cut FrameInputs::cut() const { return static_cast<Cut>(cut_->currentIndex()); }

}  // namespace semgrasp::widgets
