#include "widgets/scene_view.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkOutlineSource.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <algorithm>
#include <cmath>

#include "widgets/scene_interaction.h"

namespace semgrasp::widgets {

vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.vertices[i].data());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

namespace {

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* poly, double r, double g, double b, double opacity = 1.0) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

vtkSmartPointer<vtkMatrix4x4> toMatrix(const Eigen::Isometry3d& t) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, t.matrix()(r, c));
  return m;
}

// Distinct outline colours for part regions (grip, opening, handle ...).
constexpr double kPartColours[][3] = {{0.85, 0.33, 0.10}, {0.00, 0.60, 0.50}, {0.80, 0.47, 0.74},
                                      {0.90, 0.62, 0.00}, {0.34, 0.71, 0.91}, {0.60, 0.60, 0.20}};

}  // namespace

struct SceneView::Impl {
  vtkSmartPointer<vtkActor> object, table, grid, contacts;
  std::vector<vtkSmartPointer<vtkActor>> parts, links;
  std::shared_ptr<const HandModel> hand;
  std::unique_ptr<WristHandles> handles;
  // Declared after the handles it uses, so destroyed before them (a QObject child would outlive them).
  std::unique_ptr<SceneInteraction> interaction;
  bool handlesWanted = false;
  enum class Camera { kDefault, kFitted, kPerson };  // who placed the camera last: a resize keeps the person's
  Camera camera = Camera::kDefault;
  bool partsVisible = true;
  Eigen::AlignedBox3d bounds{Eigen::Vector3d(-0.1, -0.1, 0.0), Eigen::Vector3d(0.1, 0.1, 0.1)};
};

SceneView::SceneView(QWidget* parent) : VtkGlWidget(parent), impl_(std::make_unique<Impl>()) {
  // The table (or door) z = 0: a light plane with a 2 cm grid, 60 cm across.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.3, -0.3, 0.0);
  plane->SetPoint1(0.3, -0.3, 0.0);
  plane->SetPoint2(-0.3, 0.3, 0.0);
  plane->SetResolution(30, 30);
  plane->Update();
  impl_->table = actorOf(plane->GetOutput(), 0.92, 0.92, 0.92);
  impl_->grid = actorOf(plane->GetOutput(), 0.78, 0.78, 0.80);
  impl_->grid->GetProperty()->SetRepresentationToWireframe();
  impl_->table->SetPosition(0.0, 0.0, -0.0005);  // just below the grid lines
  impl_->table->GetProperty()->SetAmbient(0.7);     // light at any camera angle: it is only a floor
  impl_->table->GetProperty()->SetDiffuse(0.3);
  renderer()->AddActor(impl_->table);
  renderer()->AddActor(impl_->grid);
  impl_->handles = std::make_unique<WristHandles>(renderer());
  impl_->interaction = std::make_unique<SceneInteraction>(*this, *impl_->handles);
  connect(impl_->interaction.get(), &SceneInteraction::wristDragged, this, &SceneView::wristDragged);
  connect(impl_->interaction.get(), &SceneInteraction::wristDragFinished, this, &SceneView::wristDragFinished);
  connect(impl_->interaction.get(), &SceneInteraction::cameraTouched, this, [this] { impl_->camera = Impl::Camera::kPerson; });
  resetCamera();
}

SceneView::~SceneView() = default;

void SceneView::setObject(const ObjectModel& object) {
  clearObject();
  impl_->object = actorOf(toPolyData(object.mesh), 0.87, 0.80, 0.66, 0.55);
  renderer()->AddActor(impl_->object);
  setParts(object.info.parts);
  impl_->bounds = object.mesh.bounds();
  // A few cm: big enough to grab beside a mug, small enough not to hide a small part.
  impl_->handles->setSize(std::clamp(0.3 * impl_->bounds.diagonal().norm(), 0.03, 0.06));
  objectTriangles_ = static_cast<int>(object.mesh.triangles.size());
  resetCamera();
}

