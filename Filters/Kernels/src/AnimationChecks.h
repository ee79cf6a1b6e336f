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
