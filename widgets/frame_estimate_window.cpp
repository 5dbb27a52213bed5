#include "widgets/frame_estimate_window.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/frame_inputs.h"
#include "widgets/row_table.h"
#include "widgets/view_sphere_browser.h"
#include "widgets/yaw_box.h"

namespace semgrasp::widgets {

namespace {

constexpr int kPicturePx = 420;  // the frame shown this large: a 640 px frame's object still reads
constexpr int kSpherePx = 300;   // the disk under the frame, a little smaller than its own size hint (360)
enum Column { kRank, kLat, kLon, kChi2, kChosen };

}  // namespace

FrameEstimateWindow::FrameEstimateWindow(QWidget* parent) : QWidget(parent) {
  setObjectName("frameEstimateWindow");
  inputs_ = new FrameInputs(this);
  estimate_ = new QPushButton("Estimate", this);
  estimate_->setObjectName("frameEstimate");
  plan_ = new QPushButton("Plan from this frame", this);
  plan_->setObjectName("framePlan");
  plan_->setToolTip("Plan on the planning panel's target and task, step 2 taken from this frame, the target turned by the yaw "
                    "beside (as plan --depth --yaw)");
  plan_->setEnabled(false);
  planYaw_ = makeYawBox(this, "framePlanYaw", "The target's turn about +z for the plan: the heading the frame's estimate says, by default");
  planYaw_->setEnabled(false);
  error_ = new QLabel(this);
  error_->setObjectName("frameError");
  error_->setWordWrap(true);
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->setStyleSheet("color: #b00020;");
  error_->hide();
  picture_ = new QLabel("no frame yet", this);
  picture_->setObjectName("framePicture");
  picture_->setAlignment(Qt::AlignCenter);
  picture_->setMinimumSize(kPicturePx, kPicturePx);
  picture_->setToolTip("The frame's depth in grey (near light); the pixels the cut kept, the object's, in orange");
  summary_ = new QLabel(this);
  summary_->setObjectName("frameSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  neighbours_ = makeRowTable(this, "frameNeighbours", {"#", "lat", "lon", "χ²", ""});
  neighbours_->horizontalHeader()->setStretchLastSection(true);
  sphere_ = new ViewSphereBrowser(this);
  sphere_->setObjectName("frameSphere");
  sphere_->setMinimumSize(kSpherePx, kSpherePx);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(estimate_);
  buttons->addWidget(plan_);
  buttons->addWidget(new QLabel("at yaw", this));
  buttons->addWidget(planYaw_);
  buttons->addStretch(1);
  // Left: what the person gives, then what the estimate says; right: the frame, then the sphere.
  auto* left = new QVBoxLayout;
  left->addWidget(inputs_);
  left->addLayout(buttons);
  left->addWidget(error_);
  left->addWidget(summary_);
  left->addWidget(new QLabel("the k nearest map entries (Algorithm 1 votes among them):", this));
  left->addWidget(neighbours_, 1);
  auto* right = new QVBoxLayout;
  right->addWidget(picture_, 1);
  right->addWidget(sphere_, 0, Qt::AlignHCenter);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 1);
  layout->addLayout(right);
  connect(estimate_, &QPushButton::clicked, this, [this] {
    if (!inputs_->missing().isEmpty()) showError(inputs_->missing());  // a mask cut without a mask is no cut at all
    else emit estimateRequested();
  });
  connect(plan_, &QPushButton::clicked, this, [this] { emit planRequested(); });
}

void FrameEstimateWindow::showEstimate(const QImage& picture, const QString& summary, std::shared_ptr<const AffordanceMap> map,
                                       const ApproachEstimate& estimate, double headingDeg) {
  image_ = picture;
  picture_->setPixmap(QPixmap::fromImage(picture.scaled(kPicturePx, kPicturePx, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
  summary_->setText(summary);
  neighbours_->setRowCount(static_cast<int>(estimate.neighbours.size()));
  for (int r = 0; r < neighbours_->rowCount(); ++r) {
    const Neighbour& n = estimate.neighbours[static_cast<size_t>(r)];
    const ViewDirection& d = map->entries.at(n.entry).direction;
    neighbours_->setItem(r, kRank, sortableItem(QString::number(r + 1), r));
    neighbours_->setItem(r, kLat, sortableItem(QString::number(d.latDeg, 'g', 4), d.latDeg));
    neighbours_->setItem(r, kLon, sortableItem(QString::number(d.lonDeg, 'g', 4), d.lonDeg));
    neighbours_->setItem(r, kChi2, sortableItem(QString::number(n.distance, 'f', 4), n.distance));
    neighbours_->setItem(r, kChosen, sortableItem(static_cast<size_t>(r) == estimate.chosen ? "chosen" : "", 0));
  }
  sphere_->setMap(std::move(map));
  sphere_->setSelected(static_cast<long>(estimate.entry));
  sphere_->setMarkedDirection(estimate.direction);
  planYaw_->setValue(headingDeg);
  showError({});
}

void FrameEstimateWindow::showError(const QString& error) {
  error_->setText(error);
  error_->setVisible(!error.isEmpty());
}

QString FrameEstimateWindow::errorText() const { return error_->text(); }

void FrameEstimateWindow::setPlanEnabled(bool enabled) {
  plan_->setEnabled(enabled);
  planYaw_->setEnabled(enabled);
}

double FrameEstimateWindow::planYawDeg() const { return planYaw_->value(); }

}  // namespace semgrasp::widgets
