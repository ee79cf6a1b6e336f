#include "animseg/SyntheticAnimation.h"

#include "animseg/Threads.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace animseg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Degree = Pi / 180.0;

/// splitmix64: a tiny, portable, well-mixed generator (identical on every platform).
std::uint64_t SplitMix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) from the top 53 bits.
double Uniform01(std::uint64_t& state)
{
  return static_cast<double>(SplitMix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

double Uniform(std::uint64_t& state, double lo, double hi)
{
  return lo + (hi - lo) * Uniform01(state);
}

double SmoothStep(double t)
{
  t = std::min(1.0, std::max(0.0, t));
  return t * t * (3.0 - 2.0 * t);
}

/// A chain of parts along one straight tube: intervals [B[q], B[q+1]) of the tube's axial
/// coordinate belong to part Ids[q]; the joint at B[q] (q >= 1) blends over +-HalfWidth[q].
struct AxialChain
{
  std::vector<double> B;
  std::vector<int> Ids;
  std::vector<double> HalfWidth;

  /// Part, blend partner and partner weight of a point at axial coordinate s.
  void Assign(double s, int& part, int& other, double& weight) const
  {
    const int n = static_cast<int>(this->Ids.size());
    int q = 0;
    while (q + 1 < n && s >= this->B[q + 1])
    {
      ++q;
    }
    part = this->Ids[q];
    other = -1;
    weight = 0.0;
    if (q > 0)
    {
      const double h = this->HalfWidth[q];
      const double d = s - this->B[q]; // >= 0: on the child's side
      if (h > 0.0 && d < h)
      {
        const double w = 1.0 - SmoothStep((d + h) / (2.0 * h));
        if (w > 0.0)
        {
          other = this->Ids[q - 1];
          weight = w;
        }
      }
    }
    if (q + 1 < n)
    {
      const double h = this->HalfWidth[q + 1];
      const double d = s - this->B[q + 1]; // < 0: on the parent's side
      if (h > 0.0 && d > -h)
      {
        const double w = SmoothStep((d + h) / (2.0 * h));
        if (w > 0.0)
        {
          other = this->Ids[q + 1];
          weight = w;
        }
      }
    }
  }
};

/// Accumulates the mesh and the per-vertex ground truth.
struct MeshBuilder
{
  std::vector<double> X;
  std::vector<int> F;
  std::vector<int> Part, Other;
  std::vector<double> Weight, Radius;

  int Add(double x, double y, double z, double radius)
  {
    const int id = static_cast<int>(this->Part.size());
    this->X.insert(this->X.end(), { x, y, z });
    this->Part.push_back(0);
    this->Other.push_back(-1);
    this->Weight.push_back(0.0);
    this->Radius.push_back(radius);
    return id;
  }
  void Set(int v, double x, double y, double z, double radius)
  {
    this->X[3 * v] = x;
    this->X[3 * v + 1] = y;
    this->X[3 * v + 2] = z;
    this->Radius[v] = radius;
  }
  void Label(int v, const AxialChain& chain, double s)
  {
    chain.Assign(s, this->Part[v], this->Other[v], this->Weight[v]);
  }
  void Triangle(int a, int b, int c) { this->F.insert(this->F.end(), { a, b, c }); }
  /// Quad a-b-c-d as triangles (a, b, c) and (a, c, d).
  void Quad(int a, int b, int c, int d)
  {
    this->Triangle(a, b, c);
    this->Triangle(a, c, d);
  }
};

/// One ring of a tube along x: axial coordinate, radius, and the limb radius for the noise.
struct Ring
{
  double S;
  double R;
  double LimbRadius;
};

/**
 * Rings of a tube along x from 0 to `length` with radius profile `radius(s)`, spaced like the
 * circumferential spacing 2 pi r / around, plus hemispherical caps at both ends (without the
 * poles, which are at -radius(0) and length + radius(length)).
 */
template <class RadiusFunction>
std::vector<Ring> TubeRings(double length, int around, RadiusFunction radius)
{
  std::vector<Ring> rings;
  const int capRings = std::max(1, static_cast<int>(std::lround(around / 4.0)) - 1);
  const double r0 = radius(0.0);
  for (int m = capRings; m >= 1; --m)
  {
    const double phi = m * (Pi / 2.0) / (capRings + 1);
    rings.push_back({ -r0 * std::sin(phi), r0 * std::cos(phi), r0 });
  }
  double s = 0.0;
  while (true)
  {
    rings.push_back({ s, radius(s), radius(s) });
    const double h = 2.0 * Pi * radius(s) / around;
    if (s + 1.5 * h > length)
    {
      break;
    }
    s += h;
  }
  rings.push_back({ length, radius(length), radius(length) });
  const double r1 = radius(length);
  for (int m = 1; m <= capRings; ++m)
  {
    const double phi = m * (Pi / 2.0) / (capRings + 1);
    rings.push_back({ length + r1 * std::sin(phi), r1 * std::cos(phi), r1 });
  }
  return rings;
}

/// The spine (or chain) tube: vertex (i, j) of ring i at angle 2 pi j / around.
struct Tube
{
  std::vector<Ring> Rings;
  int Around = 0;
  int Base = 0;
  int PoleFront = 0, PoleBack = 0;
  int Vertex(int i, int j) const
  {
    return this->Base + i * this->Around + ((j % this->Around) + this->Around) % this->Around;
  }
};

/// Adds the tube's vertices (rings then the two poles), labels them along `chain`.
Tube BuildTube(MeshBuilder& mesh, std::vector<Ring> rings, double length, int around,
  const AxialChain& chain)
{
  Tube tube;
  tube.Rings = std::move(rings);
  tube.Around = around;
  tube.Base = static_cast<int>(mesh.Part.size());
  for (const Ring& ring : tube.Rings)
  {
    for (int j = 0; j < around; ++j)
    {
      const double theta = 2.0 * Pi * j / around;
      const int v =
        mesh.Add(ring.S, ring.R * std::cos(theta), ring.R * std::sin(theta), ring.LimbRadius);
      mesh.Label(v, chain, ring.S);
    }
  }
  const double rBack = tube.Rings.front().LimbRadius, rFront = tube.Rings.back().LimbRadius;
  // Poles: the apexes of the hemispherical caps.
  tube.PoleBack = mesh.Add(-rBack, 0.0, 0.0, rBack);
  mesh.Label(tube.PoleBack, chain, -rBack);
  tube.PoleFront = mesh.Add(length + rFront, 0.0, 0.0, rFront);
  mesh.Label(tube.PoleFront, chain, length + rFront);
  return tube;
}

/// A rectangle of the tube's quads (rings i0..i0+k, columns j0..j0+k) left out of the tube and
/// extruded into a leg instead.
struct Patch
{
  int I0, J0, K;
  bool Contains(int i, int j, int around) const
  {
    const int dj = (((j - this->J0) % around) + around) % around;
    return i >= this->I0 && i < this->I0 + this->K && dj < this->K;
  }
};

/// Faces of the tube: quads between consecutive rings (skipping the patches) and the pole fans.
void TubeFaces(MeshBuilder& mesh, const Tube& tube, const std::vector<Patch>& patches)
{
  const int n = static_cast<int>(tube.Rings.size());
  const int m = tube.Around;
  for (int j = 0; j < m; ++j)
  {
    mesh.Triangle(tube.PoleBack, tube.Vertex(0, j + 1), tube.Vertex(0, j));
  }
  for (int i = 0; i + 1 < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      bool hole = false;
      for (const Patch& patch : patches)
      {
        hole = hole || patch.Contains(i, j, m);
      }
      if (!hole)
      {
        mesh.Quad(tube.Vertex(i, j), tube.Vertex(i, j + 1), tube.Vertex(i + 1, j + 1),
          tube.Vertex(i + 1, j));
      }
    }
  }
  for (int j = 0; j < m; ++j)
  {
    mesh.Triangle(tube.Vertex(n - 1, j), tube.Vertex(n - 1, j + 1), tube.PoleFront);
  }
}

/// Maps the square [-1, 1]^2 onto the unit disk (boundary onto the circle).
void SquareToDisk(double u, double v, double& x, double& y)
{
  x = u * std::sqrt(std::max(0.0, 1.0 - 0.5 * v * v));
  y = v * std::sqrt(std::max(0.0, 1.0 - 0.5 * u * u));
}

/**
 * Extrudes `patch` of the spine tube into a leg hanging along -z: rings of the loop around the
 * patch (4k vertices), the patch's interior vertices relocated to the domed foot cap. The leg's
 * axial coordinate s is the depth below zTop; `chain` labels the leg vertices.
 */
void BuildLeg(MeshBuilder& mesh, const Tube& spine, const Patch& patch, double legRadius,
  const std::vector<double>& ringS, const AxialChain& chain, double& centerX, double& centerY,
  double& zTop)
{
  const int k = patch.K;
  const int around = spine.Around;
  // The loop around the patch, in the direction the patch's faces run along its boundary.
  std::vector<int> loopI, loopJ;
  for (int t = 0; t < k; ++t)
  {
    loopI.push_back(patch.I0);
    loopJ.push_back(patch.J0 + t);
  }
  for (int t = 0; t < k; ++t)
  {
    loopI.push_back(patch.I0 + t);
    loopJ.push_back(patch.J0 + k);
  }
  for (int t = 0; t < k; ++t)
  {
    loopI.push_back(patch.I0 + k);
    loopJ.push_back(patch.J0 + k - t);
  }
  for (int t = 0; t < k; ++t)
  {
    loopI.push_back(patch.I0 + k - t);
    loopJ.push_back(patch.J0);
  }
  const int loopSize = 4 * k;
  const double thetaCenter = 2.0 * Pi * (patch.J0 + 0.5 * k) / around;
  const double torsoRadius = spine.Rings[patch.I0].R;
  centerX = 0.5 * (spine.Rings[patch.I0].S + spine.Rings[patch.I0 + k].S);
  centerY = torsoRadius * std::cos(thetaCenter);
  zTop = torsoRadius * std::sin(thetaCenter);

  // Disk coordinates of a patch grid point (i0 + a, j0 + b): u along x, v along y.
  auto disk = [k](int a, int b, double& x, double& y) {
    SquareToDisk(2.0 * a / k - 1.0, 2.0 * b / k - 1.0, x, y);
  };

  std::vector<int> previous(loopSize), current(loopSize);
  for (int t = 0; t < loopSize; ++t)
  {
    previous[t] = spine.Vertex(loopI[t], loopJ[t]);
  }
  for (double s : ringS)
  {
    for (int t = 0; t < loopSize; ++t)
    {
      double x, y;
      disk(loopI[t] - patch.I0, loopJ[t] - patch.J0, x, y);
      current[t] =
        mesh.Add(centerX + legRadius * x, centerY + legRadius * y, zTop - s, legRadius);
      mesh.Label(current[t], chain, s);
    }
    for (int t = 0; t < loopSize; ++t)
    {
      const int u = (t + 1) % loopSize;
      const int a = previous[t], b = previous[u], bb = current[u], aa = current[t];
      mesh.Triangle(a, b, bb);
      mesh.Triangle(a, bb, aa);
    }
    previous.swap(current);
  }
  // The foot: the patch's grid, boundary on the last ring, interior vertices relocated.
  const double sEnd = ringS.back();
  const double dome = 0.25 * legRadius;
  std::vector<int> grid((k + 1) * (k + 1), -1);
  for (int t = 0; t < loopSize; ++t)
  {
    grid[(loopI[t] - patch.I0) * (k + 1) + (loopJ[t] - patch.J0)] = previous[t];
  }
  for (int a = 1; a < k; ++a)
  {
    for (int b = 1; b < k; ++b)
    {
      const int v = spine.Vertex(patch.I0 + a, patch.J0 + b);
      double x, y;
      disk(a, b, x, y);
      const double depth = dome * (1.0 - x * x - y * y);
      mesh.Set(v, centerX + legRadius * x, centerY + legRadius * y, zTop - sEnd - depth, legRadius);
      mesh.Label(v, chain, sEnd + depth);
      grid[a * (k + 1) + b] = v;
    }
  }
  for (int a = 0; a < k; ++a)
  {
    for (int b = 0; b < k; ++b)
    {
      mesh.Quad(grid[a * (k + 1) + b], grid[a * (k + 1) + b + 1], grid[(a + 1) * (k + 1) + b + 1],
        grid[(a + 1) * (k + 1) + b]);
    }
  }
}

Status ValidateParameters(const SyntheticAnimationParameters& p)
{
  std::ostringstream msg;
  const bool quadruped = p.Shape == SyntheticShape::Quadruped;
  if (!quadruped && p.Shape != SyntheticShape::Chain)
  {
    return Status::Error("synthetic animation: unknown shape");
  }
  const int minParts = quadruped ? 6 : 2;
  const int maxParts = quadruped ? 24 : 64;
  if (p.NumberOfParts < minParts || p.NumberOfParts > maxParts)
  {
    msg << "synthetic animation: NumberOfParts " << p.NumberOfParts << " is out of range ["
        << minParts << ", " << maxParts << "] for the " << (quadruped ? "quadruped" : "chain")
        << " shape";
    return Status::Error(msg.str());
  }
  if (p.NumberOfPoses < 1 || p.NumberOfPoses > 100000)
  {
    msg << "synthetic animation: NumberOfPoses " << p.NumberOfPoses
        << " is out of range [1, 100000]";
    return Status::Error(msg.str());
  }
  if (p.Resolution < 6 || p.Resolution > 1024)
  {
    msg << "synthetic animation: Resolution " << p.Resolution << " is out of range [6, 1024]";
    return Status::Error(msg.str());
  }
  if (!std::isfinite(p.NoiseAmplitude) || p.NoiseAmplitude < 0.0 || p.NoiseAmplitude > 1.0)
  {
    msg << "synthetic animation: NoiseAmplitude " << p.NoiseAmplitude
        << " is out of range [0, 1]";
    return Status::Error(msg.str());
  }
  if (!std::isfinite(p.BlendWidth) || p.BlendWidth < 0.0 || p.BlendWidth > 0.45)
  {
    msg << "synthetic animation: BlendWidth " << p.BlendWidth << " is out of range [0, 0.45]";
    return Status::Error(msg.str());
  }
  return Status::Ok();
}

/// Draws the joint curves (fixed order: part, axis, harmonic; amplitude then phase).
void DrawCurves(SyntheticSkeleton& skeleton, std::uint32_t seed, double mainRadius)
{
  const int parts = static_cast<int>(skeleton.Parent.size());
  std::uint64_t state = 0x5EEDA11D5EEDULL ^ (static_cast<std::uint64_t>(seed) << 16);
  SplitMix64(state);
  skeleton.Curves.setZero(parts, 12);
  // Primary axis: harmonics up to 30, 10, 5 degrees (at most 45 in all); secondary: half.
  const double primaryLo[3] = { 15.0, 0.0, 0.0 };
  const double primaryHi[3] = { 30.0, 10.0, 5.0 };
  for (int p = 0; p < parts; ++p)
  {
    const bool root = skeleton.Parent[p] < 0;
    for (int axis = 0; axis < 2; ++axis)
    {
      const double scale = (axis == 0 ? 1.0 : 0.5) * Degree;
      for (int h = 0; h < 3; ++h)
      {
        double amplitude = Uniform(state, primaryLo[h], primaryHi[h]) * scale;
        const double phase = Uniform(state, 0.0, 2.0 * Pi);
        if (root)
        {
          // The root only rocks gently (up to 4 degrees, first harmonic).
          amplitude = h == 0 ? amplitude * (4.0 / 30.0) : 0.0;
        }
        skeleton.Curves(p, 6 * axis + 2 * h) = amplitude;
        skeleton.Curves(p, 6 * axis + 2 * h + 1) = phase;
      }
    }
  }
  skeleton.RootBobAmplitude = Uniform(state, 0.0, 0.05) * mainRadius;
  skeleton.RootBobPhase = Uniform(state, 0.0, 2.0 * Pi);
}

double CurveAngle(const SyntheticSkeleton& skeleton, int part, int axis, double tau)
{
  double angle = 0.0;
  for (int h = 0; h < 3; ++h)
  {
    angle += skeleton.Curves(part, 6 * axis + 2 * h) *
      std::sin(2.0 * Pi * (h + 1) * tau + skeleton.Curves(part, 6 * axis + 2 * h + 1));
  }
  return angle;
}

void Finish(MeshBuilder& mesh, SyntheticAnimation& animation)
{
  const Eigen::Index nv = static_cast<Eigen::Index>(mesh.Part.size());
  const Eigen::Index nf = static_cast<Eigen::Index>(mesh.F.size() / 3);
  animation.Rest = Eigen::Map<const Points>(mesh.X.data(), nv, 3);
  animation.Faces = Eigen::Map<const Triangles>(mesh.F.data(), nf, 3);
  animation.TruePartId = Eigen::Map<const Labels>(mesh.Part.data(), nv);
  animation.BlendPartId = Eigen::Map<const Labels>(mesh.Other.data(), nv);
  animation.BlendWeight = Eigen::Map<const Eigen::VectorXd>(mesh.Weight.data(), nv);
  animation.VertexRadius = Eigen::Map<const Eigen::VectorXd>(mesh.Radius.data(), nv);
}

void BuildChain(const SyntheticAnimationParameters& p, SyntheticAnimation& animation)
{
  const int parts = p.NumberOfParts;
  const double radius = 0.5, partLength = 1.5;
  SyntheticSkeleton& sk = animation.Skeleton;
  AxialChain chain;
  for (int q = 0; q < parts; ++q)
  {
    sk.Parent.push_back(q - 1);
    sk.PartNames.push_back("link_" + std::to_string(q));
    sk.PartLengths.push_back(partLength);
    chain.B.push_back(q * partLength);
    chain.Ids.push_back(q);
    chain.HalfWidth.push_back(p.BlendWidth * partLength);
  }
  chain.B.push_back(parts * partLength);
  sk.Joints.setZero(parts, 3);
  sk.PrimaryAxes.setZero(parts, 3);
  sk.SecondaryAxes.setZero(parts, 3);
  for (int q = 0; q < parts; ++q)
  {
    sk.Joints(q, 0) = q == 0 ? 0.5 * partLength : q * partLength;
    sk.PrimaryAxes.row(q) << 0.0, 1.0, 0.0;
    sk.SecondaryAxes.row(q) << 0.0, 0.0, 1.0;
  }
  MeshBuilder mesh;
  const int around = p.Resolution;
  const Tube tube =
    BuildTube(mesh, TubeRings(parts * partLength, around, [radius](double) { return radius; }),
      parts * partLength, around, chain);
  TubeFaces(mesh, tube, {});
  Finish(mesh, animation);
  DrawCurves(sk, p.Seed, radius);
}

/// The quadruped of BuildQuadruped: a spine tube along x (the torso parts, then a head, or a
/// neck and a head) with four legs of one to three parts each, extruded from patches of the
/// torso's underside. Adds the parts to the skeleton and the mesh.
class QuadrupedBuilder
{
public:
  static constexpr double TorsoRadius = 1.0;

  QuadrupedBuilder(const SyntheticAnimationParameters& p, SyntheticSkeleton& skeleton)
    : Parameters(p)
    , Skeleton(skeleton)
    , LegSegments(p.NumberOfParts < 10 ? 1 : (p.NumberOfParts < 16 ? 2 : 3))
    , SpineParts(p.NumberOfParts - 4 * LegSegments)
    , TorsoParts(std::max(1, SpineParts - 2))
    , TorsoLength(std::max(4.0, 2.0 * TorsoParts))
    , SpineLength(TorsoLength + NeckLength + HeadLength)
    , K((p.Resolution + 3) / 4)
    , Around(8 * K)
  {
    if (this->LegSegments == 1)
    {
      this->LegLengths = { 2.4 };
    }
    else if (this->LegSegments == 2)
    {
      this->LegLengths = { 1.2, 1.2 };
    }
    else
    {
      this->LegLengths = { 0.9, 0.9, 0.6 };
    }
  }

  void Build(MeshBuilder& mesh)
  {
    const int parts = this->Parameters.NumberOfParts;
    this->Skeleton.Joints.setZero(parts, 3);
    this->Skeleton.PrimaryAxes.setZero(parts, 3);
    this->Skeleton.SecondaryAxes.setZero(parts, 3);
    const AxialChain spineChain = this->AddSpineParts();
    const Tube spine = BuildTube(mesh,
      TubeRings(this->SpineLength, this->Around, [this](double s) { return this->Radius(s); }),
      this->SpineLength, this->Around, spineChain);
    const std::vector<Patch> patches = this->UnderbellyPatches(spine);
    TubeFaces(mesh, spine, patches);
    for (int leg = 0; leg < 4; ++leg)
    {
      this->AddLeg(mesh, spine, patches[leg], leg);
    }
  }

private:
  static constexpr double NeckLength = 1.0, HeadLength = 1.2;
  static constexpr double NeckRadius = 0.45, HeadRadius = 0.6;
  static constexpr double LegRadius = 0.4 * TorsoRadius;

  /// The spine's radius at axial coordinate s: the torso's, blending into the neck's and the
  /// head's.
  double Radius(double s) const
  {
    const double toNeck = SmoothStep((s - (this->TorsoLength - 0.4)) / 0.6);
    const double toHead = SmoothStep((s - (this->TorsoLength + 0.8)) / 0.4);
    return TorsoRadius + (NeckRadius - TorsoRadius) * toNeck + (HeadRadius - NeckRadius) * toHead;
  }

  /// The spine parts along x; returns their chain along the spine tube.
  AxialChain AddSpineParts()
  {
    SyntheticSkeleton& sk = this->Skeleton;
    for (int q = 0; q < this->TorsoParts; ++q)
    {
      this->SpineLengths.push_back(this->TorsoLength / this->TorsoParts);
      sk.PartNames.push_back(this->TorsoParts == 1 ? "torso" : "torso_" + std::to_string(q));
    }
    if (this->SpineParts == 2)
    {
      this->SpineLengths.push_back(NeckLength + HeadLength);
      sk.PartNames.push_back("head");
    }
    else
    {
      this->SpineLengths.push_back(NeckLength);
      sk.PartNames.push_back("neck");
      this->SpineLengths.push_back(HeadLength);
      sk.PartNames.push_back("head");
    }
    AxialChain spineChain;
    double b = 0.0;
    for (int q = 0; q < this->SpineParts; ++q)
    {
      const double length = this->SpineLengths[q];
      sk.Parent.push_back(q - 1);
      sk.PartLengths.push_back(length);
      spineChain.B.push_back(b);
      spineChain.Ids.push_back(q);
      spineChain.HalfWidth.push_back(q == 0
          ? 0.0
          : this->Parameters.BlendWidth * std::min(this->SpineLengths[q - 1], length));
      sk.Joints(q, 0) = q == 0 ? 0.5 * this->TorsoLength : b;
      sk.PrimaryAxes.row(q) << 0.0, 1.0, 0.0;
      sk.SecondaryAxes.row(q) << 0.0, 0.0, 1.0;
      b += length;
    }
    spineChain.B.push_back(b);
    return spineChain;
  }

  /// Four patches on the underside: rows centred at s = 1 (hind) and TorsoLength - 1 (front),
  /// columns at +-45 degrees from the bottom (column 6k); left (+y) then right (-y) at each end.
  std::vector<Patch> UnderbellyPatches(const Tube& spine) const
  {
    const int k = this->K;
    const int half = (k + 1) / 2;
    const double centers[2] = { 1.0, this->TorsoLength - 1.0 };
    std::vector<Patch> patches;
    for (int end = 0; end < 2; ++end)
    {
      // The first main ring (s = 0) and the main ring nearest to the patch's start.
      int firstMain = 0;
      while (spine.Rings[firstMain].S < 0.0)
      {
        ++firstMain;
      }
      const double spacing = 2.0 * Pi * TorsoRadius / this->Around;
      const int i0 =
        firstMain + static_cast<int>(std::lround(centers[end] / spacing - 0.5 * k));
      patches.push_back({ i0, 6 * k + half, k });      // left (+y)
      patches.push_back({ i0, 5 * k - half, k });      // right (-y)
    }
    return patches;
  }

  /// Leg `leg` (hind left, hind right, front left, front right): its parts, hanging from the
  /// rear or the front torso part, and its tube extruded from `patch`.
  void AddLeg(MeshBuilder& mesh, const Tube& spine, const Patch& patch, int leg)
  {
    static const char* const legNames[4] = { "hind_left", "hind_right", "front_left",
      "front_right" };
    static const char* const segmentNames[3][3] = { { "leg", "", "" }, { "upper", "lower", "" },
      { "upper", "lower", "foot" } };
    SyntheticSkeleton& sk = this->Skeleton;
    const double blend = this->Parameters.BlendWidth;
    const int parent = leg < 2 ? 0 : this->TorsoParts - 1;
    const int firstId = this->SpineParts + leg * this->LegSegments;
    const double hipHalfWidth = blend * std::min(this->SpineLengths[parent], this->LegLengths[0]);
    const double sFirst = 0.35;              // first ring below the torso
    const double sHip = 0.42 + hipHalfWidth; // the hip's blend zone lies in the leg tube
    AxialChain chain;
    chain.B.push_back(0.0);
    chain.Ids.push_back(parent);
    chain.HalfWidth.push_back(0.0);
    double s = sHip;
    for (int q = 0; q < this->LegSegments; ++q)
    {
      const int id = firstId + q;
      sk.Parent.push_back(q == 0 ? parent : id - 1);
      sk.PartNames.push_back(
        std::string(legNames[leg]) + "_" + segmentNames[this->LegSegments - 1][q]);
      sk.PartLengths.push_back(this->LegLengths[q]);
      chain.B.push_back(s);
      chain.Ids.push_back(id);
      const double parentLength = q == 0 ? this->SpineLengths[parent] : this->LegLengths[q - 1];
      chain.HalfWidth.push_back(blend * std::min(parentLength, this->LegLengths[q]));
      s += this->LegLengths[q];
    }
    const double sEnd = s;
    chain.B.push_back(sEnd);
    // Rings of the leg, equally spaced from sFirst to sEnd about as far apart as around.
    const double spacing = 2.0 * Pi * LegRadius / (4 * this->K);
    const int intervals = std::max(2, static_cast<int>(std::lround((sEnd - sFirst) / spacing)));
    std::vector<double> ringS;
    for (int r = 0; r <= intervals; ++r)
    {
      ringS.push_back(r == intervals ? sEnd : sFirst + (sEnd - sFirst) * r / intervals);
    }
    double cx, cy, zTop;
    BuildLeg(mesh, spine, patch, LegRadius, ringS, chain, cx, cy, zTop);
    for (int q = 0; q < this->LegSegments; ++q)
    {
      const int id = firstId + q;
      sk.Joints.row(id) << cx, cy, zTop - chain.B[q + 1];
      sk.PrimaryAxes.row(id) << 0.0, 1.0, 0.0;
      sk.SecondaryAxes.row(id) << 1.0, 0.0, 0.0;
    }
  }

  const SyntheticAnimationParameters& Parameters;
  SyntheticSkeleton& Skeleton;
  const int LegSegments; ///< parts per leg
  const int SpineParts;  ///< the torso parts and the head (and neck)
  const int TorsoParts;
  const double TorsoLength;
  const double SpineLength;
  const int K;      ///< the patch size: a leg has 4K vertices around
  const int Around; ///< vertices around the spine (8K)
  std::vector<double> LegLengths;   ///< of each part of a leg
  std::vector<double> SpineLengths; ///< of each spine part
};

void BuildQuadruped(const SyntheticAnimationParameters& p, SyntheticAnimation& animation)
{
  QuadrupedBuilder quadruped(p, animation.Skeleton);
  MeshBuilder mesh;
  quadruped.Build(mesh);
  Finish(mesh, animation);
  DrawCurves(animation.Skeleton, p.Seed, QuadrupedBuilder::TorsoRadius);
}

/// 3x4 [R | t] as row p of PartTransforms.
void StoreTransform(PartTransforms& transforms, int p, const Eigen::Matrix3d& r,
  const Eigen::Vector3d& t)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      transforms(p, 4 * i + j) = r(i, j);
    }
    transforms(p, 4 * i + 3) = t(i);
  }
}
} // namespace

