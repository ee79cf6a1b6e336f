#include "CliMethodSettings.h"

#include "CommandLine.h"

#include <cmath>
#include <sstream>

namespace animseg_cli
{
namespace
{
template <typename Number>
std::string Text(Number value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// The word option `name` parsed with `words`.
template <typename Enum>
Enum ParseWord(const CommandLine& commandLine, const std::string& name,
  const animseg::SettingWords<Enum>& words)
{
  Enum value{};
  const animseg::Status status = words.Parse("--" + name, commandLine.Get(name), value);
  if (!status)
  {
    throw UsageError(status.Message());
  }
  return value;
}

/// The options of the per-pose stages and of the count.
void AddStageOptions(CommandLine& commandLine, const animseg::MethodSettings& defaults)
{
  commandLine.AddOption("clusters", "K",
    "clusters per pose (0: " +
      std::to_string(animseg::DefaultNumberOfClusters(animseg::SegmentationMethod::Default)) +
      " for the default method, " +
      std::to_string(animseg::DefaultNumberOfClusters(animseg::SegmentationMethod::Faithful)) +
      " for faithful)",
    std::to_string(defaults.NumberOfClusters));
  commandLine.AddOption("segments", "N",
    "number of segments (exact for the default method; the nearest reachable count for faithful)",
    std::to_string(animseg::MethodSettings::DefaultNumberOfSegments));
  commandLine.AddOption(
    "h", "H", "faithful method: p2p-cleaning parameter h in [0, 1] instead of --segments");
  commandLine.AddOption("mode", animseg::ModeWords().Join("|"),
    "over-segmentation mode (realtime: the same result, pose by pose; variable: one segmentation "
    "per pair of consecutive poses, faithful method only)",
    animseg::ModeWords().Word(defaults.Mode));
  commandLine.AddOption("feature", animseg::FeatureWords().Join("|"),
    "per-pose feature (auto: vector for default, angle for faithful)",
    animseg::FeatureWords().Word(defaults.Feature));
  commandLine.AddOption("clustering", animseg::ClusteringWords().Join("|"),
    "per-pose clustering method", animseg::ClusteringWords().Word(defaults.ClusteringMethod));
}

/// The options of the default method's merge stage.
void AddMergeOptions(CommandLine& commandLine, const animseg::MethodSettings& defaults)
{
  commandLine.AddOption("no-pose-stage", "",
    "default method: merge from single vertices only, without the per-pose stages (small "
    "meshes only)");
  commandLine.AddOption("refine-iters", "N",
    "default method: boundary refinement rounds (0: the merge tree's cut, unrefined)",
    std::to_string(defaults.NumberOfRefinementIterations));
  const double limit = defaults.VertexTreeMemoryLimit;
  const long thousands = std::lround(limit / animseg::VertexTreeStatisticsMiB(1000, 48));
  commandLine.AddOption("vertex-tree-limit", "MIB",
    "default method: also merge from single vertices when one such merge tree's statistics "
    "take at most MIB MiB (" +
      Text(limit) + ": meshes up to about " + std::to_string(thousands) +
      "k vertices at 48 poses; 0: never, faster)",
    Text(limit));
  commandLine.AddOption("no-alternative-groupings", "",
    "default method: do not also try the regrouped last merge and the spectral grouping of the "
    "one-stage cut, and run the multi-level cuts for every merge tree (a little faster at fine "
    "counts)");
}
} // namespace

void AddSegmentationOptions(CommandLine& commandLine)
{
  const animseg::MethodSettings defaults;
  commandLine.AddOption("method", animseg::MethodWords().Join("|"),
    "default: per-pose clusters -> over-segmentation -> motion merge -> boundary refinement (the "
    "lowest skinning error); faithful: the paper's method (angle feature, top-down clusters, "
    "p2p-cleaning with h or a count)",
    animseg::MethodWords().Word(defaults.Method));
  AddStageOptions(commandLine, defaults);
  AddMergeOptions(commandLine, defaults);
}

const animseg::MethodSettingNames& SegmentationOptionNames()
{
  static const animseg::MethodSettingNames names = [] {
    animseg::MethodSettingNames n;
    n.Method = "--method";
    n.Feature = "--feature";
    n.NumberOfClusters = "--clusters";
    n.ClusteringMethod = "--clustering";
    n.NumberOfSegments = "--segments";
    n.H = "--h";
    n.Mode = "--mode";
    n.UsePoseStage = "--no-pose-stage";
    n.NumberOfRefinementIterations = "--refine-iters";
    n.VertexTreeMemoryLimit = "--vertex-tree-limit";
    return n;
  }();
  return names;
}

animseg::MethodSettings SegmentationSettings(const CommandLine& commandLine)
{
  animseg::MethodSettings settings;
  settings.Method = ParseWord(commandLine, "method", animseg::MethodWords());
  settings.Feature = ParseWord(commandLine, "feature", animseg::FeatureWords());
  settings.ClusteringMethod = ParseWord(commandLine, "clustering", animseg::ClusteringWords());
  settings.Mode = ParseWord(commandLine, "mode", animseg::ModeWords());
  settings.NumberOfClusters = commandLine.GetInt("clusters");
  if (commandLine.Has("segments"))
  {
    settings.NumberOfSegments = commandLine.GetInt("segments");
  }
  if (commandLine.Has("h"))
  {
    settings.H = commandLine.GetDouble("h");
  }
  settings.UsePoseStage = !commandLine.Has("no-pose-stage");
  settings.NumberOfRefinementIterations = commandLine.GetInt("refine-iters");
  settings.VertexTreeMemoryLimit = commandLine.GetDouble("vertex-tree-limit");
  settings.AlternativeGroupings = !commandLine.Has("no-alternative-groupings");
  const animseg::Status status =
    animseg::CheckMethodSettings(settings, SegmentationOptionNames());
  if (!status)
  {
    throw UsageError(status.Message());
  }
  return settings;
}
} // namespace animseg_cli
