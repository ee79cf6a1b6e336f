/**
 * Private helper of the kernels (not installed): the per-frame checks of an animation's input,
 * shared by the kernels that take a rest pose and frames.
 */
#ifndef animseg_AnimationChecks_h
#define animseg_AnimationChecks_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <string>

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
} // namespace animseg

#endif
