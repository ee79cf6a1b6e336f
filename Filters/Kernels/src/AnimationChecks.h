/**
 * Private helpers of the kernels (not installed): the per-frame checks of an animation's input,
 * shared by the kernels that take a rest pose and frames, and the status of a per-pose loop.
 */
#ifndef animseg_AnimationChecks_h
#define animseg_AnimationChecks_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <sstream>
#include <string>
#include <vector>

namespace animseg
{
/// Ok when every frame has as many vertices as `rest` (#V) and only finite coordinates; else the
/// error of the first frame that does not.
inline Status CheckFrames(const Points& rest, const PoseList& frames)
{
  for (size_t f = 0; f < frames.size(); ++f)
  {
    if (frames[f].rows() != rest.rows())
    {
      return Status::Error("frame " + std::to_string(f) + " has " +
        std::to_string(frames[f].rows()) + " vertices, the rest pose has " +
        std::to_string(rest.rows()));
    }
    if (!frames[f].allFinite())
    {
      return Status::Error("frame " + std::to_string(f) + " has NaN or infinite coordinates");
    }
  }
  return Status::Ok();
}

/// Ok when every triangle's vertex indices are in [0, numberOfVertices); else the first bad one.
inline Status CheckTriangleIndices(const Triangles& triangles, int numberOfVertices)
{
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (triangles(t, c) < 0 || triangles(t, c) >= numberOfVertices)
      {
        return Status::Error("triangle " + std::to_string(t) + " has vertex index " +
          std::to_string(triangles(t, c)) + " outside [0, " + std::to_string(numberOfVertices) +
          ")");
      }
    }
  }
  return Status::Ok();
}

/// Ok when every status of a per-pose loop is; else the first failure as "pose p: message".
inline Status FirstPoseFailure(const std::vector<Status>& statuses)
{
  for (size_t p = 0; p < statuses.size(); ++p)
  {
    if (!statuses[p])
    {
      std::ostringstream msg;
      msg << "pose " << p << ": " << statuses[p].Message();
      return Status::Error(msg.str());
    }
  }
  return Status::Ok();
}
} // namespace animseg

#endif
