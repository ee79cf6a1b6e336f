/**
 * @class   AnimSegStagedFile
 * @brief   A single output file (a report, a rig, an image) written atomically beside its target
 *          and put in place only over an absent file or one that AnimSeg wrote.
 *
 * Use: CheckTarget(FILE, inputs) (nothing is created; also what a front end calls before any
 * work), Create(), write the file at GetStagedFile(), Commit(); the destructor (or Abort())
 * removes an uncommitted staged file. WriteFileAtomically() does all of it around a callback.
 *
 * - An existing FILE is replaced only when it is a regular file carrying AnimSeg's generator mark
 *   (AnimSegOutputMarks.h); anything else is refused. So what is written must carry the mark too.
 * - The staged file is a new hidden sibling `.FILE.tmp-PID-...`, registered with
 *   AnimSegTemporaryRegistry.h while it exists. Create() first removes such siblings left by a
 *   killed run (a process that no longer runs) when they carry the mark.
 * - Commit() checks FILE again and renames the staged file over it.
 * Every message is one line starting "cannot write WHAT 'FILE': ", WHAT given at construction.
 */
#ifndef AnimSegStagedFile_h
#define AnimSegStagedFile_h

#include "AnimSegIOModule.h"
#include "AnimSegOutputSafety.h"

#include <functional>
#include <string>

class ANIMSEGIO_EXPORT AnimSegStagedFile
{
public:
  /// `what` names the output in messages ("rig", "report", "image", ...).
  explicit AnimSegStagedFile(std::string what);
  ~AnimSegStagedFile();
  AnimSegStagedFile(const AnimSegStagedFile&) = delete;
  AnimSegStagedFile& operator=(const AnimSegStagedFile&) = delete;

  /// Checks the target `file`: a file name in an existing, writable folder; absent or AnimSeg's
  /// (see the class description); touching none of `inputs`. "" or the error.
  std::string CheckTarget(const std::string& file,
    const AnimSegOutput::InputPaths& inputs = AnimSegOutput::InputPaths());

  /// Picks and registers the staged file (after CheckTarget); "" or the error.
  std::string Create();

  /// Where to write now ("" before Create and after Commit or Abort).
  const std::string& GetStagedFile() const { return this->Staged; }

  /// Moves the written staged file over the target; "" or the error.
  std::string Commit();

  /// Removes the staged file, if any.
  void Abort();

private:
  std::string Fail(const std::string& reason) const;
  /// "" when the target may be replaced now (absent, or AnimSeg's), else why not.
  std::string CheckReplaceable() const;

  std::string What;
  std::string Given;
  std::string Target;
  std::string Staged;
};

namespace AnimSegOutput
{
/// Checks `file` (as AnimSegStagedFile::CheckTarget), calls `write` with the staged path
/// (returning "" or the error) and commits. "" or the one-line error (`write`'s prefixed with
/// "cannot write WHAT 'FILE': ").
ANIMSEGIO_EXPORT std::string WriteFileAtomically(const std::string& what, const std::string& file,
  const std::function<std::string(const std::string& stagedFile)>& write,
  const InputPaths& inputs = InputPaths());
} // namespace AnimSegOutput

#endif
