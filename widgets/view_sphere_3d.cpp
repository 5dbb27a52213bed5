#include "widgets/view_sphere_3d.h"

#include <QMouseEvent>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include "widgets/label_colours.h"
#include "widgets/scene_view.h"

namespace semgrasp::widgets {
namespace {

constexpr double kSphereOverObject = 1.6;  // the sphere's radius per the object's half-diagonal: clear of it, close enough to read
constexpr float kEmptyPointPx = 3.0f, kGraspPointPx = 12.0f;
constexpr double kPickPx = 8.0;            // a click this close to a point hits it
constexpr double kClickSlopPx = 4.0;       // a press and release closer than this is a click, not a drag

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* poly) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

}  // namespace

struct ViewSphere3D::Impl {
  vtkSmartPointer<vtkActor> object, shell, empty, grasped, glyph, hand, mark;
};

ViewSphere3D::ViewSphere3D(QWidget* parent) : VtkGlWidget(parent), impl_(std::make_unique<Impl>()) {
  setObjectName("viewSphere3d");
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(1.0);
  ball->SetThetaResolution(16);
  ball->SetPhiResolution(12);
  ball->Update();
  impl_->hand = actorOf(ball->GetOutput());
  impl_->hand->GetProperty()->SetColor(0.42, 0.56, 0.82);  // the hand's blue, as the scene view draws it
  impl_->hand->SetVisibility(0);
  renderer()->AddActor(impl_->hand);
  impl_->mark = actorOf(ball->GetOutput());
  impl_->mark->GetProperty()->SetColor(1.0, 0.55, 0.0);  // the frame picture's orange (core/render/frame_picture.cpp)
  impl_->mark->SetVisibility(0);
  renderer()->AddActor(impl_->mark);
  // A four-sided cone is a camera's frustum: apex at the eye, opening towards the object.
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(4);
  cone->SetHeight(1.0);
  cone->SetRadius(0.45);
  cone->SetCenter(-0.5, 0.0, 0.0);  // apex at the origin, base along -x
  cone->SetDirection(1.0, 0.0, 0.0);
  cone->Update();
  impl_->glyph = actorOf(cone->GetOutput());
  impl_->glyph->GetProperty()->SetColor(0.0, 0.47, 0.84);  // the 2-D disk's selection blue
  impl_->glyph->SetVisibility(0);
  renderer()->AddActor(impl_->glyph);
  resetCamera();
}

ViewSphere3D::~ViewSphere3D() = default;

void ViewSphere3D::setMap(std::shared_ptr<const AffordanceMap> map, std::shared_ptr<const ObjectModel> source) {
  if (map != map_) marked_.reset();  // a mark is a direction estimated on the map it was set on
  map_ = std::move(map);
  source_ = std::move(source);
  if (!map_ || selected_ < 0 || static_cast<size_t>(selected_) >= map_->size()) selected_ = -1;
  if (impl_->object) renderer()->RemoveActor(impl_->object);
  impl_->object = nullptr;
  const Eigen::AlignedBox3d box = source_ ? source_->mesh.bounds() : Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  centre_ = box.center();  // the map's sphere is centred on the bounding-box centre (SPEC step 1)
  radius_ = source_ ? kSphereOverObject * 0.5 * box.diagonal().norm() : 0.15;
  if (source_) {
    impl_->object = actorOf(toPolyData(source_->mesh));
    impl_->object->GetProperty()->SetColor(0.87, 0.80, 0.66);
    renderer()->AddActor(impl_->object);
  }
  rebuild();
  placeMark();
  resetCamera();
}

void ViewSphere3D::refresh() { rebuild(); }

Eigen::Vector3d ViewSphere3D::pointOf(long entry) const {
  if (!map_ || entry < 0 || static_cast<size_t>(entry) >= map_->size()) return centre_;
  return centre_ + radius_ * map_->entries[static_cast<size_t>(entry)].direction.unit();
}

