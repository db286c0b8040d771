#pragma once

#include <QOpenGLWidget>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

class QMouseEvent;
class QWheelEvent;

namespace passo {

// VTK needs an OpenGL 3.2 core context with depth and stencil and no multisampling. Call before the
// QApplication exists.
void setDefaultSurfaceFormatForVtk();

// A QOpenGLWidget hosting a VTK scene. Debian 12's VTK Qt module is built for Qt 5, so this is our own
// small version of VTK's QVTKOpenGLNativeWidget technique: VTK renders into its own framebuffer inside
// paintGL and the result is blitted into the widget's framebuffer. Mouse: left rotates, middle (or
// shift + left) pans, right or wheel zooms (VTK's trackball camera style).
class VtkView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  [[nodiscard]] vtkRenderer* renderer() const;
  [[nodiscard]] vtkGenericOpenGLRenderWindow* renderWindow() const;

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);
  void makeOnlyContextCurrent();

  vtkNew<vtkGenericOpenGLRenderWindow> m_window;
  vtkNew<vtkRenderer> m_renderer;
  vtkNew<vtkGenericRenderWindowInteractor> m_interactor;
};

}  // namespace passo
