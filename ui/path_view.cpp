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
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include "report_plot.h"

namespace passo {

namespace {

// A walk of the clinic's length drawn at true size: the path's tube, a selected stride's, the foot-flat dots.
constexpr double kPathRadiusM = 0.035;
constexpr double kHighlightRadiusM = 0.08;
constexpr double kFootFlatRadiusM = 0.06;

}  // namespace

PathView::PathView(QWidget* parent) : VtkView(parent) {
  // Path: tubes rather than lines, since core-profile GL ignores line widths.
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(m_path);
  tube->SetRadius(kPathRadiusM);
  tube->SetNumberOfSides(8);
  m_pathTube = tube;
  vtkNew<vtkLookupTable> speedColours;
  m_speedColours = speedColours;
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
  addSpeedScale();

  vtkNew<vtkTubeFilter> highlightTube;
  highlightTube->SetInputData(m_highlight);
  highlightTube->SetRadius(kHighlightRadiusM);
  highlightTube->SetNumberOfSides(10);
  m_highlightTube = highlightTube;
  vtkNew<vtkPolyDataMapper> highlightMapper;
  highlightMapper->SetInputConnection(highlightTube->GetOutputPort());
  highlightMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> highlightActor;
  highlightActor->SetMapper(highlightMapper);
  highlightActor->GetProperty()->SetColor(1.0, 0.72, 0.0);
  highlightActor->GetProperty()->SetAmbient(0.8);
  highlightActor->GetProperty()->SetDiffuse(0.4);
  renderer()->AddActor(highlightActor);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(kFootFlatRadiusM);
  m_footFlatSphere = sphere;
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
  m_kept.clear();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  // Points closer than the spacing to the last one kept add nothing on screen: the foot standing still
  // repeats its position hundreds of times, and a path of kilometres is drawn with a point every few
  // centimetres (a selected stride is drawn from every sample: highlight()).
  Eigen::Vector3d extentLo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d extentHi = Eigen::Vector3d::Constant(-1e300);
  double travelled = 0;
  for (std::size_t i = 0; i < position_m.size(); ++i) {
    extentLo = extentLo.cwiseMin(position_m[i]);
    extentHi = extentHi.cwiseMax(position_m[i]);
    if (i > 0) travelled += (position_m[i] - position_m[i - 1]).norm();
  }
  const double kMinSpacingM = std::clamp(travelled / 40000.0, 0.005, 0.05);
  // Drawn at their true size (a 7 cm tube, 12 cm dots) up to 12 m across, a clinic's loop; a longer walk's
  // path would be thinner than a pixel (the 680 m outdoor route's was a faint dotted trace), so its tubes
  // grow with it while the whole walk is in view (the top and side views; Follow draws them true). Its dots
  // grow too, but never past a quarter of a stride: beyond, they ran into a dark line over the path.
  const Eigen::Vector3d extent = position_m.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(extentHi - extentLo);
  m_wholeWalkThickness = std::max(1.0, std::max(extent.x(), extent.y()) / 12.0);
  std::vector<vtkIdType> ids;
  for (std::size_t i = 0; i < position_m.size(); ++i) {
    const Eigen::Vector3d& p = position_m[i];
    const bool last = i + 1 == position_m.size();
    if (!ids.empty() && !last && (p - position_m[m_kept.back()]).norm() < kMinSpacingM) continue;
    ids.push_back(points->InsertNextPoint(p.x(), p.y(), p.z()));
    m_kept.push_back(i);
    speed->InsertNextValue(i < speed_mps.size() ? speed_mps[i] : 0.0);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  vtkNew<vtkCellArray> lines;
  if (ids.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  m_path->SetPoints(points);
  m_path->SetLines(lines);
  m_positions = position_m;
  highlight(std::nullopt);
  m_path->GetPointData()->SetScalars(speed);
  // Colour over the speeds this walk reached (the 95th percentile, so one spike does not wash it out),
  // up to the next whole m/s so that the scale reads in whole numbers.
  std::vector<double> sorted(speed_mps);
  double top = 1.0;
  if (!sorted.empty()) {
    auto at = sorted.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), at, sorted.end());
    top = std::max(1.0, std::ceil(*at));
  }
  m_pathMapper->SetScalarRange(0.0, top);
  m_speedColours->SetTableRange(0.0, top);
  m_speedScale->SetNumberOfLabels(top <= 5 ? static_cast<int>(top) + 1 : 2);
  m_speedScale->SetVisibility(position_m.empty() ? 0 : 1);  // no key for an empty view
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

// The colours' key in a corner: without it blue and red say slow and fast but not how slow or fast.
void PathView::addSpeedScale() {
  vtkNew<vtkScalarBarActor> scale;
  m_speedScale = scale;
  scale->SetLookupTable(m_speedColours);
  scale->SetTitle(tr("speed (m/s)").toStdString().c_str());
  scale->SetOrientationToHorizontal();
  scale->SetLabelFormat("%.0f");
  scale->SetNumberOfLabels(2);     // whole m/s (setPath); VTK's default 5 read "0 0 0 1 1" over 0-1
  scale->SetVisibility(0);         // until there is a path
  scale->SetPosition(0.02, 0.02);  // viewport fractions: bottom left
  scale->SetWidth(0.32);
  scale->SetHeight(0.13);
  scale->SetBarRatio(0.25);
  for (vtkTextProperty* text : {scale->GetTitleTextProperty(), scale->GetLabelTextProperty()}) {
    text->SetColor(0.2, 0.2, 0.2);  // on the light background; VTK's default is white
    text->ShadowOff();
    text->ItalicOff();
    text->BoldOff();
  }
  renderer()->AddActor2D(scale);
}

void PathView::clearPath() {
  setPath({}, {}, {});
}

int PathView::pathPointCount() const {
  return static_cast<int>(m_path->GetNumberOfPoints());
}

std::size_t PathView::sourcePointCount() const {
  return m_positions.size();
}

int PathView::highlightPointCount() const {
  m_highlightTube->Update();
  return static_cast<int>(m_highlightTube->GetOutput()->GetNumberOfPoints());
}

void PathView::highlight(std::optional<std::pair<std::size_t, std::size_t>> samples) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  m_highlighted.reset();
  if (samples && samples->first < samples->second && samples->second < m_positions.size()) {
    m_highlighted = samples;
    // vtkTubeFilter drops a polyline whose points coincide (the foot standing still): keep points that
    // moved at least a millimetre.
    std::vector<vtkIdType> ids;
    Eigen::Vector3d last = m_positions[samples->first];
    ids.push_back(points->InsertNextPoint(last.x(), last.y(), last.z()));
    for (std::size_t i = samples->first + 1; i <= samples->second; ++i) {
      const Eigen::Vector3d& p = m_positions[i];
      if ((p - last).norm() < 1e-3) continue;
      ids.push_back(points->InsertNextPoint(p.x(), p.y(), p.z()));
      last = p;
    }
    if (ids.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  m_highlight->SetPoints(points);
  m_highlight->SetLines(lines);
  m_highlight->Modified();
  update();
}

void PathView::drawThickness(double thickness) {
  m_pathTube->SetRadius(kPathRadiusM * thickness);
  m_highlightTube->SetRadius(kHighlightRadiusM * thickness);
  m_footFlatSphere->SetRadius(std::min(kFootFlatRadiusM * thickness, 0.3));
}

void PathView::viewFollow() {
  if (m_positions.size() < 2) return;
  drawThickness(1.0);  // a few strides in view: true size
  const std::size_t first = m_highlighted ? m_highlighted->first : 0;
  const std::size_t last = m_highlighted ? m_highlighted->second : std::min<std::size_t>(m_positions.size() - 1, 400);
  const Eigen::Vector3d a = m_positions[first];
  const Eigen::Vector3d b = m_positions[last];
  Eigen::Vector3d along = b - a;
  along.z() = 0;
  if (along.norm() < 1e-6) along = Eigen::Vector3d::UnitX();
  along.normalize();
  // Behind and above the stride, looking along it: the walker's view.
  const Eigen::Vector3d eye = a - 4.0 * along + Eigen::Vector3d(0, 0, 2.0);
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetFocalPoint(b.x(), b.y(), b.z());
  camera->SetViewUp(0, 0, 1);
  renderer()->ResetCameraClippingRange();
  update();
}

void PathView::rebuildGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const FloorGrid g = floorGrid(lo.x(), hi.x(), lo.y(), hi.y());
  m_gridSpacing_m = g.step_m;
  const double z = lo.z() - 0.02;  // just under the lowest foot position
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto segment = [&](double ax, double ay, double bx, double by) {
    const vtkIdType a = points->InsertNextPoint(ax, ay, z);
    const vtkIdType b = points->InsertNextPoint(bx, by, z);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  };
  for (double x : g.xs) segment(x, g.y0, x, g.y1);
  for (double y : g.ys) segment(g.x0, y, g.x1, y);
  m_grid->SetPoints(points);
  m_grid->SetLines(lines);
  m_grid->Modified();
}

void PathView::viewFromTop() {
  drawThickness(m_wholeWalkThickness);
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer()->ResetCamera();
  camera->Zoom(1.6);  // ResetCamera frames the bounding sphere: the flat path fills a third of the view
  update();
}

void PathView::viewFromSide() {
  drawThickness(m_wholeWalkThickness);
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->SetPosition(0, -1, 0.3);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer()->ResetCamera();
  update();
}

}  // namespace passo