void ViewSphere3D::rebuild() {
  for (auto* a : {&impl_->empty, &impl_->grasped}) {
    if (*a) renderer()->RemoveActor(*a);
    *a = nullptr;
  }
  if (map_) {
    for (const bool withGrasps : {false, true}) {
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> vertices;
      vtkNew<vtkUnsignedCharArray> colours;
      colours->SetNumberOfComponents(3);
      for (size_t i = 0; i < map_->size(); ++i) {
        const MapEntry& e = map_->entries[i];
        if (e.grasps.empty() == withGrasps) continue;
        const Eigen::Vector3d p = pointOf(static_cast<long>(i));
        const vtkIdType id = points->InsertNextPoint(p.data());
        vertices->InsertNextCell(1, &id);
        const QColor c = entryColour(*map_, e);
        const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                                      static_cast<unsigned char>(c.blue())};
        colours->InsertNextTypedTuple(rgb);
      }
      vtkNew<vtkPolyData> poly;
      poly->SetPoints(points);
      poly->SetVerts(vertices);
      poly->GetPointData()->SetScalars(colours);
      auto actor = actorOf(poly);
      actor->GetProperty()->SetPointSize(withGrasps ? kGraspPointPx : kEmptyPointPx);
      actor->GetProperty()->SetRenderPointsAsSpheres(withGrasps);
      renderer()->AddActor(actor);
      (withGrasps ? impl_->grasped : impl_->empty) = actor;
    }
  }
  impl_->hand->SetScale(0.06 * radius_);
  rebuildShell();
  placeGlyph();
}

void ViewSphere3D::rebuildShell() {
  if (impl_->shell) renderer()->RemoveActor(impl_->shell);
  impl_->shell = nullptr;
  if (!map_ || map_->entries.empty()) return;
  // A faint shell just inside the points, over the map's latitudes only: the far side's points
  // show through it dimmed, so a person sees which side of the object a direction is on.
  double lo = 90.0, hi = -90.0;
  for (const MapEntry& e : map_->entries) {
    lo = std::min(lo, e.direction.latDeg);
    hi = std::max(hi, e.direction.latDeg);
  }
  vtkNew<vtkSphereSource> shell;
  shell->SetCenter(centre_.data());
  shell->SetRadius(0.99 * radius_);
  shell->SetStartPhi(90.0 - hi);  // VTK's phi is measured from +z
  shell->SetEndPhi(90.0 - lo);
  shell->SetThetaResolution(48);
  shell->SetPhiResolution(24);
  shell->Update();
  impl_->shell = actorOf(shell->GetOutput());
  impl_->shell->GetProperty()->SetColor(0.97, 0.97, 1.0);
  impl_->shell->GetProperty()->SetOpacity(0.45);
  impl_->shell->GetProperty()->BackfaceCullingOff();
  renderer()->AddActor(impl_->shell);
}

void ViewSphere3D::setSelected(long entry) {
  selected_ = map_ && entry >= 0 && static_cast<size_t>(entry) < map_->size() ? entry : -1;
  placeGlyph();
}

void ViewSphere3D::placeGlyph() {
  impl_->glyph->SetVisibility(selected_ >= 0 ? 1 : 0);
  if (selected_ >= 0) {
    // The glyph's -x (apex to base) turned onto the inward radius: the camera looks at the centre.
    const Eigen::Vector3d out = map_->entries[static_cast<size_t>(selected_)].direction.unit();
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitX(), -out);
    Eigen::Affine3d pose = Eigen::Affine3d::Identity();
    pose.translate(pointOf(selected_));
    pose.rotate(turn);
    pose.scale(0.13 * radius_);
    vtkNew<vtkMatrix4x4> m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m->SetElement(r, c, pose.matrix()(r, c));
    impl_->glyph->SetUserMatrix(m);
  }
  requestRender();
}

std::optional<ViewSphere3D::GlyphAxis> ViewSphere3D::cameraGlyph() const {
  if (!impl_->glyph->GetVisibility()) return std::nullopt;
  // Read from the drawn geometry, not from the pose it was given: the pyramid's apex is the point
  // farthest from the mean of its five, and the base centre the mean of the other four.
  vtkPolyData* poly = vtkPolyData::SafeDownCast(impl_->glyph->GetMapper()->GetInput());
  std::vector<Eigen::Vector3d> points;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double local[4] = {0.0, 0.0, 0.0, 1.0}, world[4];
    poly->GetPoint(i, local);
    impl_->glyph->GetMatrix()->MultiplyPoint(local, world);
    points.emplace_back(world[0], world[1], world[2]);
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p / static_cast<double>(points.size());
  const auto closerToMean = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - mean).norm() < (b - mean).norm(); };
  const Eigen::Vector3d eye = *std::max_element(points.begin(), points.end(), closerToMean);
  return GlyphAxis{eye, (mean * static_cast<double>(points.size()) - eye) / static_cast<double>(points.size() - 1)};
}

