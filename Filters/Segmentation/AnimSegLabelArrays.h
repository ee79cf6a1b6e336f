/**
 * Private helpers of the segmentation filters (not wrapped, not installed): reading a per-pose
 * integer label array with one clear error (the identity of an array for caches is in
 * AnimSegInputKey.h).
 */
#ifndef AnimSegLabelArrays_h
#define AnimSegLabelArrays_h

#include "AnimSegInputKey.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MeshTopology.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace AnimSegLabelArrays
{
/// The point array `name` of a pose, or nullptr with `error` set (names the pose).
inline vtkDataArray* GetLabelArray(vtkPolyData* pose, int index, const char* name, std::string& error)
{
  std::ostringstream msg;
  if (!name || !*name)
  {
    error = "no label array name is set";
    return nullptr;
  }
  vtkDataArray* array = pose->GetPointData()->GetArray(name);
  if (!array)
  {
    msg << vtkAnimSegPoseSeries::DescribePose(pose, index) << " has no point array '" << name << "'";
    error = msg.str();
    return nullptr;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    msg << vtkAnimSegPoseSeries::DescribePose(pose, index) << ": array '" << name << "' has "
        << array->GetNumberOfComponents() << " components, expected 1";
    error = msg.str();
    return nullptr;
  }
  if (array->GetNumberOfTuples() != pose->GetNumberOfPoints())
  {
    msg << vtkAnimSegPoseSeries::DescribePose(pose, index) << ": array '" << name << "' has "
        << array->GetNumberOfTuples() << " values for " << pose->GetNumberOfPoints() << " points";
    error = msg.str();
    return nullptr;
  }
  return array;
}

/// Renumbers labels whose largest value is not below their count (an array from outside the
/// pipeline, e.g. ids 0 and 20000000), so that nothing downstream is sized by a label's value.
inline void CompactSparseLabels(animseg::Labels& labels)
{
  if (labels.size() > 0 && labels.maxCoeff() >= labels.size())
  {
    animseg::CompactLabels(labels);
  }
}

/// Labels of an array, checking that every value is a non-negative integer; sparse ids are
/// compacted (CompactSparseLabels).
inline bool ToLabels(vtkDataArray* array, vtkPolyData* pose, int index, const char* name,
  animseg::Labels& labels, std::string& error)
{
  const vtkIdType n = array->GetNumberOfTuples();
  labels.resize(n);
  auto* ints = vtkIntArray::SafeDownCast(array);
  if (ints && ints->GetNumberOfComponents() == 1)
  {
    // The stages' own label arrays: read directly (GetComponent is a virtual call per value).
    const int* values = ints->GetPointer(0);
    const int* negative = std::find_if(values, values + n, [](int x) { return x < 0; });
    if (negative == values + n)
    {
      std::copy(values, values + n, labels.data());
      CompactSparseLabels(labels);
      return true;
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double x = array->GetComponent(i, 0);
    if (!(x >= 0.0) || x != std::floor(x) || x > 2147483647.0)
    {
      std::ostringstream msg;
      msg << vtkAnimSegPoseSeries::DescribePose(pose, index) << ": array '" << name
          << "' has the value " << x << " at point " << i << " (expected a non-negative integer)";
      error = msg.str();
      return false;
    }
    labels[i] = static_cast<int>(x);
  }
  CompactSparseLabels(labels);
  return true;
}

/// Identity of an array's content for caches (AnimSegInputKey.h, where the caches' keys live).
using ArrayKey = AnimSegCache::ArrayKey;
} // namespace AnimSegLabelArrays

#endif
