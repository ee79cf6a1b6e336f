/**
 * Opening an animation for a subcommand: the sequence reader on INPUT (a folder of frames or a
 * .pvd), with the rest-pose choice of --rest / --first-frame-rest, run once.
 */
#ifndef animseg_CliInput_h
#define animseg_CliInput_h

#include "CommandLine.h"

#include "vtkSmartPointer.h"

class vtkAnimSegSequenceReader;

namespace animseg_cli
{
/// Declares INPUT and the rest-pose options.
void AddInputArguments(CommandLine& commandLine);

/// Creates the reader for the parsed arguments and runs it ("reading" stage); throws UsageError
/// naming the file when it fails. With `stream` the reader streams its poses (StreamPoses) and
/// only the first pose and the rest pose are read here.
vtkSmartPointer<vtkAnimSegSequenceReader> OpenAnimation(
  const CommandLine& commandLine, bool stream = false);
} // namespace animseg_cli

#endif
