/**
 * What every animseg subcommand shares: running a VTK pipeline stage with its error turned into
 * one clean message, progress and timing lines on stderr, and a small JSON writer.
 */
#ifndef animseg_CliSupport_h
#define animseg_CliSupport_h

#include "CommandLine.h"

#include <chrono>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;

namespace animseg_cli
{
/// Routes VTK's error and warning texts through the CLI: errors are kept so that a failed stage
/// reports one clean message; warnings are printed as "animseg: warning: ..." unless quiet.
void InstallOutputWindow(bool quiet);

/// Declares the options every subcommand takes: --threads, --quiet.
void AddCommonOptions(CommandLine& commandLine);
/// Applies them: the library-wide thread count, quiet mode, the output window.
void ApplyCommonOptions(const CommandLine& commandLine);

/// Sets whether progress lines are printed on stderr.
void SetQuiet(bool quiet);
bool IsQuiet();

/// Prints "animseg: <text>" on stderr unless quiet.
void Progress(const std::string& text);
/// Prints "animseg: warning: <text>" on stderr unless quiet.
void Warning(const std::string& text);

/// Updates `algorithm` (port `port`), printing "<stage> ..." and its time on stderr; throws
/// UsageError with the stage's own error message when it fails. @return seconds taken.
double RunStage(vtkAlgorithm* algorithm, const std::string& stage, int port = 0);

/// The first VTK error reported since the last RunStage ("" when none): the message of a call
/// outside RunStage that failed (e.g. writing an image).
std::string CollectedError();

/// Seconds since `start`.
double SecondsSince(std::chrono::steady_clock::time_point start);

/// A minimal JSON object writer (string, number and nested objects/arrays of numbers), enough for
/// the machine-readable reports of the CLI.
class JsonObject
{
public:
  void Set(const std::string& key, const std::string& value);
  void Set(const std::string& key, const char* value) { this->Set(key, std::string(value)); }
  void Set(const std::string& key, double value);
  void Set(const std::string& key, int value) { this->Set(key, static_cast<double>(value)); }
  void Set(const std::string& key, const JsonObject& value);
  void Set(const std::string& key, const std::vector<double>& values);
  void Set(const std::string& key, const std::vector<JsonObject>& values);
  std::string Text(int indent = 0) const;
  /// Writes Text() to `path` with a first member "generator": "AnimSeg <version>", atomically,
  /// replacing only a file AnimSeg wrote (AnimSegStagedFile.h); throws UsageError naming the
  /// path when it cannot.
  void Write(const std::string& path) const;

private:
  std::vector<std::pair<std::string, std::string>> Members; // key, JSON text of the value
};
} // namespace animseg_cli

#endif
