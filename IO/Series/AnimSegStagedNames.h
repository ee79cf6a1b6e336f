/**
 * Private to the staged outputs (AnimSegStagedFolder, AnimSegStagedFile): the names of the
 * temporary siblings of a target, `.NAME.TAG-PID-STAMP-N` (hidden, beside the target, hence on
 * the same file system so that the final rename is atomic), and finding the ones that a process
 * that no longer runs left behind (a killed run).
 */
#ifndef AnimSegStagedNames_h
#define AnimSegStagedNames_h

#include <filesystem>
#include <vector>

namespace AnimSegOutput
{
/// A sibling of `target` named `.NAME.TAG-PID-STAMP-N` that does not exist yet (`tag`: "tmp" for
/// what is being written, "old" for an earlier output moved aside).
std::filesystem::path StagedSibling(const std::filesystem::path& target, const char* tag);

/// The siblings of `target` named by StagedSibling (either tag) whose process is no longer
/// running (another process's, never this one's).
std::vector<std::filesystem::path> SiblingsOfDeadRuns(const std::filesystem::path& target);
} // namespace AnimSegOutput

#endif
