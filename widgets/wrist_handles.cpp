#include "widgets/wrist_handles.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>
#include <algorithm>
#include <cmath>

namespace semgrasp::widgets {

namespace {

constexpr double kColours[3][3] = {{0.88, 0.16, 0.14}, {0.15, 0.68, 0.20}, {0.10, 0.24, 0.98}};
constexpr double kHighlight[3] = {1.0, 0.84, 0.05};
constexpr double kSnapM = 0.005, kSnapRad = 5.0 * M_PI / 180.0;

int axisOf(WristHandles::Handle h) { return static_cast<int>(h) % 3; }
bool turns(WristHandles::Handle h) { return static_cast<int>(h) >= 3; }

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithm* source) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.35);  // vivid from any side: the gizmo is a tool, not a part
  actor->GetProperty()->SetDiffuse(0.7);
  actor->GetProperty()->SetSpecular(0.2);
  // One surface of each closed tube and arrow: a quiet handle's near and far sides would blend twice.
  actor->GetProperty()->BackfaceCullingOn();
  return actor;
}

}  // namespace

WristHandles::WristHandles(vtkRenderer* scene)
    : scene_(scene),
      overlay_(vtkSmartPointer<vtkRenderer>::New()),
      picker_(vtkSmartPointer<vtkCellPicker>::New()),
      startCallback_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  // Layer 1 keeps the colour of layer 0 and clears only depth: the gizmo draws over the scene.
  vtkRenderWindow* window = scene_->GetRenderWindow();
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  overlay_->SetLayer(1);
  overlay_->InteractiveOff();  // the camera style keeps driving the scene renderer
  overlay_->SetActiveCamera(scene_->GetActiveCamera());
  overlay_->DrawOff();
  window->AddRenderer(overlay_);
  // The window keeps overlay_ until it is finalized, so its GL resources go with the scene's.
  startCallback_->SetClientData(this);
  startCallback_->SetCallback(&WristHandles::onSceneStart);
  scene_->AddObserver(vtkCommand::StartEvent, startCallback_);
  picker_->PickFromListOn();
  picker_->SetTolerance(0.004);  // of the window diagonal: a few pixels of slack around thin shafts
  rebuild();
}

WristHandles::~WristHandles() { scene_->RemoveObserver(startCallback_); }

void WristHandles::rebuild() {
  for (auto& a : actors_)
    if (a) overlay_->RemoveActor(a);
  if (centre_) overlay_->RemoveActor(centre_);
  picker_->InitializePickList();
  for (int i = 0; i < 3; ++i) {
    // vtkArrowSource points along +x from 0 to 1; turn it onto axis i and scale it.
    vtkNew<vtkArrowSource> arrow;
    arrow->SetTipLength(0.28);
    arrow->SetTipRadius(0.09);
    arrow->SetShaftRadius(0.035);
    arrow->SetTipResolution(24);
    arrow->SetShaftResolution(16);
    vtkNew<vtkTransform> t;
    t->Scale(size_, size_, size_);
    if (i == 1) t->RotateZ(90.0);
    if (i == 2) t->RotateY(-90.0);
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(arrow->GetOutputPort());
    placed->SetTransform(t);
    actors_[static_cast<size_t>(i)] = actorFor(placed);
    vtkNew<vtkRegularPolygonSource> circle;
    circle->GeneratePolygonOff();
    circle->SetNumberOfSides(96);
    circle->SetRadius(kRingRatio * size_);
    double normal[3] = {0.0, 0.0, 0.0};
    normal[i] = 1.0;
    circle->SetNormal(normal);
    vtkNew<vtkTubeFilter> tube;
    tube->SetInputConnection(circle->GetOutputPort());
    tube->SetRadius(0.03 * size_);
    tube->SetNumberOfSides(10);
    actors_[static_cast<size_t>(3 + i)] = actorFor(tube);
  }
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(0.09 * size_);
  ball->SetThetaResolution(20);
  ball->SetPhiResolution(12);
  centre_ = actorFor(ball);
  centre_->GetProperty()->SetColor(0.85, 0.85, 0.85);
  centre_->PickableOff();
  overlay_->AddActor(centre_);
  for (auto& a : actors_) {
    overlay_->AddActor(a);
    picker_->AddPickList(a);
  }
  applyColours();
  setPose(pose_);
  setVisible(visible_);
}

