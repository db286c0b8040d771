#include "vtk_view.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace passo {

void setDefaultSurfaceFormatForVtk() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);

  // VTK must not render before Qt has made a context for it (platform-notes.md).
  m_window->SetReadyForRendering(false);
  m_window->SetFrameBlitModeToNoBlit();
  m_window->AddRenderer(m_renderer);
  m_renderer->SetBackground(0.97, 0.97, 0.98);

  // VTK asks for its context in the middle of a render. Make only the context current: calling
  // QOpenGLWidget::makeCurrent() would rebind Qt's framebuffer behind VTK's back.
  vtkNew<vtkCallbackCommand> makeCurrent;
  makeCurrent->SetClientData(this);
  makeCurrent->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<VtkView*>(self)->makeOnlyContextCurrent(); });
  m_window->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);

  vtkNew<vtkCallbackCommand> isCurrent;
  isCurrent->SetClientData(this);
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void* callData) {
    auto* view = static_cast<VtkView*>(self);
    *static_cast<bool*>(callData) = view->context() != nullptr && QOpenGLContext::currentContext() == view->context();
  });
  m_window->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);

  // The interactor never renders itself: the trackball style's render requests become Qt repaints.
  m_interactor->SetRenderWindow(m_window);
  m_interactor->EnableRenderOff();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  m_interactor->SetInteractorStyle(style);
  vtkNew<vtkCallbackCommand> repaint;
  repaint->SetClientData(this);
  repaint->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<VtkView*>(self)->update(); });
  m_interactor->AddObserver(vtkCommand::RenderEvent, repaint);
}

VtkView::~VtkView() {
  // Release VTK's GL resources while our context still exists.
  if (context() != nullptr) {
    makeCurrent();
    m_window->Finalize();
    doneCurrent();
  }
}

vtkRenderer* VtkView::renderer() const {
  return m_renderer;
}

vtkGenericOpenGLRenderWindow* VtkView::renderWindow() const {
  return m_window;
}

void VtkView::makeOnlyContextCurrent() {
  if (context() != nullptr) context()->makeCurrent(context()->surface());
}

void VtkView::initializeGL() {
  m_window->SetIsCurrent(true);
  m_window->InitializeFromCurrentContext();
  m_interactor->Initialize();
}

void VtkView::resizeGL(int width, int height) {
  const qreal ratio = devicePixelRatioF();
  const int w = static_cast<int>(width * ratio);
  const int h = static_cast<int>(height * ratio);
  m_window->SetSize(w, h);
  m_interactor->SetSize(w, h);
}

void VtkView::paintGL() {
  m_window->SetReadyForRendering(true);
  m_window->Render();
  m_window->SetReadyForRendering(false);

  // Copy VTK's display framebuffer into the widget's own framebuffer, through VTK's state cache so
  // that VTK's idea of the bound framebuffer stays true.
  vtkOpenGLState* state = m_window->GetState();
  state->PushDrawFramebufferBinding();
  state->vtkglBindFramebuffer(0x8CA9 /* GL_DRAW_FRAMEBUFFER */, defaultFramebufferObject());
  m_window->BlitDisplayFramebuffer();
  state->PopDrawFramebufferBinding();

  // VTK leaves alpha below 1 on lines and edges; Qt composes the widget with that alpha (grab() shows
  // the lines black). The 3D view is opaque: set alpha to 1 everywhere.
  QOpenGLFunctions* gl = context()->functions();
  gl->glBindFramebuffer(0x8CA9 /* GL_DRAW_FRAMEBUFFER */, defaultFramebufferObject());
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void VtkView::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
  const qreal ratio = devicePixelRatioF();
  const QPointF p = event->position() * ratio;
  const bool ctrl = (event->modifiers() & Qt::ControlModifier) != 0;
  const bool shift = (event->modifiers() & Qt::ShiftModifier) != 0;
  m_interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()), ctrl ? 1 : 0, shift ? 1 : 0);
  m_interactor->InvokeEvent(vtkEvent, nullptr);
  update();
}

void VtkView::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkView::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* event) {
  forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkView::wheelEvent(QWheelEvent* event) {
  const qreal ratio = devicePixelRatioF();
  const QPointF p = event->position() * ratio;
  m_interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()));
  m_interactor->InvokeEvent(
      event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, nullptr);
  update();
}

}  // namespace passo
