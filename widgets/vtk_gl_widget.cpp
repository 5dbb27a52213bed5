#include "widgets/vtk_gl_widget.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>

namespace semgrasp::widgets {

VtkGlWidget::VtkGlWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);
  window_->SetReadyForRendering(false);  // until Qt's context exists and paintGL runs
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->SetMultiSamples(0);
  window_->AddRenderer(renderer_);
  callback_->SetClientData(this);
  callback_->SetCallback(&VtkGlWidget::onWindowEvent);
  for (unsigned long ev : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowFrameEvent,
                           vtkCommand::WindowIsDirectEvent, vtkCommand::WindowSupportsOpenGLEvent})
    window_->AddObserver(ev, callback_);
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();  // the interactor's render requests arrive as RenderEvent
  interactor_->AddObserver(vtkCommand::RenderEvent, callback_);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  renderer_->SetBackground(0.96, 0.96, 0.97);
}

VtkGlWidget::~VtkGlWidget() {
  // Free VTK's GL resources in Qt's context while it still exists.
  if (glReady_) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
  window_->RemoveObserver(callback_);
  interactor_->RemoveObserver(callback_);
}

vtkRenderer* VtkGlWidget::renderer() const { return renderer_.GetPointer(); }
vtkGenericOpenGLRenderWindow* VtkGlWidget::renderWindow() const { return window_.GetPointer(); }
vtkGenericRenderWindowInteractor* VtkGlWidget::interactor() const { return interactor_.GetPointer(); }

void VtkGlWidget::onWindowEvent(vtkObject*, unsigned long event, void* self, void* callData) {
  auto* w = static_cast<VtkGlWidget*>(self);
  switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Only the context: binding Qt's framebuffer here would undo VTK's own bindings mid-render.
      if (w->context() != nullptr && QOpenGLContext::currentContext() != w->context())
        w->context()->makeCurrent(w->context()->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) = w->context() != nullptr && QOpenGLContext::currentContext() == w->context();
      break;
    case vtkCommand::WindowIsDirectEvent:
    case vtkCommand::WindowSupportsOpenGLEvent:
      *static_cast<int*>(callData) = 1;
      break;
    case vtkCommand::WindowFrameEvent:
    case vtkCommand::RenderEvent:
      if (!w->inPaint_) w->update();
      break;
    default:
      break;
  }
}

void VtkGlWidget::initializeGL() {
  window_->SetReadyForRendering(true);
  window_->InitializeFromCurrentContext();
  window_->SetReadyForRendering(false);
  window_->SetMapped(1);
  interactor_->Initialize();
  interactor_->Enable();
  glReady_ = true;
}

void VtkGlWidget::resizeGL(int w, int h) {
  const double ratio = renderPixelRatio();
  const int pw = std::max(1, static_cast<int>(w * ratio + 0.5)), ph = std::max(1, static_cast<int>(h * ratio + 0.5));
  window_->SetSize(pw, ph);
  interactor_->SetSize(pw, ph);
  interactor_->ConfigureEvent();
}

void VtkGlWidget::setRenderScale(double scale) {
  renderScale_ = std::clamp(scale, 0.1, 1.0);
  // At 1 VTK blits its frame itself; below 1 paintGL blits it, scaled up to the widget.
  if (renderScale_ == 1.0) {
    window_->SetFrameBlitModeToBlitToCurrent();
  } else {
    window_->SetFrameBlitModeToNoBlit();
  }
  resizeGL(width(), height());
  update();
}

void VtkGlWidget::paintGL() {
  if (!glReady_) return;
  QElapsedTimer timer;
  timer.start();
  inPaint_ = true;
  window_->SetReadyForRendering(true);
  vtkOpenGLState* state = window_->GetState();
  state->Reset();  // Qt changed GL state since the last frame: re-read it
  state->Push();
  window_->Render();  // into VTK's framebuffer; at scale 1 VTK blits it to the bound defaultFramebufferObject()
  QOpenGLFunctions* f = context()->functions();
  if (renderScale_ != 1.0) {  // the smaller frame, scaled up with linear filtering
    f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    const int* size = window_->GetSize();
    const double dpr = devicePixelRatioF();
    window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, static_cast<int>(std::lround(width() * dpr)),
                                    static_cast<int>(std::lround(height() * dpr)), GL_COLOR_BUFFER_BIT, GL_LINEAR);
  }
  state->Pop();
  window_->SetReadyForRendering(false);
  // VTK leaves alpha as it rendered it; Qt would composite a translucent widget.
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  inPaint_ = false;
  ++frames_;
  lastFrameMs_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  emit rendered();
}

QImage VtkGlWidget::renderToImage() { return grabFramebuffer(); }

void VtkGlWidget::setEventPosition(const QPointF& p, Qt::KeyboardModifiers m) {
  const double ratio = renderPixelRatio();
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * ratio + 0.5), static_cast<int>(p.y() * ratio + 0.5),
                                        (m & Qt::ControlModifier) ? 1 : 0, (m & Qt::ShiftModifier) ? 1 : 0);
  interactor_->SetAltKey((m & Qt::AltModifier) ? 1 : 0);
}

void VtkGlWidget::mousePressEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  interactor_->SetRepeatCount(0);
  switch (e->button()) {
    case Qt::LeftButton: interactor_->LeftButtonPressEvent(); break;
    case Qt::MiddleButton: interactor_->MiddleButtonPressEvent(); break;
    case Qt::RightButton: interactor_->RightButtonPressEvent(); break;
    default: break;
  }
}

void VtkGlWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  interactor_->SetRepeatCount(1);
  if (e->button() == Qt::LeftButton) interactor_->LeftButtonPressEvent();
}

void VtkGlWidget::mouseReleaseEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton: interactor_->LeftButtonReleaseEvent(); break;
    case Qt::MiddleButton: interactor_->MiddleButtonReleaseEvent(); break;
    case Qt::RightButton: interactor_->RightButtonReleaseEvent(); break;
    default: break;
  }
}

void VtkGlWidget::mouseMoveEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  interactor_->MouseMoveEvent();
}

void VtkGlWidget::wheelEvent(QWheelEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  const int dy = e->angleDelta().y();
  if (dy > 0) interactor_->MouseWheelForwardEvent();
  if (dy < 0) interactor_->MouseWheelBackwardEvent();
  e->accept();
}

void VtkGlWidget::forwardKey(QKeyEvent* e, unsigned long vtkEvent) {
  const QString text = e->text();
  const char c = text.isEmpty() ? '\0' : text.at(0).toLatin1();
  const QByteArray sym = QKeySequence(e->key()).toString().toLatin1();
  interactor_->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0, (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, c,
                                      e->isAutoRepeat() ? 1 : 0, sym.constData());
  interactor_->SetAltKey((e->modifiers() & Qt::AltModifier) ? 1 : 0);
  interactor_->InvokeEvent(vtkEvent, nullptr);
  if (vtkEvent == vtkCommand::KeyPressEvent && c != '\0') interactor_->InvokeEvent(vtkCommand::CharEvent, nullptr);
}

void VtkGlWidget::keyPressEvent(QKeyEvent* e) { forwardKey(e, vtkCommand::KeyPressEvent); }
void VtkGlWidget::keyReleaseEvent(QKeyEvent* e) { forwardKey(e, vtkCommand::KeyReleaseEvent); }

void VtkGlWidget::enterEvent(QEnterEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  interactor_->EnterEvent();
}

void VtkGlWidget::leaveEvent(QEvent*) { interactor_->LeaveEvent(); }

}  // namespace semgrasp::widgets