void WristHandles::applyColours() {
  for (size_t k = 0; k < actors_.size(); ++k) {
    const bool lit = static_cast<int>(k) == static_cast<int>(highlight_);
    const double* c = lit ? kHighlight : kColours[k % 3];
    actors_[k]->GetProperty()->SetColor(c[0], c[1], c[2]);
    actors_[k]->GetProperty()->SetOpacity(opacity(static_cast<Handle>(k)));
  }
  centre_->GetProperty()->SetOpacity(quiet_ ? kQuietOpacity : 1.0);
}

double WristHandles::opacity(Handle h) const { return quiet_ && (h == Handle::None || h != highlight_) ? kQuietOpacity : 1.0; }

void WristHandles::setQuiet(bool quiet) {
  quiet_ = quiet;
  applyColours();
}

void WristHandles::setVisible(bool visible) {
  visible_ = visible;
  overlay_->SetDraw(visible ? 1 : 0);
  for (auto& a : actors_) a->SetVisibility(visible ? 1 : 0);  // the picker skips hidden actors
  if (!visible) setHighlight(Handle::None);
}

void WristHandles::setPose(const Eigen::Isometry3d& wrist) {
  pose_ = wrist;
  vtkNew<vtkMatrix4x4> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, wrist.matrix()(r, c));
  for (auto& a : actors_) a->SetUserMatrix(m);
  centre_->SetUserMatrix(m);
}

void WristHandles::setSize(double arrowLengthM) {
  if (arrowLengthM == size_) return;
  size_ = arrowLengthM;
  rebuild();
}

void WristHandles::setHighlight(Handle h) {
  highlight_ = h;
  applyColours();
}

void WristHandles::onSceneStart(vtkObject*, unsigned long, void* self, void*) {
  // The camera's near/far planes come from the scene's props; widen them to the gizmo so it is
  // not clipped when it is dragged away from the hand and the object.
  auto* w = static_cast<WristHandles*>(self);
  if (!w->visible_) return;
  double b[6];
  w->scene_->ComputeVisiblePropBounds(b);
  const Eigen::Vector3d o = w->pose_.translation();
  const double r = 1.2 * kRingRatio * w->size_;
  for (int i = 0; i < 3; ++i) {
    const bool empty = b[2 * i] > b[2 * i + 1];
    b[2 * i] = empty ? o[i] - r : std::min(b[2 * i], o[i] - r);
    b[2 * i + 1] = empty ? o[i] + r : std::max(b[2 * i + 1], o[i] + r);
  }
  w->scene_->ResetCameraClippingRange(b);
}

WristHandles::Handle WristHandles::pick(double x, double y) const {
  if (!visible_ || picker_->Pick(x, y, 0.0, overlay_) == 0) return Handle::None;
  for (size_t k = 0; k < actors_.size(); ++k)
    if (picker_->GetActor() == actors_[k].GetPointer()) return static_cast<Handle>(k);
  return Handle::None;
}

Eigen::Vector3d WristHandles::grabPoint(Handle h, double angleRad) const {
  if (h == Handle::None) return pose_.translation();
  const int i = axisOf(h);
  if (!turns(h)) return pose_ * (0.5 * size_ * Eigen::Vector3d::Unit(i));
  const Eigen::Vector3d u = Eigen::Vector3d::Unit((i + 1) % 3), v = Eigen::Vector3d::Unit((i + 2) % 3);
  return pose_ * (kRingRatio * size_ * (std::cos(angleRad) * u + std::sin(angleRad) * v));
}

WristHandles::Ray WristHandles::rayAt(double x, double y) const {
  Eigen::Vector3d ends[2];
  for (int k = 0; k < 2; ++k) {
    scene_->SetDisplayPoint(x, y, k);
    scene_->DisplayToWorld();
    const double* w = scene_->GetWorldPoint();
    ends[k] = Eigen::Vector3d(w[0], w[1], w[2]) / w[3];
  }
  return {ends[0], (ends[1] - ends[0]).normalized()};
}

