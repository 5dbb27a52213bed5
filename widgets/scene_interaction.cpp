#include "widgets/scene_interaction.h"

#include <QEnterEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <cmath>

#include "widgets/vtk_gl_widget.h"
#include "widgets/wrist_handles.h"

namespace semgrasp::widgets {

SceneInteraction::SceneInteraction(VtkGlWidget& view, WristHandles& handles) : view_(view), handles_(handles) {
  view_.installEventFilter(this);
}

bool SceneInteraction::eventFilter(QObject* watched, QEvent* event) {
  if (watched != &view_) return false;
  switch (event->type()) {
    case QEvent::Enter: enter(static_cast<QEnterEvent*>(event)->position()); return false;
    case QEvent::Leave: leave(); return false;
    default: break;
  }
  // QWidget::event drops input to a disabled widget before its handlers; the filter runs before
  // that check, so it drops it too.
  if (!view_.isEnabled()) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: return press(static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonDblClick: return doubleClick(static_cast<QMouseEvent*>(event));
    case QEvent::MouseMove: return move(static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonRelease: return release(static_cast<QMouseEvent*>(event));
    case QEvent::KeyPress: return static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape && escape();
    case QEvent::Wheel:
      emit cameraTouched();
      return false;
    default: return false;
  }
}

void SceneInteraction::handlesHiding() {
  if (handles_.dragging()) {
    handles_.endDrag();
    emit wristDragFinished();
  }
  view_.unsetCursor();
}

Eigen::Vector2d SceneInteraction::displayOf(const QPointF& p) const {
  // As VtkGlWidget hands positions to the interactor: VTK's pixels, y up from the bottom row.
  const double ratio = view_.renderPixelRatio();
  return {std::round(p.x() * ratio), view_.interactor()->GetSize()[1] - std::round(p.y() * ratio) - 1.0};
}

bool SceneInteraction::beginDrag(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || !handles_.visible()) return false;
  const Eigen::Vector2d d = displayOf(e->position());
  if (!handles_.beginDrag(d.x(), d.y())) return false;
  view_.setCursor(Qt::ClosedHandCursor);
  view_.requestRender();
  e->accept();
  return true;
}

void SceneInteraction::hover(const Eigen::Vector2d& display) {
  using Handle = WristHandles::Handle;
  const Handle under = handles_.visible() ? handles_.pick(display.x(), display.y()) : Handle::None;
  if (under == handles_.highlight()) return;
  handles_.setHighlight(under);
  if (under == Handle::None)
    view_.unsetCursor();
  else
    view_.setCursor(Qt::OpenHandCursor);
  view_.requestRender();
}

bool SceneInteraction::press(QMouseEvent* e) {
  if (handles_.dragging()) return true;  // other buttons during a drag do nothing
  if (beginDrag(e)) return true;
  emit cameraTouched();
  return false;
}

bool SceneInteraction::doubleClick(QMouseEvent* e) {
  if (handles_.dragging()) return true;
  return beginDrag(e);
}

bool SceneInteraction::move(QMouseEvent* e) {
  const Eigen::Vector2d d = displayOf(e->position());
  if (handles_.dragging()) {
    const Eigen::Isometry3d wrist = handles_.updateDrag(d.x(), d.y(), (e->modifiers() & Qt::ShiftModifier) != 0);
    view_.requestRender();
    emit wristDragged(wrist);
    return true;
  }
  if (e->buttons() == Qt::NoButton) hover(d);  // not while the camera turns
  return false;
}

bool SceneInteraction::release(QMouseEvent* e) {
  if (!handles_.dragging()) return false;
  if (e->button() != Qt::LeftButton) return true;
  handles_.endDrag();
  handles_.setHighlight(WristHandles::Handle::None);
  view_.unsetCursor();
  hover(displayOf(e->position()));  // still over the handle: lit and open hand again
  view_.requestRender();
  emit wristDragFinished();
  return true;
}

bool SceneInteraction::escape() {
  if (!handles_.dragging()) return false;
  const Eigen::Isometry3d start = handles_.dragStart();
  handles_.endDrag();
  handles_.setPose(start);
  handles_.setHighlight(WristHandles::Handle::None);
  view_.unsetCursor();
  view_.requestRender();
  emit wristDragged(start);
  emit wristDragFinished();
  return true;
}

void SceneInteraction::enter(const QPointF& p) {
  // Entering straight onto a handle lights it: the first motion may arrive as the enter alone.
  if (!handles_.dragging()) hover(displayOf(p));
}

void SceneInteraction::leave() {
  if (handles_.dragging() || handles_.highlight() == WristHandles::Handle::None) return;
  handles_.setHighlight(WristHandles::Handle::None);
  view_.unsetCursor();
  view_.requestRender();
}

}  // namespace semgrasp::widgets