Status GenerateSyntheticRig(const SyntheticAnimationParameters& parameters,
  SyntheticAnimation& animation, int numberOfThreads)
{
  (void)numberOfThreads; // construction is sequential and O(#V)
  Status status = ValidateParameters(parameters);
  if (!status)
  {
    return status;
  }
  animation = SyntheticAnimation();
  animation.Parameters = parameters;
  if (parameters.Shape == SyntheticShape::Chain)
  {
    BuildChain(parameters, animation);
  }
  else
  {
    BuildQuadruped(parameters, animation);
  }
  animation.Times.resize(parameters.NumberOfPoses);
  for (int f = 0; f < parameters.NumberOfPoses; ++f)
  {
    animation.Times[f] = static_cast<double>(f);
  }
  return Status::Ok();
}

Status SyntheticResolutionForVertexCount(const SyntheticAnimationParameters& parameters,
  std::int64_t targetVertices, int& resolution)
{
  const bool quadruped = parameters.Shape == SyntheticShape::Quadruped;
  const int step = quadruped ? 4 : 1, lowest = quadruped ? 8 : 6, highest = 1024;
  SyntheticAnimationParameters p = parameters;
  p.Resolution = lowest;
  Status status = ValidateParameters(p);
  if (!status)
  {
    return status;
  }
  auto vertexCount = [&p](int r) {
    p.Resolution = r;
    SyntheticAnimation rig;
    GenerateSyntheticRig(p, rig); // valid: only the resolution differs from the checked p
    return static_cast<std::int64_t>(rig.Rest.rows());
  };
  std::ostringstream what;
  what << (quadruped ? "quadruped" : "chain") << " with " << p.NumberOfParts << " parts";
  const std::int64_t smallest = vertexCount(lowest);
  if (targetVertices < smallest)
  {
    std::ostringstream msg;
    msg << "synthetic animation: " << targetVertices << " vertices is below the smallest "
        << what.str() << " (" << smallest << " vertices, Resolution " << lowest << ")";
    return Status::Error(msg.str());
  }
  // #V is about c Resolution^2: estimate c at a small probe, then walk to the nearest count.
  const int probe = 64;
  const double perSquare = static_cast<double>(vertexCount(probe)) / (probe * probe);
  const double estimate = std::sqrt(static_cast<double>(targetVertices) / perSquare);
  if (estimate > highest + step)
  {
    std::ostringstream msg;
    msg << "synthetic animation: " << targetVertices << " vertices is beyond the largest "
        << what.str() << " (about " << std::llround(perSquare * highest * highest)
        << " vertices, Resolution " << highest << ")";
    return Status::Error(msg.str());
  }
  int r = lowest + step * static_cast<int>(std::lround((estimate - lowest) / step));
  r = std::min(highest, std::max(lowest, r));
  std::int64_t count = vertexCount(r);
  const int direction = count < targetVertices ? step : -step;
  while (count != targetVertices)
  {
    const int next = r + direction;
    if (next < lowest || next > highest)
    {
      break;
    }
    const std::int64_t nextCount = vertexCount(next);
    const bool crossed = direction > 0 ? nextCount >= targetVertices : nextCount <= targetVertices;
    if (crossed)
    {
      const std::int64_t nextGap = std::llabs(nextCount - targetVertices);
      const std::int64_t gap = std::llabs(count - targetVertices);
      if (nextGap < gap || (nextGap == gap && nextCount < count))
      {
        r = next;
      }
      break;
    }
    r = next;
    count = nextCount;
  }
  resolution = r;
  return Status::Ok();
}