void ViewSphere3D::setHandApproach(const Eigen::Vector3d& approachAxis) {
  if (approachAxis.norm() < 1e-9) return;
  // The hand comes along its approach axis, so it sits on the sphere opposite that axis.
  handMarker_ = centre_ - radius_ * approachAxis.normalized();
  impl_->hand->SetPosition(handMarker_.data());
  impl_->hand->SetVisibility(1);
  requestRender();
}

void ViewSphere3D::setMarkedDirection(std::optional<ViewDirection> direction) {
  marked_ = direction;
  placeMark();
  requestRender();
}

std::optional<Eigen::Vector3d> ViewSphere3D::markedPoint() const {
  if (!marked_) return std::nullopt;
  return centre_ + radius_ * marked_->unit();
}

void ViewSphere3D::placeMark() {
  impl_->mark->SetVisibility(marked_ ? 1 : 0);
  if (!marked_) return;
  impl_->mark->SetPosition(markedPoint()->data());
  impl_->mark->SetScale(0.07 * radius_);
}

void ViewSphere3D::resetCamera() {
  vtkCamera* cam = renderer()->GetActiveCamera();
  const double lat = 30.0 * M_PI / 180.0, lon = 240.0 * M_PI / 180.0;
  const double d = 1.15 * radius_ / std::sin(0.5 * 30.0 * M_PI / 180.0);  // the whole sphere inside a 30 degree view
  cam->SetViewAngle(30.0);
  cam->SetFocalPoint(centre_.data());
  cam->SetPosition(centre_.x() + d * std::cos(lat) * std::cos(lon), centre_.y() + d * std::cos(lat) * std::sin(lon),
                   centre_.z() + d * std::sin(lat));
  cam->SetViewUp(0.0, 0.0, 1.0);
  renderer()->ResetCameraClippingRange();
  requestRender();
}

QPointF ViewSphere3D::entryPosition(long entry) const {
  if (!map_ || entry < 0 || static_cast<size_t>(entry) >= map_->size() || width() <= 0 || height() <= 0) return {};
  vtkCamera* cam = renderer()->GetActiveCamera();
  Eigen::Vector3d eye;
  cam->GetPosition(eye.data());
  const Eigen::Vector3d p = pointOf(entry);
  // On the far side of the sphere (as seen from the eye) the point is behind the sphere's limb.
  if ((p - centre_).dot(eye - centre_) < radius_ * radius_) return {};
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(static_cast<double>(width()) / height(), -1.0, 1.0);
  double in[4] = {p.x(), p.y(), p.z(), 1.0}, out[4];
  m->MultiplyPoint(in, out);
  return {(out[0] / out[3] + 1.0) * 0.5 * width(), (1.0 - out[1] / out[3]) * 0.5 * height()};
}

long ViewSphere3D::entryAt(const QPointF& at) const {
  if (!map_) return -1;
  long best = -1;
  double bestPx = kPickPx;
  for (size_t i = 0; i < map_->size(); ++i) {
    const QPointF p = entryPosition(static_cast<long>(i));
    if (p.isNull()) continue;
    const double px = std::hypot(p.x() - at.x(), p.y() - at.y());
    if (px < bestPx) {
      bestPx = px;
      best = static_cast<long>(i);
    }
  }
  return best;
}

void ViewSphere3D::mousePressEvent(QMouseEvent* e) {
  pressAt_ = e->position();
  VtkGlWidget::mousePressEvent(e);
}

void ViewSphere3D::mouseReleaseEvent(QMouseEvent* e) {
  VtkGlWidget::mouseReleaseEvent(e);
  const QPointF moved = e->position() - pressAt_;
  if (e->button() != Qt::LeftButton || std::hypot(moved.x(), moved.y()) > kClickSlopPx) return;  // an orbit, not a click
  const long hit = entryAt(e->position());
  if (hit < 0) return;
  setSelected(hit);
  emit entryClicked(hit);
}

}  // namespace semgrasp::widgets
