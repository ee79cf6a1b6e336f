#include "animseg/Trajectories.h"

#include "animseg/Threads.h"

#include <string>
#include <type_traits>

namespace animseg
{
namespace
{
template <typename Value, typename Input>
void StoreFrame(std::vector<Value>& storage, int frames, int frame, const Input* xyz, int n)
{
  const std::size_t stride = 3 * static_cast<std::size_t>(frames);
  Value* out = storage.data() + 3 * static_cast<std::size_t>(frame);
  for (int v = 0; v < n; ++v, out += stride, xyz += 3)
  {
    out[0] = static_cast<Value>(xyz[0]);
    out[1] = static_cast<Value>(xyz[1]);
    out[2] = static_cast<Value>(xyz[2]);
  }
}

template <typename Output, typename Value>
void CopyFrame(const std::vector<Value>& storage, int frames, int frame, Output* xyz, int n)
{
  const std::size_t stride = 3 * static_cast<std::size_t>(frames);
  const Value* in = storage.data() + 3 * static_cast<std::size_t>(frame);
  for (int v = 0; v < n; ++v, in += stride, xyz += 3)
  {
    xyz[0] = static_cast<Output>(in[0]);
    xyz[1] = static_cast<Output>(in[1]);
    xyz[2] = static_cast<Output>(in[2]);
  }
}
} // namespace

Status Trajectories::Assign(const Points& rest, const PoseList& frames, int numberOfThreads)
{
  Status status = this->Reset(rest, static_cast<int>(frames.size()), Precision::Double);
  if (!status)
  {
    return status;
  }
  const int k = static_cast<int>(frames.size());
  const int n = static_cast<int>(rest.rows());
  for (int f = 0; f < k; ++f)
  {
    status = this->CheckFrame(f, frames[static_cast<std::size_t>(f)].rows());
    if (!status)
    {
      return status;
    }
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  // Vertex-major copy, parallel over vertices (each writes its own rows).
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int v = 0; v < n; ++v)
  {
    double* out = this->Double.data() + this->Offset(v);
    for (int f = 0; f < k; ++f)
    {
      const Points& pose = frames[static_cast<std::size_t>(f)];
      out[3 * f + 0] = pose(v, 0);
      out[3 * f + 1] = pose(v, 1);
      out[3 * f + 2] = pose(v, 2);
    }
  }
  return Status::Ok();
}

Status Trajectories::Reset(const Points& rest, int numberOfFrames, Precision precision)
{
  if (numberOfFrames < 1)
  {
    return Status::Error("no frames: the trajectories need at least one frame");
  }
  if (rest.rows() < 1)
  {
    return Status::Error("the rest pose has no vertices");
  }
  this->Rest = rest;
  this->Frames = numberOfFrames;
  this->Storage = precision;
  const std::size_t size = 3 * static_cast<std::size_t>(rest.rows()) * numberOfFrames;
  std::vector<float>().swap(this->Single);
  std::vector<double>().swap(this->Double);
  if (precision == Precision::Single)
  {
    this->Single.assign(size, 0.0f);
  }
  else
  {
    this->Double.assign(size, 0.0);
  }
  return Status::Ok();
}

Status Trajectories::CheckFrame(int frame, std::int64_t numberOfVertices) const
{
  if (frame < 0 || frame >= this->Frames)
  {
    return Status::Error("frame " + std::to_string(frame) + " is outside [0, " +
      std::to_string(this->Frames) + ")");
  }
  if (numberOfVertices != this->Rest.rows())
  {
    return Status::Error("frame " + std::to_string(frame) + " has " +
      std::to_string(numberOfVertices) + " vertices but the rest pose has " +
      std::to_string(this->Rest.rows()));
  }
  return Status::Ok();
}

Status Trajectories::SetFrame(int frame, const float* xyz, std::int64_t numberOfVertices)
{
  Status status = this->CheckFrame(frame, numberOfVertices);
  if (!status)
  {
    return status;
  }
  if (this->Storage == Precision::Single)
  {
    StoreFrame(this->Single, this->Frames, frame, xyz, this->NumberOfVertices());
  }
  else
  {
    StoreFrame(this->Double, this->Frames, frame, xyz, this->NumberOfVertices());
  }
  return Status::Ok();
}

void Trajectories::PromoteToDouble()
{
  if (this->Storage == Precision::Single)
  {
    this->Double.assign(this->Single.begin(), this->Single.end());
    std::vector<float>().swap(this->Single);
    this->Storage = Precision::Double;
  }
}

Status Trajectories::SetFrame(int frame, const double* xyz, std::int64_t numberOfVertices)
{
  Status status = this->CheckFrame(frame, numberOfVertices);
  if (!status)
  {
    return status;
  }
  this->PromoteToDouble();
  StoreFrame(this->Double, this->Frames, frame, xyz, this->NumberOfVertices());
  return Status::Ok();
}

template <typename Input>
Status Trajectories::StoreFrames(
  const std::vector<const Input*>& xyz, std::int64_t numberOfVertices, int numberOfThreads)
{
  const int k = static_cast<int>(xyz.size());
  if (k != this->Frames)
  {
    return Status::Error("there are " + std::to_string(k) + " frames for trajectories of " +
      std::to_string(this->Frames));
  }
  for (int f = 0; f < k; ++f)
  {
    Status status = this->CheckFrame(f, numberOfVertices);
    if (!status)
    {
      return status;
    }
  }
  if (std::is_same_v<Input, double>)
  {
    this->PromoteToDouble();
  }
  const int n = this->NumberOfVertices();
  const int threads = ResolveThreadCount(numberOfThreads);
  auto store = [&](auto* storage) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int v = 0; v < n; ++v)
    {
      auto* out = storage + this->Offset(v);
      for (int f = 0; f < k; ++f)
      {
        const Input* in = xyz[static_cast<std::size_t>(f)] + 3 * static_cast<std::size_t>(v);
        using Value = std::remove_pointer_t<decltype(out)>;
        out[3 * f + 0] = static_cast<Value>(in[0]);
        out[3 * f + 1] = static_cast<Value>(in[1]);
        out[3 * f + 2] = static_cast<Value>(in[2]);
      }
    }
  };
  if (this->Storage == Precision::Single)
  {
    store(this->Single.data());
  }
  else
  {
    store(this->Double.data());
  }
  return Status::Ok();
}

