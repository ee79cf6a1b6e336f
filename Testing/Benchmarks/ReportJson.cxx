#include "ReportJson.h"

#include "JsonValue.h"
#include "QualityMethods.h"

#include <fstream>
#include <stdexcept>

namespace animseg_benchmark
{
namespace
{
Json StagesJson(const PaperStageTimes& t)
{
  Json j = Json::Object();
  j.Set("poses", t.Poses)
    .Set("clusters", t.Clusters)
    .Set("feature_ms_per_pose", t.FeatureMsPerPose)
    .Set("feature_cpu_ms_per_pose", t.FeatureCpuMsPerPose)
    .Set("clustering_ms_per_pose", t.ClusteringMsPerPose)
    .Set("clustering_cpu_ms_per_pose", t.ClusteringCpuMsPerPose)
    .Set("propagate_colors_ms_per_pose", t.PropagateColorsMsPerPose)
    .Set("variable_segmentation_ms_per_pose", t.VariableMsPerPose)
    .Set("variable_colors_ms_per_pose", t.VariableColorsMsPerPose)
    .Set("over_segmentation_ms", t.OverSegmentationMs)
    .Set("over_segments", t.OverSegments)
    .Set("segment_graph_ms", t.SegmentGraphMs)
    .Set("cleaning_ms", t.CleaningMs)
    .Set("solve_target_ms", t.SolveTargetMs)
    .Set("cleaning_target", t.CleaningTarget)
    .Set("cleaned_segments", t.CleanedSegments)
    .Set("real_time_total_ms_per_pose", t.RealTimeMsPerPose)
    .Set("off_line_total_ms", t.OfflineMs);
  return j;
}

Json DefaultRunJson(const PipelineRun& run)
{
  Json def = Json::Object();
  def.Set("seconds", run.Seconds).Set("cpu_seconds", run.CpuSeconds).Set("segments", 18);
  Json stages = Json::Object();
  for (const auto& stage : run.Stages)
  {
    stages.Set(stage.first, stage.second);
  }
  def.Set("stage_seconds", stages);
  return def;
}

Json QualityJson(const QualityRow& row)
{
  Json q = Json::Object();
  q.Set("method", row.Method)
    .Set("label", MethodLabel(row.Method))
    .Set("target", row.Target)
    .Set("reached", row.Reached)
    .Set("exact", row.Exact)
    .Set("connected", row.Disconnected == 0)
    .Set("disconnected_segments", row.Disconnected)
    .Set("erms", row.ERMS)
    .Set("erms_scale_free", row.ScaleFree)
    .Set("seconds", row.Seconds)
    .Set("note", row.Note);
  return q;
}

Json AnimationJson(const AnimationReport& r)
{
  Json a = Json::Object();
  a.Set("name", r.Name)
    .Set("vertices", r.Vertices)
    .Set("triangles", r.Triangles)
    .Set("frames", r.Frames)
    .Set("bounding_box_diagonal", r.Diagonal)
    .Set("rest_pose", r.RestSource)
    .Set("read_seconds", r.ReadSeconds)
    .Set("peak_memory_mib", r.PeakMiB);
  Json stages = Json::Array();
  for (const PaperStageTimes& t : r.Stages)
  {
    stages.Push(StagesJson(t));
  }
  a.Set("paper_table1_ms", stages);
  a.Set("default_pipeline_18", DefaultRunJson(r.Default18));
  Json quality = Json::Array();
  for (const QualityRow& row : r.Quality)
  {
    quality.Push(QualityJson(row));
  }
  a.Set("quality", quality);
  return a;
}

Json SyntheticJson(const SyntheticResult& synthetic)
{
  Json syn = Json::Object();
  syn.Set("vertices", synthetic.Vertices)
    .Set("poses", synthetic.Poses)
    .Set("parts", synthetic.Parts)
    .Set("default_adjusted_rand_index", synthetic.DefaultARI)
    .Set("default_reached", synthetic.DefaultReached)
    .Set("default_erms_scale_free", synthetic.DefaultScaleFree)
    .Set("faithful_adjusted_rand_index", synthetic.FaithfulARI)
    .Set("faithful_reached", synthetic.FaithfulReached)
    .Set("faithful_erms_scale_free", synthetic.FaithfulScaleFree);
  return syn;
}

Json ReportJson(const ReportContents& c)
{
  Json root = Json::Object();
  root.Set("threads", c.Threads);
  root.Set("load_average_at_start", c.LoadAtStart);
  root.Set("load_average_at_end", c.LoadAtEnd);
  Json counts = Json::Array();
  for (int count : c.Counts)
  {
    counts.Push(Json::Number(count));
  }
  root.Set("counts", counts);
  Json animations = Json::Array();
  for (const AnimationReport& r : c.Animations)
  {
    animations.Push(AnimationJson(r));
  }
  root.Set("animations", animations);
  if (c.Synthetic.Ran)
  {
    root.Set("synthetic", SyntheticJson(c.Synthetic));
  }
  Json plots = Json::Array();
  for (const std::string& p : c.Plots)
  {
    plots.Push(Json::String(p));
  }
  root.Set("plots", plots);
  return root;
}
} // namespace

void WriteReportJson(const ReportContents& contents, const std::string& path)
{
  std::ofstream json(path);
  ReportJson(contents).Write(json);
  json << "\n";
  json.close();
  if (!json)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
}
} // namespace animseg_benchmark
