// Tests of the output-safety helpers of the IO layer for single files and paths: the generator
// marks (JSON, PNG, glTF binary), AnimSegStagedFile (replace only AnimSeg's files, atomically,
// never an input) and the output/input check (AnimSegOutputSafety.h).
#include "AnimSegOutputMarks.h"
#include "AnimSegOutputSafety.h"
#include "AnimSegStagedFile.h"
#include "AnimSegTemporaryRegistry.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"

#include <gtest/gtest.h>

#include "SeriesTestUtilities.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace
{
using animseg_test::TempDir;

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

/// A 2 x 2 image written by vtkPNGWriter, with the text chunk `key` = `value` when given.
void WritePNG(const std::string& path, const char* key = nullptr, const char* value = nullptr)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  if (key)
  {
    writer->AddText(key, value);
  }
  writer->Write();
}

/// A minimal glTF binary whose JSON chunk is `json`.
void WriteGLB(const std::string& path, std::string json)
{
  json.resize((json.size() + 3) / 4 * 4, ' ');
  auto le32 = [](std::uint32_t v) {
    return std::string{ char(v & 255), char((v >> 8) & 255), char((v >> 16) & 255),
      char(v >> 24) };
  };
  WriteText(path,
    "glTF" + le32(2) + le32(static_cast<std::uint32_t>(20 + json.size())) +
      le32(static_cast<std::uint32_t>(json.size())) + "JSON" + json);
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

/// WriteFileAtomically writing `text`.
std::string WriteReport(const std::string& file, const std::string& text,
  const AnimSegOutput::InputPaths& inputs = AnimSegOutput::InputPaths())
{
  return AnimSegOutput::WriteFileAtomically(
    "report", file,
    [&text](const std::string& staged) {
      WriteText(staged, text);
      return std::string();
    },
    inputs);
}
} // namespace

TEST(OutputMarks, EachKindIsRecognisedByItsContent)
{
  TempDir dir("animseg-marks-");
  const std::string mark = AnimSegOutput::GeneratorName();
  EXPECT_EQ(mark.rfind("AnimSeg ", 0), 0u);
  WriteText(dir / "ours.json", "{\n  \"generator\": \"" + mark + "\",\n  \"x\": 1\n}\n");
  WriteText(dir / "spaced.json", "{\"a\": [1, 2], \"generator\" :\n \"AnimSeg 9.9\"}");
  WriteText(dir / "theirs.json", "{\"generator\": \"Blender\", \"note\": \"AnimSeg\"}");
  WriteText(dir / "plain.txt", "generator: AnimSeg");
  WritePNG(dir / "ours.png", AnimSegOutput::PNGGeneratorKey(), mark.c_str());
  WritePNG(dir / "theirs.png", "Software", "GIMP");
  WritePNG(dir / "bare.png");
  WriteGLB(dir / "ours.glb", "{\"asset\":{\"generator\":\"" + mark + "\",\"version\":\"2.0\"}}");
  WriteGLB(dir / "old.glb", "{\"asset\":{\"generator\":\"AnimSeg vtkAnimSegGLTFRigWriter\"}}");
  WriteGLB(dir / "theirs.glb", "{\"asset\":{\"generator\":\"Khronos glTF Blender I/O\"}}");
  for (const char* ours : { "ours.json", "spaced.json", "ours.png", "ours.glb", "old.glb" })
  {
    EXPECT_TRUE(AnimSegOutput::CarriesGeneratorMark(dir / ours)) << ours;
  }
  for (const char* theirs :
    { "theirs.json", "plain.txt", "theirs.png", "bare.png", "theirs.glb", "missing.json" })
  {
    EXPECT_FALSE(AnimSegOutput::CarriesGeneratorMark(dir / theirs)) << theirs;
  }
}

TEST(StagedFile, ReplacesOnlyAnimSegsFilesAndLeavesNoTemporary)
{
  TempDir dir("animseg-staged-file-");
  const std::string ours = "{\"generator\": \"AnimSeg 0.0\"}\n";
  EXPECT_EQ(WriteReport(dir / "new.json", ours), "");
  EXPECT_EQ(Slurp(dir / "new.json"), ours);
  EXPECT_EQ(WriteReport(dir / "new.json", ours + " "), ""); // AnimSeg's: replaced
  EXPECT_EQ(Slurp(dir / "new.json"), ours + " ");

  WriteText(dir / "notes.json", "{\"mine\": true}");
  const std::string refused = WriteReport(dir / "notes.json", ours);
  EXPECT_TRUE(Contains(refused, "cannot write report '" + dir / "notes.json" + "'") &&
    Contains(refused, "AnimSeg did not write it")) << refused;
  EXPECT_EQ(Slurp(dir / "notes.json"), "{\"mine\": true}");

  fs::create_directory(dir.Path / "folder");
  EXPECT_TRUE(Contains(WriteReport(dir / "folder", ours), "is a folder"));
  EXPECT_TRUE(Contains(WriteReport(dir / "missing/r.json", ours), "does not exist"));
  EXPECT_FALSE(fs::exists(dir.Path / "missing"));

  // A failing write leaves the earlier file and no temporary.
  const std::string failed = AnimSegOutput::WriteFileAtomically(
    "report", dir / "new.json", [](const std::string& staged) {
      WriteText(staged, "half");
      return std::string("disk full (testing)");
    });
  EXPECT_TRUE(Contains(failed, "disk full (testing)")) << failed;
  EXPECT_EQ(Slurp(dir / "new.json"), ours + " ");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir.Path))
  {
    EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
    ++entries;
  }
  EXPECT_EQ(entries, 3); // new.json, notes.json, folder
}