Status ComputeSyntheticPartTransforms(const SyntheticAnimation& rig, int frame,
  PartTransforms& transforms)
{
  const SyntheticSkeleton& sk = rig.Skeleton;
  const int parts = static_cast<int>(sk.Parent.size());
  if (parts == 0 || sk.Curves.rows() != parts || sk.Joints.rows() != parts)
  {
    return Status::Error("synthetic animation: the rig is empty (call GenerateSyntheticRig first)");
  }
  if (frame < 0 || frame >= rig.Parameters.NumberOfPoses)
  {
    std::ostringstream msg;
    msg << "synthetic animation: frame " << frame << " is out of range [0, "
        << rig.Parameters.NumberOfPoses - 1 << "]";
    return Status::Error(msg.str());
  }
  const double tau = static_cast<double>(frame) / rig.Parameters.NumberOfPoses;
  transforms.resize(parts, 12);
  std::vector<Eigen::Matrix3d> rotations(parts);
  std::vector<Eigen::Vector3d> translations(parts);
  for (int p = 0; p < parts; ++p)
  {
    const Eigen::Vector3d axis1 = sk.PrimaryAxes.row(p).transpose();
    const Eigen::Vector3d axis2 = sk.SecondaryAxes.row(p).transpose();
    const Eigen::Matrix3d local =
      (Eigen::AngleAxisd(CurveAngle(sk, p, 0, tau), axis1) *
        Eigen::AngleAxisd(CurveAngle(sk, p, 1, tau), axis2))
        .toRotationMatrix();
    const Eigen::Vector3d joint = sk.Joints.row(p).transpose();
    // Local motion: x -> joint + local (x - joint).
    const Eigen::Vector3d localT = joint - local * joint;
    const int parent = sk.Parent[p];
    if (parent < 0)
    {
      rotations[p] = local;
      translations[p] = localT;
      translations[p].z() +=
        sk.RootBobAmplitude * std::sin(4.0 * Pi * tau + sk.RootBobPhase);
    }
    else
    {
      rotations[p] = rotations[parent] * local;
      translations[p] = rotations[parent] * localT + translations[parent];
    }
    StoreTransform(transforms, p, rotations[p], translations[p]);
  }
  return Status::Ok();
}

