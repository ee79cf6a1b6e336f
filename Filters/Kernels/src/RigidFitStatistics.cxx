#include "animseg/RigidFitStatistics.h"

#include "RotationTrace.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace animseg
{
namespace
{
constexpr int FrameStride = 13;
} // namespace

Status RigidFitStatistics::Begin(
  const Points& rest, const Labels& labels, int numberOfSegments, int numberOfFrames)
{
  const int n = static_cast<int>(rest.rows());
  if (labels.size() != n)
  {
    return Status::Error("the labels have " + std::to_string(labels.size()) +
      " entries but the mesh has " + std::to_string(n) + " vertices");
  }
  if (numberOfFrames < 1 || numberOfSegments < 0)
  {
    return Status::Error("rigid fit statistics need at least one frame");
  }
  this->Segments = numberOfSegments;
  this->Frames = numberOfFrames;
  this->Stride = 6 + FrameStride * numberOfFrames;
  this->Data.assign(static_cast<size_t>(numberOfSegments) * static_cast<size_t>(this->Stride), 0.0);
  const Eigen::RowVector3d restCentre = rest.colwise().mean();
  this->CentredRest = rest.rowwise() - restCentre;
  for (int v = 0; v < n; ++v)
  {
    double* d = this->Stats(labels[v]);
    const Eigen::RowVector3d r = this->CentredRest.row(v);
    d[0] += 1.0;
    d[1] += r[0];
    d[2] += r[1];
    d[3] += r[2];
    d[4] += r.squaredNorm();
  }
  return Status::Ok();
}

void RigidFitStatistics::AddFrame(int frame, const Points& pose, const Labels& labels)
{
  const int n = static_cast<int>(pose.rows());
  const Eigen::RowVector3d centre = pose.colwise().mean();
  const size_t offset = 6 + static_cast<size_t>(FrameStride) * static_cast<size_t>(frame);
  for (int v = 0; v < n; ++v)
  {
    double* e = this->Stats(labels[v]) + offset;
    const Eigen::RowVector3d a = pose.row(v) - centre;
    const Eigen::RowVector3d r = this->CentredRest.row(v);
    for (int i = 0; i < 3; ++i)
    {
      e[i] += a[i];
      for (int j = 0; j < 3; ++j)
      {
        e[3 + 3 * i + j] += a[i] * r[j];
      }
    }
    e[12] += a.squaredNorm();
  }
}

void RigidFitStatistics::Finish()
{
  for (int s = 0; s < this->Segments; ++s)
  {
    double* d = this->Stats(s);
    d[5] = 0.0;
    for (int f = 0; f < this->Frames; ++f)
    {
      d[5] += d[6 + FrameStride * f + 12];
    }
  }
}

void RigidFitStatistics::ClearRestPart()
{
  for (int s = 0; s < this->Segments; ++s)
  {
    std::fill(this->Stats(s), this->Stats(s) + 6, 0.0);
  }
}

const double* RigidFitStatistics::Stats(int s) const
{
  return this->Data.data() + static_cast<size_t>(s) * static_cast<size_t>(this->Stride);
}

double* RigidFitStatistics::Stats(int s)
{
  return this->Data.data() + static_cast<size_t>(s) * static_cast<size_t>(this->Stride);
}

void RigidFitStatistics::Merge(int into, int from)
{
  double* a = this->Stats(into);
  const double* b = this->Stats(from);
  for (int i = 0; i < this->Stride; ++i)
  {
    a[i] += b[i];
  }
}

double RigidFitStatistics::Residual(int a, int b) const
{
  const double* sa = this->Stats(a);
  const double* sb = b >= 0 ? this->Stats(b) : nullptr;
  auto get = [&](int i) { return sb ? sa[i] + sb[i] : sa[i]; };
  const double n = get(0);
  if (n <= 1.0)
  {
    return 0.0;
  }
  const Eigen::Vector3d rMean(get(1) / n, get(2) / n, get(3) / n);
  const double restTerm = std::max(0.0, get(4) - n * rMean.squaredNorm());
  double total = get(5) + this->Frames * restTerm;
  for (int f = 0; f < this->Frames; ++f)
  {
    const int o = 6 + FrameStride * f;
    const Eigen::Vector3d aMean = Eigen::Vector3d(get(o), get(o + 1), get(o + 2)) / n;
    total -= n * aMean.squaredNorm();
    Eigen::Matrix3d h;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        h(i, j) = get(o + 3 + 3 * i + j) - n * aMean[i] * rMean[j];
      }
    }
    total -= 2.0 * MaxRotationTrace(h);
  }
  return std::max(0.0, total);
}
} // namespace animseg
