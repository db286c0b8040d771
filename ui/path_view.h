#pragma once

#include <Eigen/Core>
#include <vector>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>

#include "vtk_view.h"

namespace passo {

// The 3D foot path: a polyline coloured by speed (blue slow, red fast), foot-flat positions as small
// spheres, and a 1 m floor grid under it. Coordinates are the navigation frame (x, y horizontal, z up).
class PathView : public VtkView {
  Q_OBJECT

 public:
  explicit PathView(QWidget* parent = nullptr);

  void setPath(const std::vector<Eigen::Vector3d>& position_m, const std::vector<double>& speed_mps,
               const std::vector<Eigen::Vector3d>& footFlats_m);
  void clearPath();
  void viewFromTop();
  void viewFromSide();
  [[nodiscard]] int pathPointCount() const;

 private:
  void rebuildGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

  vtkPolyDataMapper* m_pathMapper = nullptr;  // owned by the renderer's actor
  vtkNew<vtkPolyData> m_path;
  vtkNew<vtkPolyData> m_grid;
  vtkNew<vtkPolyData> m_footFlats;
};

}  // namespace passo
