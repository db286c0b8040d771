#include "path_view.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>

namespace passo {

PathView::PathView(QWidget* parent) : VtkView(parent) {
  // Path: tubes rather than lines, since core-profile GL ignores line widths.
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(m_path);
  tube->SetRadius(0.035);
  tube->SetNumberOfSides(8);
  vtkNew<vtkLookupTable> speedColours;
  speedColours->SetHueRange(0.66, 0.0);  // blue (slow) to red (fast)
  speedColours->Build();
  vtkNew<vtkPolyDataMapper> pathMapper;
  m_pathMapper = pathMapper;
  pathMapper->SetInputConnection(tube->GetOutputPort());
  pathMapper->SetLookupTable(speedColours);
  pathMapper->SetScalarRange(0.0, 3.0);
  vtkNew<vtkActor> pathActor;
  pathActor->SetMapper(pathMapper);
  pathActor->GetProperty()->SetAmbient(0.35);  // seen from the top, tubes are lit side-on
  renderer()->AddActor(pathActor);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.06);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(m_footFlats);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  vtkNew<vtkPolyDataMapper> flatMapper;
  flatMapper->SetInputConnection(glyphs->GetOutputPort());
  flatMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> flatActor;
  flatActor->SetMapper(flatMapper);
  flatActor->GetProperty()->SetColor(0.15, 0.15, 0.15);
  renderer()->AddActor(flatActor);

  vtkNew<vtkPolyDataMapper> gridMapper;
  gridMapper->SetInputData(m_grid);
  vtkNew<vtkActor> gridActor;
  gridActor->SetMapper(gridMapper);
  gridActor->GetProperty()->SetColor(0.78, 0.80, 0.84);
  gridActor->GetProperty()->LightingOff();  // lines have no normals: lit, they turn black
  renderer()->AddActor(gridActor);
}

void PathView::setPath(const std::vector<Eigen::Vector3d>& position_m, const std::vector<double>& speed_mps,
                       const std::vector<Eigen::Vector3d>& footFlats_m) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> speed;
  speed->SetName("speed_mps");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  for (std::size_t i = 0; i < position_m.size(); ++i) {
    const Eigen::Vector3d& p = position_m[i];
    points->InsertNextPoint(p.x(), p.y(), p.z());
    speed->InsertNextValue(i < speed_mps.size() ? speed_mps[i] : 0.0);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  vtkNew<vtkCellArray> lines;
  if (position_m.size() >= 2) {
    lines->InsertNextCell(static_cast<int>(position_m.size()));
    for (std::size_t i = 0; i < position_m.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  m_path->SetPoints(points);
  m_path->SetLines(lines);
  m_path->GetPointData()->SetScalars(speed);
  // Colour over the speeds this walk reached (the 95th percentile, so one spike does not wash it out).
  std::vector<double> sorted(speed_mps);
  double top = 1.0;
  if (!sorted.empty()) {
    auto at = sorted.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), at, sorted.end());
    top = std::max(0.1, *at);
  }
  m_pathMapper->SetScalarRange(0.0, top);
  m_path->Modified();

  vtkNew<vtkPoints> flats;
  for (const Eigen::Vector3d& p : footFlats_m) flats->InsertNextPoint(p.x(), p.y(), p.z());
  m_footFlats->SetPoints(flats);
  m_footFlats->Modified();

  if (position_m.empty()) {
    lo.setZero();
    hi.setZero();
  }
  rebuildGrid(lo, hi);
  viewFromTop();
}

void PathView::clearPath() {
  setPath({}, {}, {});
}

int PathView::pathPointCount() const {
  return static_cast<int>(m_path->GetNumberOfPoints());
}

void PathView::rebuildGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const double x0 = std::floor(lo.x()) - 1;
  const double x1 = std::ceil(hi.x()) + 1;
  const double y0 = std::floor(lo.y()) - 1;
  const double y1 = std::ceil(hi.y()) + 1;
  const double z = lo.z() - 0.02;  // just under the lowest foot position
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto segment = [&](double ax, double ay, double bx, double by) {
    const vtkIdType a = points->InsertNextPoint(ax, ay, z);
    const vtkIdType b = points->InsertNextPoint(bx, by, z);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  };
  for (double x = x0; x <= x1; x += 1.0) segment(x, y0, x, y1);
  for (double y = y0; y <= y1; y += 1.0) segment(x0, y, x1, y);
  m_grid->SetPoints(points);
  m_grid->SetLines(lines);
  m_grid->Modified();
}

void PathView::viewFromTop() {
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer()->ResetCamera();
  update();
}

void PathView::viewFromSide() {
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(0, -1, 0.3);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer()->ResetCamera();
  update();
}

}  // namespace passo