Status GenerateSyntheticFrame(const SyntheticAnimation& rig, int frame, Points& pose,
  int numberOfThreads)
{
  PartTransforms transforms;
  Status status = ComputeSyntheticPartTransforms(rig, frame, transforms);
  if (!status)
  {
    return status;
  }
  const Eigen::Index nv = rig.Rest.rows();
  if (rig.TruePartId.size() != nv || rig.BlendPartId.size() != nv ||
    rig.BlendWeight.size() != nv || rig.VertexRadius.size() != nv)
  {
    return Status::Error("synthetic animation: the rig's per-vertex arrays are inconsistent");
  }
  pose.resize(nv, 3);
  const int threads = ResolveThreadCount(numberOfThreads);
  const double noise = rig.Parameters.NoiseAmplitude;
  const std::uint64_t noiseKey = (static_cast<std::uint64_t>(rig.Parameters.Seed) << 32) ^
    (static_cast<std::uint64_t>(frame) * 0xD1B54A32D192ED03ULL);
  const double* T = transforms.data();
  const double* rest = rig.Rest.data();
  double* out = pose.data();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Eigen::Index v = 0; v < nv; ++v)
  {
    const double x = rest[3 * v], y = rest[3 * v + 1], z = rest[3 * v + 2];
    const double* a = T + 12 * rig.TruePartId[v];
    double px = a[0] * x + a[1] * y + a[2] * z + a[3];
    double py = a[4] * x + a[5] * y + a[6] * z + a[7];
    double pz = a[8] * x + a[9] * y + a[10] * z + a[11];
    const double w = rig.BlendWeight[v];
    if (w > 0.0)
    {
      const double* c = T + 12 * rig.BlendPartId[v];
      const double qx = c[0] * x + c[1] * y + c[2] * z + c[3];
      const double qy = c[4] * x + c[5] * y + c[6] * z + c[7];
      const double qz = c[8] * x + c[9] * y + c[10] * z + c[11];
      px = (1.0 - w) * px + w * qx;
      py = (1.0 - w) * py + w * qy;
      pz = (1.0 - w) * pz + w * qz;
    }
    if (noise > 0.0)
    {
      std::uint64_t state = noiseKey ^ (static_cast<std::uint64_t>(v) * 0x9E3779B97F4A7C15ULL);
      SplitMix64(state);
      const double scale = noise * rig.VertexRadius[v];
      px += scale * (2.0 * Uniform01(state) - 1.0);
      py += scale * (2.0 * Uniform01(state) - 1.0);
      pz += scale * (2.0 * Uniform01(state) - 1.0);
    }
    out[3 * v] = px;
    out[3 * v + 1] = py;
    out[3 * v + 2] = pz;
  }
  return Status::Ok();
}

Status GenerateSyntheticAnimation(const SyntheticAnimationParameters& parameters,
  SyntheticAnimation& animation, int numberOfThreads)
{
  Status status = GenerateSyntheticRig(parameters, animation, numberOfThreads);
  if (!status)
  {
    return status;
  }
  const double bytes = 24.0 * static_cast<double>(animation.Rest.rows()) * parameters.NumberOfPoses;
  if (bytes > 8.0e9)
  {
    std::ostringstream msg;
    msg << "synthetic animation: " << parameters.NumberOfPoses << " poses of "
        << animation.Rest.rows() << " vertices would need " << bytes / 1.0e9
        << " GB; generate the frames one by one with GenerateSyntheticFrame";
    return Status::Error(msg.str());
  }
  animation.Poses.resize(parameters.NumberOfPoses);
  for (int f = 0; f < parameters.NumberOfPoses; ++f)
  {
    status = GenerateSyntheticFrame(animation, f, animation.Poses[f], numberOfThreads);
    if (!status)
    {
      return status;
    }
  }
  return Status::Ok();
}
} // namespace animseg