TEST(StagedFile, NeverAnInput)
{
  TempDir dir("animseg-staged-input-");
  fs::create_directory(dir.Path / "frames");
  WriteText(dir / "frames/0001.obj", "v 0 0 0\n");
  AnimSegOutput::InputPaths inputs;
  inputs.AddFileAndFolder(dir / "frames/0001.obj");
  const std::string ours = "{\"generator\": \"AnimSeg 0.0\"}\n";
  EXPECT_TRUE(Contains(WriteReport(dir / "frames/0001.obj", ours, inputs), "is the input file"));
  EXPECT_TRUE(
    Contains(WriteReport(dir / "frames/r.json", ours, inputs), "lies inside the input folder"));
  EXPECT_EQ(Slurp(dir / "frames/0001.obj"), "v 0 0 0\n");
  EXPECT_FALSE(fs::exists(dir.Path / "frames/r.json"));
  EXPECT_EQ(WriteReport(dir / "r.json", ours, inputs), "");
}

TEST(StagedFile, AKilledRunsMarkedTemporaryIsRemoved)
{
  TempDir dir("animseg-staged-leftover-");
  long maximum = 4194304;
  std::ifstream("/proc/sys/kernel/pid_max") >> maximum;
  const std::string dead = std::to_string(maximum + 1);
  WriteText(dir / (".r.json.tmp-" + dead + "-1-0"), "{\"generator\": \"AnimSeg 0.0\", \"x\"");
  WriteText(dir / (".r.json.tmp-" + dead + "-1-1"), "someone else's");
  EXPECT_EQ(WriteReport(dir / "r.json", "{\"generator\": \"AnimSeg 0.0\"}"), "");
  EXPECT_FALSE(fs::exists(dir.Path / (".r.json.tmp-" + dead + "-1-0")));
  EXPECT_TRUE(fs::exists(dir.Path / (".r.json.tmp-" + dead + "-1-1")));
}

TEST(StagedFile, AnInterruptionRemovesTheTemporary)
{
  TempDir dir("animseg-staged-interrupt-");
  std::string staged;
  const std::string error = AnimSegOutput::WriteFileAtomically(
    "report", dir / "r.json", [&staged](const std::string& file) {
      staged = file;
      WriteText(file, "{\"generator\": \"AnimSeg 0.0\"}");
      EXPECT_EQ(AnimSegOutput::RemoveRegisteredTemporaries(), 1); // the signal thread's call
      return std::string();
    });
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(staged.empty());
  EXPECT_FALSE(fs::exists(staged));
  EXPECT_FALSE(fs::exists(dir.Path / "r.json"));
}

TEST(OutputSafety, PathsAreComparedCanonically)
{
  TempDir dir("animseg-paths-");
  fs::create_directories(dir.Path / "data/horse");
  fs::create_directory(dir.Path / "other");
  fs::create_symlink(dir.Path / "data", dir.Path / "link");
  AnimSegOutput::InputPaths inputs;
  inputs.AddFolder(dir / "data/horse");
  using AnimSegOutput::CheckOutputAvoidsInputs;
  EXPECT_TRUE(Contains(CheckOutputAvoidsInputs(dir / "link/horse", inputs), "is the input folder"));
  EXPECT_TRUE(Contains(CheckOutputAvoidsInputs(dir / "other/../data/horse/", inputs),
    "is the input folder"));
  EXPECT_TRUE(Contains(CheckOutputAvoidsInputs(dir / "link", inputs), "contains the input"));
  EXPECT_TRUE(Contains(CheckOutputAvoidsInputs(dir / "link/horse/new/out", inputs), "inside"));
  EXPECT_EQ(CheckOutputAvoidsInputs(dir / "data/horse-out", inputs), ""); // a prefix, not inside
  EXPECT_EQ(CheckOutputAvoidsInputs(dir / "other", inputs), "");
}