void SceneView::setParts(const std::vector<PartRegion>& parts) {
  for (auto& a : impl_->parts) renderer()->RemoveActor(a);
  impl_->parts.clear();
  size_t k = 0;
  for (const PartRegion& part : parts) {
    vtkNew<vtkOutlineSource> box;
    box->SetBounds(part.box.min().x(), part.box.max().x(), part.box.min().y(), part.box.max().y(), part.box.min().z(),
                   part.box.max().z());
    box->Update();
    const double* c = kPartColours[k++ % (sizeof kPartColours / sizeof kPartColours[0])];
    auto actor = actorOf(box->GetOutput(), c[0], c[1], c[2]);
    actor->GetProperty()->SetLineWidth(2.0f);
    actor->SetVisibility(impl_->partsVisible ? 1 : 0);
    impl_->parts.push_back(actor);
    renderer()->AddActor(actor);
  }
  requestRender();
}

void SceneView::clearObject() {
  if (impl_->object) renderer()->RemoveActor(impl_->object);
  impl_->object = nullptr;
  for (auto& a : impl_->parts) renderer()->RemoveActor(a);
  impl_->parts.clear();
  objectTriangles_ = 0;
  requestRender();
}

void SceneView::setHand(std::shared_ptr<const HandModel> hand) {
  for (auto& a : impl_->links) renderer()->RemoveActor(a);
  impl_->links.clear();
  impl_->hand = std::move(hand);
  updateWristHandlesVisibility();
  if (!impl_->hand) return;
  for (const HandLink& link : impl_->hand->links()) {
    auto actor = actorOf(toPolyData(link.mesh), 0.42, 0.56, 0.82);
    actor->GetProperty()->SetSpecular(0.2);
    impl_->links.push_back(actor);
    renderer()->AddActor(actor);
  }
  requestRender();
}

void SceneView::setHandState(const HandState& state) {
  impl_->handles->setPose(state.wrist);
  if (impl_->hand) {
    const auto poses = impl_->hand->linkPoses(state);
    for (size_t l = 0; l < poses.size() && l < impl_->links.size(); ++l) impl_->links[l]->SetUserMatrix(toMatrix(poses[l]));
  }
  requestRender();
}

void SceneView::setHandVisible(bool visible) {
  for (auto& a : impl_->links) a->SetVisibility(visible ? 1 : 0);
  requestRender();
}

void SceneView::setContacts(const std::vector<Contact>& contacts, double mu) {
  if (impl_->contacts) renderer()->RemoveActor(impl_->contacts);
  impl_->contacts = nullptr;
  contactCount_ = contacts.size();
  if (contacts.empty()) {
    requestRender();
    return;
  }
  vtkNew<vtkAppendPolyData> all;
  const double height = 0.008;
  for (const Contact& c : contacts) {
    vtkNew<vtkSphereSource> dot;
    dot->SetCenter(c.position.data());
    dot->SetRadius(0.0012);
    dot->Update();
    all->AddInputData(dot->GetOutput());
    // The cone's apex sits on the contact and it opens out of the object, against the normal.
    vtkNew<vtkConeSource> cone;
    cone->SetResolution(16);
    cone->SetHeight(height);
    cone->SetRadius(height * mu);
    const Eigen::Vector3d centre = c.position - 0.5 * height * c.normal;
    cone->SetCenter(centre.data());
    cone->SetDirection(c.normal.data());
    cone->CappingOff();
    cone->Update();
    all->AddInputData(cone->GetOutput());
  }
  all->Update();
  impl_->contacts = actorOf(all->GetOutput(), 0.86, 0.16, 0.12, 0.8);
  renderer()->AddActor(impl_->contacts);
  requestRender();
}

void SceneView::setPartsVisible(bool visible) {
  impl_->partsVisible = visible;
  for (auto& a : impl_->parts) a->SetVisibility(visible ? 1 : 0);
  requestRender();
}

