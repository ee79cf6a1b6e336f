/**
 * The method's settings on the command line: the options of `segment` and `view`, spelled with
 * the kernel's word tables and defaulting to its defaults (animseg/MethodSettings.h), and the
 * animseg::MethodSettings they choose.
 */
#ifndef animseg_CliMethodSettings_h
#define animseg_CliMethodSettings_h

#include "animseg/MethodSettings.h"

namespace animseg_cli
{
class CommandLine;

/// Declares --method, --feature, --clusters, --clustering, --segments, --h, --mode,
/// --no-pose-stage, --refine-iters, --vertex-tree-limit and --no-alternative-groupings.
void AddSegmentationOptions(CommandLine& commandLine);

/// The settings the options choose, checked (animseg::CheckMethodSettings); a UsageError names
/// every option out of range or contradicting another.
animseg::MethodSettings SegmentationSettings(const CommandLine& commandLine);

/// The options' names in the messages of the kernel's checks ("--segments", ...).
const animseg::MethodSettingNames& SegmentationOptionNames();
} // namespace animseg_cli

#endif
