/**
 * @class   AnimSegStagedFolder
 * @brief   An output folder written atomically beside its target, with a manifest, and put in
 *          place only over an absent, empty or AnimSeg-owned folder.
 *
 * Use: CheckTarget(DIR, inputs) (nothing is created; also what a front end calls before any
 * work), Create(), Declare() every file before writing it at StagedPath(), then Commit(); the
 * destructor (or Abort()) removes an uncommitted staged folder.
 *
 * - The staged folder is a new hidden sibling `.DIR.tmp-PID-...` (same parent, same file system)
 *   whose manifest (AnimSegOutputManifest.h) is written first, so that each file is listed before
 *   it exists. It is registered with AnimSegTemporaryRegistry.h while it exists, so that an
 *   interrupted command line removes it.
 * - Create() first removes what killed runs left for the same target: siblings
 *   `.DIR.tmp-PID-...` / `.DIR.old-PID-...` of a process that no longer runs that are AnimSeg's
 *   own by their manifest (anything else there is left alone).
 * - Commit() checks DIR again (it may have changed during the write): when DIR exists and is
 *   AnimSeg's own or empty it is renamed aside (`.DIR.old-PID-...`), the staged folder renamed to
 *   DIR, and the old one removed by its manifest; otherwise nothing is touched and the write
 *   fails. A failure at any step leaves the earlier DIR in place.
 * Every message is one line starting "cannot write WHAT 'DIR': ", WHAT given at construction.
 */
#ifndef AnimSegStagedFolder_h
#define AnimSegStagedFolder_h

#include "AnimSegIOModule.h"
#include "AnimSegOutputSafety.h"

#include <mutex>
#include <string>
#include <vector>

class ANIMSEGIO_EXPORT AnimSegStagedFolder
{
public:
  /// `what` names the output in messages ("series", "report", ...).
  explicit AnimSegStagedFolder(std::string what);
  ~AnimSegStagedFolder();
  AnimSegStagedFolder(const AnimSegStagedFolder&) = delete;
  AnimSegStagedFolder& operator=(const AnimSegStagedFolder&) = delete;

  /// Checks the target folder `folder`: a usable name whose parent is an existing, writable
  /// folder; absent, empty or AnimSeg's own; touching none of `inputs`. "" or the error.
  std::string CheckTarget(const std::string& folder,
    const AnimSegOutput::InputPaths& inputs = AnimSegOutput::InputPaths());

  /// Creates the staged folder and its manifest (after CheckTarget); "" or the error.
  std::string Create();

  /// Lists `files` (paths relative to the folder) in the manifest and creates the sub-folders
  /// they need in the staged folder; call before writing them. Thread-safe. "" or the error.
  std::string Declare(const std::vector<std::string>& files);

  /// Where the file `relative` is written now (in the staged folder).
  std::string StagedPath(const std::string& relative) const;

  /// Moves the staged folder into place (see the class description); "" or the error.
  /// `warning` receives a message when the earlier folder could not be removed completely.
  std::string Commit(std::string& warning);

  /// Removes the staged folder, if any; nothing else is touched.
  void Abort();

  /// The target, absolute and normalised ("" before a successful CheckTarget).
  const std::string& GetTarget() const { return this->Target; }
  /// The staged folder ("" before Create and after Commit or Abort).
  const std::string& GetStagedFolder() const { return this->Staged; }

private:
  std::string Fail(const std::string& reason) const;

  std::string What;
  std::string Given; ///< the target as given, for messages
  std::string Target;
  std::string Staged;
  std::mutex DeclareMutex;
};

#endif