void SceneView::resetCamera() {
  const Eigen::Vector3d c = impl_->bounds.center();
  const double r = std::max(0.05, 0.5 * impl_->bounds.diagonal().norm());
  vtkCamera* cam = renderer()->GetActiveCamera();
  cam->SetFocalPoint(c.x(), c.y(), c.z());
  // From the front-left and above, as the grasp pictures of docs/method.md: lat 30, lon 240.
  // Far enough for the whole hand (about 30 cm across with its fingers out) beside the object.
  // The view angle is vertical: a view narrower than tall backs off (partly: the margin for the
  // hand is generous) so the width fits too.
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  const double lat = 30.0 * M_PI / 180.0, lon = 240.0 * M_PI / 180.0, d = 3.0 * (r + 0.12) / std::sqrt(std::clamp(aspect, 0.25, 1.0));
  cam->SetPosition(c.x() + d * std::cos(lat) * std::cos(lon), c.y() + d * std::cos(lat) * std::sin(lon), c.z() + d * std::sin(lat));
  cam->SetViewUp(0.0, 0.0, 1.0);
  cam->SetViewAngle(30.0);
  renderer()->ResetCameraClippingRange();
  impl_->camera = Impl::Camera::kDefault;
  requestRender();
}

Eigen::AlignedBox3d SceneView::handBounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& a : impl_->links) {
    if (!a->GetVisibility()) continue;
    double b[6];
    a->GetBounds(b);  // with the link's pose applied
    box.extend(Eigen::Vector3d(b[0], b[2], b[4]));
    box.extend(Eigen::Vector3d(b[1], b[3], b[5]));
  }
  return box;
}

void SceneView::fitView() {
  Eigen::AlignedBox3d box = handBounds();
  if (impl_->object) box.extend(impl_->bounds);
  if (impl_->contacts) {
    double b[6];
    impl_->contacts->GetBounds(b);
    box.extend(Eigen::Vector3d(b[0], b[2], b[4]));
    box.extend(Eigen::Vector3d(b[1], b[3], b[5]));
  }
  if (box.isEmpty()) return;
  vtkCamera* cam = renderer()->GetActiveCamera();
  Eigen::Vector3d from, at;
  cam->GetPosition(from.data());
  cam->GetFocalPoint(at.data());
  const Eigen::Vector3d back = (from - at).normalized();  // the person's direction is kept
  // The bounding sphere inside the frustum: its distance is r / sin(half the narrower angle).
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  const double vHalf = 0.5 * cam->GetViewAngle() * M_PI / 180.0;
  const double half = std::min(vHalf, std::atan(std::tan(vHalf) * aspect));
  const double kMargin = 1.08;  // a little air around the hand's fingertips
  const double r = std::max(0.01, 0.5 * box.diagonal().norm());
  const Eigen::Vector3d c = box.center(), eye = c + back * (kMargin * r / std::sin(half));
  cam->SetFocalPoint(c.x(), c.y(), c.z());
  cam->SetPosition(eye.x(), eye.y(), eye.z());
  renderer()->ResetCameraClippingRange();
  impl_->camera = Impl::Camera::kFitted;
  requestRender();
}

QRectF SceneView::handScreenBounds() const {
  const Eigen::AlignedBox3d box = handBounds();
  if (box.isEmpty() || width() <= 0 || height() <= 0) return {};
  vtkCamera* cam = renderer()->GetActiveCamera();
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(static_cast<double>(width()) / height(), -1.0, 1.0);
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    double in[4] = {p.x(), p.y(), p.z(), 1.0}, out[4];
    m->MultiplyPoint(in, out);
    const double x = (out[0] / out[3] + 1.0) * 0.5 * width(), y = (1.0 - out[1] / out[3]) * 0.5 * height();
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

void SceneView::resizeGL(int w, int h) {
  VtkGlWidget::resizeGL(w, h);
  if (impl_->camera == Impl::Camera::kDefault) resetCamera();
  else if (impl_->camera == Impl::Camera::kFitted) fitView();
}

void SceneView::setWristHandlesVisible(bool visible) {
  impl_->handlesWanted = visible;
  updateWristHandlesVisibility();
}

void SceneView::setGraspShown(bool shown) {
  if (shown == impl_->handles->quiet()) return;
  // A grasp is what the person looks at: the handles over it go quiet, so it shows through.
  impl_->handles->setQuiet(shown);
  requestRender();
}

bool SceneView::wristHandlesVisible() const { return impl_->handles->visible(); }
const WristHandles& SceneView::wristHandles() const { return *impl_->handles; }

void SceneView::updateWristHandlesVisibility() {
  const bool show = impl_->handlesWanted && impl_->hand != nullptr;
  if (!show) impl_->interaction->handlesHiding();
  impl_->handles->setVisible(show);
  requestRender();
}

}  // namespace semgrasp::widgets
