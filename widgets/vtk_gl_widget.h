#pragma once
// The project's own Qt6 <-> VTK bridge (Debian 12's QVTKOpenGLNativeWidget is built for Qt5): a
// QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow that renders into Qt's context, with mouse,
// wheel and keys forwarded to a VTK interactor (trackball camera).
//  - VTK renders only inside paintGL, when Qt has made the context current and bound the
//    widget's framebuffer; VTK's render requests (interactor, Render()) become update() calls.
//  - The make-current handler only makes Qt's context current; it never re-binds a framebuffer
//    behind VTK's back.
//  - VTK's GL state cache is reset and pushed/popped around Render(), the frame is blitted into
//    defaultFramebufferObject(), and alpha is cleared to 1 so Qt composites it opaque.
//  - VTK may render fewer pixels than the widget has (setRenderScale): its frame is then scaled up
//    in that blit, and event positions are handed to the interactor in its pixels.
// Needs a real GL platform (xcb): QOpenGLWidget crashes on Qt's offscreen and minimal platforms.
#include <QOpenGLWidget>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace semgrasp::widgets {

class VtkGlWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkGlWidget(QWidget* parent = nullptr);
  ~VtkGlWidget() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // Asks for a redraw (what VTK code should call instead of Render()).
  void requestRender() { update(); }
  // Renders now and returns the frame as it would appear on screen.
  QImage renderToImage();
  int framesRendered() const { return frames_; }
  // Pixels VTK renders per device pixel along each axis: 1 (the default) or less, e.g. 0.5 for a
  // quarter of the pixels. The bench measures a drag at 0.5 (docs/app.md, Responsiveness).
  void setRenderScale(double scale);
  double renderScale() const { return renderScale_; }
  // VTK's pixels per widget unit (the device pixel ratio times the render scale): what event
  // positions are multiplied by before they reach the interactor.
  double renderPixelRatio() const { return devicePixelRatioF() * renderScale_; }
  double lastFrameMs() const { return lastFrameMs_; }  // CPU time of the last paintGL

 signals:
  void rendered();  // after each frame

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  static void onWindowEvent(vtkObject* caller, unsigned long event, void* self, void* callData);
  void setEventPosition(const QPointF& p, Qt::KeyboardModifiers m);
  void forwardKey(QKeyEvent* e, unsigned long vtkEvent);

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkNew<vtkCallbackCommand> callback_;
  bool inPaint_ = false;
  bool glReady_ = false;
  int frames_ = 0;
  double lastFrameMs_ = 0.0;
  double renderScale_ = 1.0;
};

}  // namespace semgrasp::widgets
