#ifndef animseg_SyntheticAnimation_h
#define animseg_SyntheticAnimation_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <cstdint>
#include <vector>

namespace animseg
{
/// Shape of the generated articulated character.
enum class SyntheticShape
{
  Quadruped, ///< a torso with a head/neck and legs (branching tree of limbs)
  Chain      ///< a single chain of limbs
};

/// Parameters of GenerateSyntheticAnimation (defaults make a small quadruped for the demo).
struct SyntheticAnimationParameters
{
  SyntheticShape Shape = SyntheticShape::Quadruped;
  int NumberOfParts = 10;  ///< rigid parts (limb segments); >= 2
  int NumberOfPoses = 24;  ///< frames, >= 1
  int Resolution = 16;     ///< vertices around each limb's circumference; >= 6
  double NoiseAmplitude = 0.0; ///< per-vertex, per-frame noise, relative to the limb radius
  double BlendWidth = 0.15;    ///< smooth blend near each joint, relative to the limb length
  std::uint32_t Seed = 1;      ///< seed of the joint-angle curves and of the noise
};

/// A generated animation with known parts.
struct SyntheticAnimation
{
  Points Rest;              ///< rest pose, #V by 3 (all joints straight)
  PoseList Poses;           ///< NumberOfPoses frames, each #V by 3
  Triangles Faces;          ///< #F by 3, one watertight (closed, manifold) triangle surface
  Labels TruePartId;        ///< #V, the rigid part each vertex belongs to, 0..NumberOfParts-1
  std::vector<double> Times; ///< time value of each frame
};

/// Generates a deterministic articulated animation: a branching tree (or a chain) of limbs
/// meshed as one watertight surface, bending at the joints over time. Vertices within
/// BlendWidth of a joint blend the two parts' motions smoothly; all others move rigidly with their
/// part. Same parameters (seed included) give bit-identical output.
Status GenerateSyntheticAnimation(const SyntheticAnimationParameters& parameters,
  SyntheticAnimation& animation);
} // namespace animseg

#endif
