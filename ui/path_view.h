#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>

#include "vtk_view.h"

namespace passo {

// The 3D foot path: a polyline coloured by speed (blue slow, red fast, with its scale in a corner),
// foot-flat positions as small spheres, and a floor grid under it (1 m squares, larger for a long walk:
// gridSpacingM()). Coordinates are the navigation frame (x, y horizontal, z up).
class PathView : public VtkView {
  Q_OBJECT

 public:
  explicit PathView(QWidget* parent = nullptr);

  void setPath(const std::vector<Eigen::Vector3d>& position_m, const std::vector<double>& speed_mps,
               const std::vector<Eigen::Vector3d>& footFlats_m);
  void clearPath();
  void viewFromTop();
  void viewFromSide();
  // The camera behind the highlighted stride (or the start), looking along the walk.
  void viewFollow();
  // Samples [first, last] of the path drawn thicker in amber (a selected stride); nullopt: none.
  // highlightPointCount() counts the points of the tube drawn for it.
  void highlight(std::optional<std::pair<std::size_t, std::size_t>> samples);
  [[nodiscard]] int pathPointCount() const;            // drawn (points closer than 5 mm merged)
  [[nodiscard]] std::size_t sourcePointCount() const;  // given to setPath
  [[nodiscard]] const std::vector<Eigen::Vector3d>& sourcePositions() const { return m_positions; }
  [[nodiscard]] int highlightPointCount() const;
  [[nodiscard]] double gridSpacingM() const { return m_gridSpacing_m; }
  [[nodiscard]] double pathRadiusM() const { return m_pathTube->GetRadius(); }  // as drawn now
  [[nodiscard]] int gridLineCount() const { return static_cast<int>(m_grid->GetNumberOfLines()); }

 private:
  void rebuildGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  // The tubes and dots at `thickness` times their true size: the whole of a long walk in view needs them
  // thicker (m_wholeWalkThickness), a few strides followed need them true.
  void drawThickness(double thickness);
  void addSpeedScale();

  vtkPolyDataMapper* m_pathMapper = nullptr;    // owned by the renderer's actor
  vtkLookupTable* m_speedColours = nullptr;     // owned by the path's mapper
  vtkScalarBarActor* m_speedScale = nullptr;    // owned by the renderer
  vtkTubeFilter* m_highlightTube = nullptr;     // owned by its mapper
  vtkTubeFilter* m_pathTube = nullptr;          // owned by the path's mapper
  vtkSphereSource* m_footFlatSphere = nullptr;  // owned by the foot-flats' glyphs
  vtkNew<vtkPolyData> m_path;
  vtkNew<vtkPolyData> m_grid;
  vtkNew<vtkPolyData> m_footFlats;
  vtkNew<vtkPolyData> m_highlight;
  std::vector<Eigen::Vector3d> m_positions;
  std::vector<std::size_t> m_kept;  // the samples drawn
  std::optional<std::pair<std::size_t, std::size_t>> m_highlighted;
  double m_gridSpacing_m = 1.0;
  double m_wholeWalkThickness = 1.0;
};

}  // namespace passo
