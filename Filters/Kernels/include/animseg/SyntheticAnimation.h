#ifndef animseg_SyntheticAnimation_h
#define animseg_SyntheticAnimation_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace animseg
{
/// Shape of the generated articulated character.
enum class SyntheticShape
{
  Quadruped, ///< a torso with a head/neck and legs (branching tree of limbs)
  Chain      ///< a single chain of limbs
};

/**
 * Parameters of GenerateSyntheticAnimation (defaults make a small quadruped for the demo:
 * 10 parts, 2,978 vertices, 5,952 triangles, 24 poses).
 *
 * Shapes (rest pose: every joint angle zero; x forward, z up; lengths in units of the torso
 * radius 1):
 * - Quadruped: a spine tube along +x (torso segments, neck, head; hemispherical caps at both
 *   ends) and four leg tubes hanging along -z, extruded from patches of the torso's underside.
 *   NumberOfParts P in [6, 24] is split into S spine parts and 4 legs of L segments each:
 *   P in [6, 9] gives L = 1, P in [10, 15] gives L = 2, P in [16, 24] gives L = 3, and S = P - 4L.
 *   S = 2: torso, head (the head includes the neck); S = 3: torso, neck, head; S >= 4: S - 2
 *   torso segments (rear to front), neck, head. Part ids: 0..S-1 the spine rear to front (part 0,
 *   the rearmost torso segment, is the root), then the legs hind-left, hind-right, front-left,
 *   front-right (left = +y), each from the hip down. Hind legs hang from part 0, front legs from
 *   the frontmost torso segment. Torso length max(4, 2(S-2)), neck 1, head 1.2 (2.2 with S = 2),
 *   legs 2.4 below the hip (L = 2: 1.2 + 1.2; L = 3: 0.9 + 0.9 + 0.6).
 *   Around the circumference: legs have 4 ceil(Resolution / 4) vertices, the spine twice as many.
 * - Chain: one tube of radius 0.5 along +x, P in [2, 64] parts of length 1.5, Resolution
 *   vertices around, hemispherical caps; part ids 0..P-1 from the root end.
 * Joints: each non-root part turns about its joint (on the bone axis; a leg's hip sits a little
 * below the torso so that its blend zone lies in the leg tube) by a primary angle (spine: about
 * y, pitch; legs: about y, swing) and a secondary one of half the amplitude (spine: about z;
 * legs: about x). The blend zone of a joint extends BlendWidth times the shorter of its two parts'
 * lengths on each side; a vertex there takes the part of its side of the joint (TruePartId) and
 * blends in the other part's motion with weight smoothstep, 0.5 at the joint (BlendWeight). There
 * is no collision handling: limbs may interpenetrate in some poses (the mesh stays valid).
 * Ring spacing along each tube equals the spacing around it, so #V grows as Resolution^2
 * (Quadruped: about 11.6 Resolution^2 vertices, Resolution 300 gives 1,033,202; Chain with 10
 * parts: about 5.3 Resolution^2). Every closed genus-0 mesh here has #F = 2 #V - 4.
 */
struct SyntheticAnimationParameters
{
  SyntheticShape Shape = SyntheticShape::Quadruped;
  int NumberOfParts = 10;  ///< rigid parts (limb segments); Quadruped [6, 24], Chain [2, 64]
  int NumberOfPoses = 24;  ///< frames, [1, 100000]
  int Resolution = 16;     ///< vertices around each limb's circumference; [6, 1024]
  double NoiseAmplitude = 0.0; ///< per-vertex, per-frame noise, relative to the limb radius; [0, 1]
  double BlendWidth = 0.15;    ///< smooth blend near each joint, relative to the limb length; [0, 0.45]
  std::uint32_t Seed = 1;      ///< seed of the joint-angle curves and of the noise
};

/// The skeleton of a generated animation (a tree of parts; parents have smaller ids).
struct SyntheticSkeleton
{
  std::vector<int> Parent;             ///< #P parent part, -1 for the root (part 0)
  std::vector<std::string> PartNames;  ///< #P e.g. "torso", "neck", "hind_left_upper"
  std::vector<double> PartLengths;     ///< #P rest length of each part along its bone
  /// #P by 3 rest position of each part's joint with its parent (the root: its pivot)
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Joints;
  /// #P by 3 unit rotation axes of each joint (primary: the large bend, secondary: smaller)
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> PrimaryAxes, SecondaryAxes;
  /// #P by 12 joint-angle curves: for the primary then the secondary axis, 3 harmonics
  /// (amplitude in radians, phase); angle(tau) = sum_h A_h sin(2 pi h tau + phase_h).
  Eigen::Matrix<double, Eigen::Dynamic, 12, Eigen::RowMajor> Curves;
  double RootBobAmplitude = 0.0; ///< vertical bob of the root, z += A sin(4 pi tau + phase)
  double RootBobPhase = 0.0;
};

/// #P by 12 rigid transforms, row p = [R | t] of part p in row-major order (x' = R x + t).
using PartTransforms = Eigen::Matrix<double, Eigen::Dynamic, 12, Eigen::RowMajor>;

/// A generated animation with known parts.
struct SyntheticAnimation
{
  Points Rest;              ///< rest pose, #V by 3 (all joints straight)
  PoseList Poses;           ///< NumberOfPoses frames, each #V by 3
  Triangles Faces;          ///< #F by 3, one watertight (closed, manifold) triangle surface
  Labels TruePartId;        ///< #V, the rigid part each vertex belongs to, 0..NumberOfParts-1
  std::vector<double> Times; ///< time value of each frame (frame f has time f)

  // --- Added to the fixed API: the ground truth of the motion, and what frames need. ---
  SyntheticAnimationParameters Parameters; ///< the parameters it was made with
  SyntheticSkeleton Skeleton;              ///< the part tree and joint curves
  /// #V the other part whose motion a vertex near a joint blends in, or -1 (rigid vertex)
  Labels BlendPartId;
  /// #V weight in [0, 0.5] of BlendPartId's transform (0: moves rigidly with TruePartId);
  /// pose = (1 - w) T[TruePartId] rest + w T[BlendPartId] rest (+ noise)
  Eigen::VectorXd BlendWeight;
  Eigen::VectorXd VertexRadius; ///< #V radius of the limb at each vertex (noise scale)
};

/// Generates a deterministic articulated animation: a branching tree (or a chain) of limbs
/// meshed as one watertight surface, bending at the joints over time. Vertices within
/// BlendWidth of a joint blend the two parts' motions smoothly; all others move rigidly with their
/// part. Same parameters (seed included) give bit-identical output for any thread count.
/// Joint angles are periodic in tau = frame / NumberOfPoses (up to about 45 degrees at each
/// joint, different curves per joint); the root also rocks and bobs slightly.
/// @param[in]  parameters       see SyntheticAnimationParameters (validated: one error message)
/// @param[out] animation        every field filled
/// @param[in]  numberOfThreads  0 = library default
Status GenerateSyntheticAnimation(const SyntheticAnimationParameters& parameters,
  SyntheticAnimation& animation, int numberOfThreads = 0);

/// Like GenerateSyntheticAnimation but without the frames (animation.Poses left empty): the mesh,
/// rest pose, parts, blend weights, skeleton and Times. Cost O(#V), for streaming frames.
Status GenerateSyntheticRig(const SyntheticAnimationParameters& parameters,
  SyntheticAnimation& animation, int numberOfThreads = 0);

/// Frame `frame` (0 <= frame < NumberOfPoses) of an animation made by GenerateSyntheticRig (or
/// GenerateSyntheticAnimation), bit-identical to GenerateSyntheticAnimation's Poses[frame].
/// Needs no other frame. O(#V), parallel over vertices.
/// @param[out] pose  #V by 3
Status GenerateSyntheticFrame(const SyntheticAnimation& rig, int frame, Points& pose,
  int numberOfThreads = 0);

/// The Resolution whose mesh, with the other parameters as given, has the vertex count nearest
/// to `targetVertices` (the smaller count on a tie): for the quadruped a multiple of 4 in
/// [8, 1024] (its mesh changes only there), for the chain any value in [6, 1024]. Counts are
/// exact (rigs are built near the target, O(targetVertices) time and memory); #V grows as
/// Resolution^2, so the search starts from a small probe's estimate. An error when the target is
/// below the smallest mesh's count or beyond the largest's (the largest is estimated, not built).
/// @param[out] resolution  the chosen Resolution
Status SyntheticResolutionForVertexCount(const SyntheticAnimationParameters& parameters,
  std::int64_t targetVertices, int& resolution);

/// The world transform of every part at `frame` (forward kinematics down the tree), the ground
/// truth of the rigid motion: a vertex with BlendWeight 0 is at R rest + t (+ noise).
Status ComputeSyntheticPartTransforms(const SyntheticAnimation& rig, int frame,
  PartTransforms& transforms);
} // namespace animseg

#endif