Eigen::Vector2d WristHandles::toDisplay(const Eigen::Vector3d& p) const {
  scene_->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  scene_->WorldToDisplay();
  const double* d = scene_->GetDisplayPoint();
  return {d[0], d[1]};
}

namespace {

// Parameter s of the point o + s d of a line closest to a ray; false when they are near parallel.
bool closestOnLine(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a, const Eigen::Vector3d& u,
                   double* s) {
  const double b = d.dot(u), denom = 1.0 - b * b;  // d and u are unit
  if (denom < 1e-4) return false;
  const Eigen::Vector3d w = o - a;
  *s = (b * u.dot(w) - d.dot(w)) / denom;
  return true;
}

// Where a ray meets the plane through o with normal n; false when it nearly runs along it.
bool onPlane(const Eigen::Vector3d& o, const Eigen::Vector3d& n, const Eigen::Vector3d& a, const Eigen::Vector3d& u,
             double minCos, Eigen::Vector3d* q) {
  const double c = n.dot(u);
  if (std::abs(c) < minCos) return false;
  *q = a + (n.dot(o - a) / c) * u;
  return true;
}

}  // namespace

bool WristHandles::beginDrag(double x, double y) {
  const Handle h = pick(x, y);
  if (h == Handle::None) return false;
  start_ = pose_;
  active_ = h;
  setHighlight(h);
  const Eigen::Vector3d o = start_.translation(), d = start_.linear().col(axisOf(h));
  const Ray r = rayAt(x, y);
  if (!turns(h)) {
    if (!closestOnLine(o, d, r.origin, r.dir, &startAlong_)) startAlong_ = 0.0;
    return true;
  }
  // A ring seen at more than ~15 degrees from edge-on turns by the angle around its centre where
  // the mouse ray meets its plane; nearer edge-on that angle is unstable, so the mouse's motion
  // along the ring's projected tangent at the grab point is used instead.
  Eigen::Vector3d q;
  planeMode_ = onPlane(o, d, r.origin, r.dir, 0.25, &q);
  if (!planeMode_) {
    const double* p = picker_->GetPickPosition();
    q = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  startRadial_ = (q - o) - (q - o).dot(d) * d;
  const Eigen::Vector3d grab = o + startRadial_, tangent = d.cross(startRadial_);  // |tangent| = radius
  const double eps = 0.01;
  tangentDisplay_ = (toDisplay(grab + eps * tangent) - toDisplay(grab)) / eps;
  pressDisplay_ = Eigen::Vector2d(x, y);
  return true;
}

Eigen::Isometry3d WristHandles::updateDrag(double x, double y, bool snap) {
  if (active_ == Handle::None) return pose_;
  const Eigen::Vector3d o = start_.translation(), d = start_.linear().col(axisOf(active_));
  const Ray r = rayAt(x, y);
  Eigen::Isometry3d next = start_;
  if (!turns(active_)) {
    double s = 0.0;
    if (!closestOnLine(o, d, r.origin, r.dir, &s)) return pose_;
    // Near the line of sight a pixel is a long way along the axis: bound one drag's reach.
    double move = std::clamp(s - startAlong_, -20.0 * size_, 20.0 * size_);
    if (snap) move = kSnapM * std::round(move / kSnapM);
    next.translation() += move * d;
  } else {
    double angle = 0.0;
    Eigen::Vector3d q;
    if (planeMode_) {
      if (!onPlane(o, d, r.origin, r.dir, 1e-3, &q)) return pose_;
      const Eigen::Vector3d v = q - o;
      angle = std::atan2(d.dot(startRadial_.cross(v)), startRadial_.dot(v));
    } else {
      const double j2 = tangentDisplay_.squaredNorm();
      if (j2 < 1e-6) return pose_;
      angle = (Eigen::Vector2d(x, y) - pressDisplay_).dot(tangentDisplay_) / j2;
    }
    if (snap) angle = kSnapRad * std::round(angle / kSnapRad);
    next.linear() = Eigen::AngleAxisd(angle, d).toRotationMatrix() * start_.linear();
  }
  setPose(next);
  return next;
}

void WristHandles::endDrag() { active_ = Handle::None; }

}  // namespace semgrasp::widgets