Status Trajectories::SetFrames(
  const std::vector<const float*>& xyz, std::int64_t numberOfVertices, int numberOfThreads)
{
  return this->StoreFrames(xyz, numberOfVertices, numberOfThreads);
}

Status Trajectories::SetFrames(
  const std::vector<const double*>& xyz, std::int64_t numberOfVertices, int numberOfThreads)
{
  return this->StoreFrames(xyz, numberOfVertices, numberOfThreads);
}

Status Trajectories::GetFrame(int frame, float* xyz) const
{
  Status status = this->CheckFrame(frame, this->Rest.rows());
  if (status && this->Storage != Precision::Single)
  {
    status = Status::Error("the trajectories are stored in double precision: frame " +
      std::to_string(frame) + " cannot be copied to float32 exactly");
  }
  if (status)
  {
    CopyFrame(this->Single, this->Frames, frame, xyz, this->NumberOfVertices());
  }
  return status;
}

Status Trajectories::GetFrame(int frame, double* xyz) const
{
  Status status = this->CheckFrame(frame, this->Rest.rows());
  if (status && this->Storage == Precision::Single)
  {
    CopyFrame(this->Single, this->Frames, frame, xyz, this->NumberOfVertices());
  }
  else if (status)
  {
    CopyFrame(this->Double, this->Frames, frame, xyz, this->NumberOfVertices());
  }
  return status;
}

const double* Trajectories::Of(int v, std::vector<double>& scratch) const
{
  if (this->Storage == Precision::Double)
  {
    return this->Double.data() + this->Offset(v);
  }
  const std::size_t size = 3 * static_cast<std::size_t>(this->Frames);
  scratch.resize(size);
  const float* in = this->Single.data() + this->Offset(v);
  for (std::size_t i = 0; i < size; ++i)
  {
    scratch[i] = static_cast<double>(in[i]);
  }
  return scratch.data();
}

void Trajectories::ForEachFrame(
  const std::function<void(int frame, const Points& pose, std::vector<double>& scratch)>& visit,
  int numberOfThreads) const
{
  const int threads = ResolveThreadCount(numberOfThreads);
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> scratch;
    Points pose(this->Rest.rows(), 3);
#pragma omp for schedule(static)
    for (int f = 0; f < this->Frames; ++f)
    {
      this->GetFrame(f, pose.data());
      visit(f, pose, scratch);
    }
  }
}

Eigen::Vector3d Trajectories::Position(int v, int f) const
{
  const std::size_t at = this->Offset(v) + 3 * static_cast<std::size_t>(f);
  if (this->Storage == Precision::Double)
  {
    return Eigen::Vector3d(this->Double[at], this->Double[at + 1], this->Double[at + 2]);
  }
  return Eigen::Vector3d(this->Single[at], this->Single[at + 1], this->Single[at + 2]);
}

double Trajectories::MemoryBytes() const
{
  return static_cast<double>(this->Single.size()) * sizeof(float) +
    static_cast<double>(this->Double.size()) * sizeof(double);
}
} // namespace animseg
