// Shared helpers of the Python bindings (one file per layer: bind_<layer>.cpp).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "manava/core/math.h"
#include "manava/world/scene.h"

namespace manava::python {

namespace py = pybind11;

/// The entity called `name`; KeyError naming it otherwise.
EntityId entityNamed(const world::Scene& scene, const std::string& name);
/// The agent called `name`; KeyError naming it otherwise.
AgentId agentNamed(const world::Scene& scene, const std::string& name);
/// 4x4 homogeneous matrix of a pose.
Eigen::Matrix4d poseMatrix(const Pose& X);
/// An N x k float64 array from N points (rows).
template <class V>
py::array_t<double> pointsArray(const std::vector<V>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(V::RowsAtCompileTime)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < V::RowsAtCompileTime; ++k) a(static_cast<py::ssize_t>(i), k) = points[i][k];
  return out;
}

void bindWorld(py::module_& m);
void bindPerspective(py::module_& m);
void bindNavigation(py::module_& m);
void bindGuide(py::module_& m);
void bindSituation(py::module_& m);
void bindAffordance(py::module_& m);
void bindManipulation(py::module_& m);

}  // namespace manava::python
