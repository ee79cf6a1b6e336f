/**
 * @file   vtkAnimSegEigen.h
 * @brief  Conversions between VTK arrays and the kernels' Eigen types (C++ only, not wrapped).
 *
 * The filters convert each block once, call kernels, and write the results back with these.
 */
#ifndef vtkAnimSegEigen_h
#define vtkAnimSegEigen_h

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/Trajectories.h"
#include "animseg/Types.h"

namespace vtkAnimSegEigen
{
/// #V by 3 double coordinates of a vtkPoints (float and double storage read directly).
inline animseg::Points ToPoints(vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  animseg::Points result(n, 3);
  vtkDataArray* data = points->GetData();
  if (auto* f = vtkFloatArray::SafeDownCast(data))
  {
    const float* p = f->GetPointer(0);
    for (vtkIdType i = 0; i < 3 * n; ++i)
    {
      result.data()[i] = static_cast<double>(p[i]);
    }
  }
  else if (auto* d = vtkDoubleArray::SafeDownCast(data))
  {
    std::copy(d->GetPointer(0), d->GetPointer(0) + 3 * n, result.data());
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->GetPoint(i, result.data() + 3 * i);
    }
  }
  return result;
}

/// The #V by 3 points of every pose, frames[i] = ToPoints(poses[i]->GetPoints()), converted with
/// `threads` OpenMP threads (a resolved count, >= 1).
inline animseg::PoseList ToPoseList(const std::vector<vtkPolyData*>& poses, int threads)
{
  const int k = static_cast<int>(poses.size());
  animseg::PoseList frames(k);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int i = 0; i < k; ++i)
  {
    frames[i] = ToPoints(poses[i]->GetPoints());
  }
  return frames;
}

/// Stores the points of one pose as frame `frame` of `trajectories`: float32 and float64 points
/// directly, other point types converted to double.
inline animseg::Status SetTrajectoryFrame(
  animseg::Trajectories& trajectories, int frame, vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  vtkDataArray* data = points->GetData();
  if (auto* f = vtkFloatArray::SafeDownCast(data))
  {
    return trajectories.SetFrame(frame, f->GetPointer(0), n);
  }
  if (auto* d = vtkDoubleArray::SafeDownCast(data))
  {
    return trajectories.SetFrame(frame, d->GetPointer(0), n);
  }
  const animseg::Points converted = ToPoints(points);
  return trajectories.SetFrame(frame, converted.data(), n);
}

/// The precision that holds every pose's points exactly: Single when they are all float32.
inline animseg::Trajectories::Precision ExactPrecision(const std::vector<vtkPolyData*>& poses)
{
  for (vtkPolyData* pose : poses)
  {
    if (!vtkFloatArray::SafeDownCast(pose->GetPoints()->GetData()))
    {
      return animseg::Trajectories::Precision::Double;
    }
  }
  return animseg::Trajectories::Precision::Single;
}

/// The trajectories of `poses` from the rest pose `rest`, in ExactPrecision(poses): all at once
/// (in parallel) when the poses' points are all float32 or all float64, else frame by frame.
inline animseg::Status ToTrajectories(vtkPolyData* rest, const std::vector<vtkPolyData*>& poses,
  animseg::Trajectories& trajectories, int numberOfThreads = 0)
{
  animseg::Status status = trajectories.Reset(
    ToPoints(rest->GetPoints()), static_cast<int>(poses.size()), ExactPrecision(poses));
  if (!status || poses.empty())
  {
    return status;
  }
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  std::vector<const float*> singles;
  std::vector<const double*> doubles;
  for (vtkPolyData* pose : poses)
  {
    vtkDataArray* data = pose->GetPoints()->GetData();
    if (pose->GetNumberOfPoints() != n)
    {
      break; // SetTrajectoryFrame names the frame
    }
    if (auto* f = vtkFloatArray::SafeDownCast(data))
    {
      singles.push_back(f->GetPointer(0));
    }
    else if (auto* d = vtkDoubleArray::SafeDownCast(data))
    {
      doubles.push_back(d->GetPointer(0));
    }
  }
  if (singles.size() == poses.size())
  {
    return trajectories.SetFrames(singles, n, numberOfThreads);
  }
  if (doubles.size() == poses.size())
  {
    return trajectories.SetFrames(doubles, n, numberOfThreads);
  }
  for (size_t i = 0; status && i < poses.size(); ++i)
  {
    status = SetTrajectoryFrame(trajectories, static_cast<int>(i), poses[i]->GetPoints());
  }
  return status;
}

/// #F by 3 triangle indices of a polydata whose cells are all triangles (validated before).
inline animseg::Triangles ToTriangles(vtkPolyData* mesh)
{
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType n = polys->GetNumberOfCells();
  animseg::Triangles result(n, 3);
  vtkDataArray* conn = polys->GetConnectivityArray();
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    result.data()[i] = static_cast<int>(conn->GetComponent(i, 0));
  }
  return result;
}

/// A new vtkIntArray named `name` holding the labels.
inline vtkSmartPointer<vtkIntArray> ToIntArray(const animseg::Labels& labels, const char* name)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(labels.size());
  std::copy(labels.data(), labels.data() + labels.size(), array->GetPointer(0));
  return array;
}

/// A new single- or multi-component vtkDoubleArray named `name` from a #V by C matrix.
template <class Matrix>
vtkSmartPointer<vtkDoubleArray> ToDoubleArray(const Matrix& values, const char* name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  for (Eigen::Index r = 0; r < values.rows(); ++r)
  {
    for (Eigen::Index c = 0; c < values.cols(); ++c)
    {
      array->SetTypedComponent(r, static_cast<int>(c), values(r, c));
    }
  }
  return array;
}

/// The first component of an integer-valued array as labels.
inline animseg::Labels ToLabels(vtkDataArray* array)
{
  const vtkIdType n = array->GetNumberOfTuples();
  animseg::Labels labels(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    labels[i] = static_cast<int>(array->GetComponent(i, 0));
  }
  return labels;
}
} // namespace vtkAnimSegEigen

#endif
