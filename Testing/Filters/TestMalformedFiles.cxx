// Malformed input files (issue 22): every reader validates before it trusts. Each malformed file
// (truncated at many offsets, bit flips at many offsets, huge header counts, point ids out of
// range, non-finite or multi-part .pvd entries) is read as frame 2 of a folder by
// vtkAnimSegSequenceReader: the read fails with an error naming the file, or succeeds with every
// cell's point ids in range; the file is never modified. Run these under valgrind to check that no
// invalid read remains.
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include "SeriesTestUtilities.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using animseg_test::MessageCollector;
using animseg_test::TempDir;

const int kTriangles[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
  { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };

/// The octahedron of frame k: vertex v = base(v) * (1 + k/10) + k/4 (+ c/8 on axis c).
std::array<double, 3> OctahedronPoint(int k, int v)
{
  const double base[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  std::array<double, 3> p;
  for (int c = 0; c < 3; ++c)
  {
    p[c] = base[v][c] * (1.0 + 0.1 * k) + 0.25 * k + 0.125 * c;
  }
  return p;
}

/// The octahedron of frame k as a vtkPolyData with a point array "Weight" and the field data of
/// a pose; `badId`, when not 0, replaces the last corner of triangle 2.
vtkSmartPointer<vtkPolyData> Octahedron(int k, vtkIdType badId = 0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int v = 0; v < 6; ++v)
  {
    points->InsertNextPoint(OctahedronPoint(k, v).data());
  }
  vtkNew<vtkCellArray> polys;
  for (int t = 0; t < 8; ++t)
  {
    vtkIdType ids[3] = { kTriangles[t][0], kTriangles[t][1], kTriangles[t][2] };
    ids[2] = (t == 2 && badId != 0) ? badId : ids[2];
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkFloatArray> weight;
  weight->SetName("Weight");
  for (int v = 0; v < 6; ++v)
  {
    weight->InsertNextValue(static_cast<float>(10 * k + v));
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(weight);
  // Field data as a pose carries it (a string array too: legacy files write it before POINTS).
  vtkAnimSegPoseSeries::SetPoseFileName(mesh, "frame " + std::to_string(k) + ".obj");
  vtkAnimSegPoseSeries::SetPoseTime(mesh, 0.5 * k);
  return mesh;
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

/// The bytes of a file a VTK writer makes of `mesh` (`configure` sets the writer up).
template <class Writer>
std::string Written(vtkPolyData* mesh, const std::string& path, const std::function<void(Writer*)>& configure)
{
  vtkNew<Writer> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  configure(writer);
  EXPECT_EQ(writer->Write(), 1) << path;
  const std::string bytes = ReadBytes(path);
  fs::remove(path);
  return bytes;
}

/// One kind of frame file: how to make it for frame k (with `badId` as in Octahedron).
struct FileKind
{
  std::string Name;
  std::string Extension;
  std::function<std::string(const TempDir&, int, vtkIdType)> Make;
};

std::string OBJText(int k, vtkIdType badId)
{
  std::ostringstream text;
  text.precision(17);
  for (int v = 0; v < 6; ++v)
  {
    const auto p = OctahedronPoint(k, v);
    text << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (int t = 0; t < 8; ++t)
  {
    const long long last = (t == 2 && badId != 0) ? badId : kTriangles[t][2];
    text << "f " << kTriangles[t][0] + 1 << " " << kTriangles[t][1] + 1 << " "
         << (last >= 0 ? last + 1 : last) << "\n";
  }
  return text.str();
}

/// Appends `value` as `bytes` bytes in the given byte order.
template <class T>
void AppendBinary(std::string& out, T value, bool bigEndian)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (bigEndian)
  {
    std::reverse(bytes, bytes + sizeof(T));
  }
  out.append(bytes, sizeof(T));
}

/// A PLY file of frame k: ascii, or binary (little or big endian); the binary ones carry extra
/// vertex properties, an extra list and an extra element to skip.
std::string PLYText(int k, vtkIdType badId, const std::string& format)
{
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  std::string text = "ply\nformat " + format + " 1.0\ncomment made by TestMalformedFiles\n";
  text += "element vertex 6\n";
  text += ascii ? "property float x\nproperty float y\nproperty float z\n"
                : "property double x\nproperty uchar red\nproperty double y\nproperty double z\n"
                  "property list uchar short extra\n";
  text += "element face 8\nproperty list uchar int vertex_indices\n";
  text += ascii ? "" : "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
  text += "end_header\n";
  for (int v = 0; v < 6; ++v)
  {
    const auto p = OctahedronPoint(k, v);
    if (ascii)
    {
      std::ostringstream line;
      line.precision(9);
      line << p[0] << " " << p[1] << " " << p[2] << "\n";
      text += line.str();
      continue;
    }
    AppendBinary(text, p[0], big);
    AppendBinary(text, static_cast<uint8_t>(200), big);
    AppendBinary(text, p[1], big);
    AppendBinary(text, p[2], big);
    AppendBinary(text, static_cast<uint8_t>(2), big);
    AppendBinary(text, static_cast<int16_t>(-7), big);
    AppendBinary(text, static_cast<int16_t>(9), big);
  }
  for (int t = 0; t < 8; ++t)
  {
    const int last = (t == 2 && badId != 0) ? static_cast<int>(badId) : kTriangles[t][2];
    if (ascii)
    {
      text += "3 " + std::to_string(kTriangles[t][0]) + " " + std::to_string(kTriangles[t][1]) +
        " " + std::to_string(last) + "\n";
      continue;
    }
    AppendBinary(text, static_cast<uint8_t>(3), big);
    AppendBinary(text, static_cast<int32_t>(kTriangles[t][0]), big);
    AppendBinary(text, static_cast<int32_t>(kTriangles[t][1]), big);
    AppendBinary(text, static_cast<int32_t>(last), big);
  }
  if (!ascii)
  {
    AppendBinary(text, static_cast<int32_t>(0), big);
    AppendBinary(text, static_cast<int32_t>(1), big);
  }
  return text;
}

/// Every kind of frame file the reader reads, with every encoding its writers make.
std::vector<FileKind> FileKinds()
{
  std::vector<FileKind> kinds;
  kinds.push_back({ "obj", ".obj", [](const TempDir&, int k, vtkIdType bad) { return OBJText(k, bad); } });
  for (const std::string format : { "ascii", "binary_little_endian", "binary_big_endian" })
  {
    kinds.push_back({ "ply " + format, ".ply",
      [format](const TempDir&, int k, vtkIdType bad) { return PLYText(k, bad, format); } });
  }
  using XML = vtkXMLPolyDataWriter;
  // "raw" appended data is AnimSeg's own writer's (with UInt64 headers), base64 VTK's default.
  const std::pair<const char*, std::function<void(XML*)>> vtpModes[] = {
    { "appended zlib raw", [](XML* w) { w->EncodeAppendedDataOff(); w->SetHeaderTypeToUInt64(); } },
    { "appended uncompressed raw", [](XML* w) { w->EncodeAppendedDataOff(); w->SetCompressorTypeToNone(); } },
    { "appended zlib base64", [](XML* w) { w->EncodeAppendedDataOn(); } },
    { "appended uncompressed base64", [](XML* w) { w->EncodeAppendedDataOn(); w->SetCompressorTypeToNone(); } },
    { "appended lz4 raw", [](XML* w) { w->EncodeAppendedDataOff(); w->SetCompressorTypeToLZ4(); } },
    { "inline binary", [](XML* w) { w->SetDataModeToBinary(); } },
    { "ascii", [](XML* w) { w->SetDataModeToAscii(); } } };
  for (const auto& mode : vtpModes)
  {
    const auto configure = mode.second;
    kinds.push_back({ std::string("vtp ") + mode.first, ".vtp",
      [configure](const TempDir& dir, int k, vtkIdType bad) {
        return Written<XML>(Octahedron(k, bad), dir / "made.vtp", configure);
      } });
  }
  using Legacy = vtkPolyDataWriter;
  const std::pair<const char*, std::function<void(Legacy*)>> legacyModes[] = {
    { "binary 5.1", [](Legacy* w) { w->SetFileTypeToBinary(); } },
    { "binary 4.2", [](Legacy* w) { w->SetFileTypeToBinary(); w->SetFileVersion(42); } },
    { "ascii 5.1", [](Legacy* w) { w->SetFileTypeToASCII(); } },
    { "ascii 4.2", [](Legacy* w) { w->SetFileTypeToASCII(); w->SetFileVersion(42); } } };
  for (const auto& mode : legacyModes)
  {
    const auto configure = mode.second;
    kinds.push_back({ std::string("vtk ") + mode.first, ".vtk",
      [configure](const TempDir& dir, int k, vtkIdType bad) {
        return Written<Legacy>(Octahedron(k, bad), dir / "made.vtk", configure);
      } });
  }
  for (const bool binary : { true, false })
  {
    kinds.push_back({ binary ? "stl binary" : "stl ascii", ".stl",
      [binary](const TempDir& dir, int k, vtkIdType) {
        return Written<vtkSTLWriter>(Octahedron(k), dir / "made.stl",
          [binary](vtkSTLWriter* w) { binary ? w->SetFileTypeToBinary() : w->SetFileTypeToASCII(); });
      } });
  }
  return kinds;
}

FileKind Kind(const std::string& name)
{
  for (const FileKind& kind : FileKinds())
  {
    if (kind.Name == name)
    {
      return kind;
    }
  }
  ADD_FAILURE() << "no file kind " << name;
  return FileKind();
}

/// True when every cell of `mesh` is well formed with its point ids in range.
bool CellIdsInRange(vtkPolyData* mesh)
{
  const vtkIdType points = mesh->GetNumberOfPoints();
  for (vtkCellArray* cells : { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->DeepCopy(cells->GetOffsetsArray());
    connectivity->DeepCopy(cells->GetConnectivityArray());
    const vtkIdType size = connectivity->GetNumberOfValues();
    for (vtkIdType c = 0; c + 1 < offsets->GetNumberOfValues(); ++c)
    {
      if (offsets->GetValue(c) < 0 || offsets->GetValue(c) > offsets->GetValue(c + 1) ||
        offsets->GetValue(c + 1) > size)
      {
        return false;
      }
    }
    for (vtkIdType i = 0; i < size; ++i)
    {
      if (connectivity->GetValue(i) < 0 || connectivity->GetValue(i) >= points)
      {
        return false;
      }
    }
  }
  return true;
}

/// What reading a folder gave.
struct Outcome
{
  bool Succeeded = false;
  std::string Errors;
};

Outcome ReadFolder(const std::string& folder)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(folder.c_str());
  reader->SetNumberOfThreads(1);
  vtkNew<MessageCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  Outcome outcome;
  outcome.Succeeded = reader->GetExecutive()->Update() && errors->Text.empty();
  outcome.Errors = errors->Text;
  if (outcome.Succeeded)
  {
    vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
    for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
    {
      EXPECT_TRUE(CellIdsInRange(pose)) << folder;
    }
    EXPECT_TRUE(CellIdsInRange(reader->GetRestPoseOutput())) << folder;
    // Whatever was read can be validated (the verdict does not matter here).
    vtkAnimSegPoseSeries::Validate(series, reader->GetRestPoseOutput());
  }
  return outcome;
}

/// Reads `bytes` as frame 2 (after a good frame 1) of `kind`: the read fails with an error
/// naming the file, or succeeds with every cell's point ids in range; the file is unchanged.
/// Returns whether it succeeded.
bool ReadMalformed(const TempDir& dir, const FileKind& kind, const std::string& bytes,
  const std::string& what, const std::string& good)
{
  const std::string folder = dir / "frames";
  const std::string file = (fs::path(folder) / ("2" + kind.Extension)).string();
  WriteBytes((fs::path(folder) / ("1" + kind.Extension)).string(), good);
  WriteBytes(file, bytes);
  const Outcome outcome = ReadFolder(folder);
  if (!outcome.Succeeded)
  {
    EXPECT_NE(outcome.Errors.find(file), std::string::npos)
      << kind.Name << ", " << what << ": " << outcome.Errors;
  }
  EXPECT_TRUE(ReadBytes(file) == bytes) << kind.Name << ", " << what << ": the file changed";
  return outcome.Succeeded;
}

/// The offsets to cut or corrupt a file of `size` bytes at: every one of the first 160 (the
/// headers), then about 160 more spread over the rest.
std::vector<size_t> Offsets(size_t size)
{
  std::vector<size_t> offsets;
  const size_t head = std::min<size_t>(size, 160);
  for (size_t i = 0; i < head; ++i)
  {
    offsets.push_back(i);
  }
  const size_t step = std::max<size_t>(1, (size - head) / 160);
  for (size_t i = head; i < size; i += step)
  {
    offsets.push_back(i);
  }
  return offsets;
}

/// Where the data a reader cannot do without ends in a good file of `kind` (`bytes`): a file cut
/// before it must be rejected. 0 where a cut file may still be a valid (smaller) mesh: OBJ and
/// ascii STL have no counts to compare with, and an ascii number cut short is another number.
size_t EssentialEnd(const FileKind& kind, const std::string& bytes)
{
  if (kind.Name == "obj" || kind.Name == "stl ascii")
  {
    return 0;
  }
  if (kind.Extension == ".vtp")
  {
    const size_t appended = bytes.rfind("</AppendedData>");
    return appended != std::string::npos ? appended - 6 : bytes.rfind("</Piece>");
  }
  if (kind.Extension == ".vtk")
  {
    // The geometry: up to the newline before the point data (which VTK's reader checks), in
    // ascii files up to the last value before it.
    size_t end = bytes.find("POINT_DATA") - 1;
    while (kind.Name.find("ascii") != std::string::npos && std::isspace(static_cast<unsigned char>(bytes[end - 1])))
    {
      --end;
    }
    return end;
  }
  if (kind.Name == "ply ascii")
  {
    return bytes.rfind('\n', bytes.size() - 2); // the start of the last face line
  }
  return bytes.size();
}

void TruncateEverywhere(const std::string& kindName)
{
  TempDir dir("animseg-malformed-");
  const FileKind kind = Kind(kindName);
  const std::string good = kind.Make(dir, 1, 0);
  const std::string bytes = kind.Make(dir, 2, 0);
  const size_t essential = EssentialEnd(kind, bytes);
  ASSERT_TRUE(ReadMalformed(dir, kind, bytes, "the whole file", good)) << kind.Name;
  for (const size_t n : Offsets(bytes.size()))
  {
    const bool read = ReadMalformed(dir, kind, bytes.substr(0, n), "cut at " + std::to_string(n), good);
    EXPECT_TRUE(!read || n >= essential) << kind.Name << ": cut at " << n << " of " << bytes.size()
                                         << " bytes was read as a valid file";
  }
}

void FlipBitsEverywhere(const std::string& kindName)
{
  TempDir dir("animseg-malformed-");
  const FileKind kind = Kind(kindName);
  const std::string good = kind.Make(dir, 1, 0);
  const std::string bytes = kind.Make(dir, 2, 0);
  for (const size_t offset : Offsets(bytes.size()))
  {
    for (const int bit : { static_cast<int>(offset % 7), 7 })
    {
      std::string flipped = bytes;
      flipped[offset] = static_cast<char>(flipped[offset] ^ (1 << bit));
      ReadMalformed(dir, kind, flipped,
        "bit " + std::to_string(bit) + " of byte " + std::to_string(offset) + " flipped", good);
    }
  }
}

/// Reads a two-frame folder whose frame 2 is `bytes`: the read must fail, naming frame 2 and
/// saying `expected`.
void ExpectRejected(const FileKind& kind, const std::string& bytes, const std::string& expected)
{
  TempDir dir("animseg-malformed-");
  const std::string folder = dir / "frames";
  const std::string file = (fs::path(folder) / ("2" + kind.Extension)).string();
  WriteBytes((fs::path(folder) / ("1" + kind.Extension)).string(), kind.Make(dir, 1, 0));
  WriteBytes(file, bytes);
  const auto start = std::chrono::steady_clock::now();
  const Outcome outcome = ReadFolder(folder);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(outcome.Succeeded) << kind.Name << ": " << expected;
  EXPECT_NE(outcome.Errors.find(file), std::string::npos) << kind.Name << ": " << outcome.Errors;
  EXPECT_NE(outcome.Errors.find(expected), std::string::npos) << kind.Name << ": " << outcome.Errors;
  EXPECT_LT(seconds, 20.0) << kind.Name << ": a malformed file must fail fast";
  EXPECT_TRUE(ReadBytes(file) == bytes) << kind.Name << ": the file changed";
}

/// `text` with its first `from` replaced by `to` (which must be there).
std::string Replaced(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}
} // namespace

//------------------------------------------------------------------------------
TEST(MalformedFiles, GoodFilesOfEveryKindAreRead)
{
  TempDir dir("animseg-malformed-");
  for (const FileKind& kind : FileKinds())
  {
    const std::string folder = dir / kind.Name;
    WriteBytes((fs::path(folder) / ("1" + kind.Extension)).string(), kind.Make(dir, 1, 0));
    WriteBytes((fs::path(folder) / ("2" + kind.Extension)).string(), kind.Make(dir, 2, 0));
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(folder.c_str());
    vtkNew<MessageCollector> errors;
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    ASSERT_TRUE(reader->GetExecutive()->Update()) << kind.Name << ": " << errors->Text;
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 1);
    ASSERT_NE(pose, nullptr);
    EXPECT_EQ(pose->GetNumberOfPolys(), 8) << kind.Name;
    EXPECT_EQ(pose->GetNumberOfPoints(), 6) << kind.Name;
    EXPECT_EQ(vtkAnimSegPoseSeries::Validate(reader->GetSeriesOutput(), reader->GetRestPoseOutput()), "")
      << kind.Name;
  }
}

TEST(MalformedFiles, OutOfRangeAndNegativePointIdsInEveryFormat)
{
  TempDir dir("animseg-malformed-");
  for (const FileKind& kind : FileKinds())
  {
    if (kind.Extension == ".stl")
    {
      continue; // STL has no point ids
    }
    for (const vtkIdType bad : { vtkIdType(6), vtkIdType(-1), vtkIdType(100000) })
    {
      SCOPED_TRACE(kind.Name + ", id " + std::to_string(bad));
      // OBJ counts from 1 and its negative ids are relative: -9 is before the first vertex.
      const vtkIdType id = kind.Extension == ".obj" && bad == -1 ? -9 : bad;
      const std::string expected = kind.Extension == ".obj"
        ? (id < 0 ? "before the first vertex" : "is beyond the 6 vertices")
        : "refers to ";
      ExpectRejected(kind, kind.Make(dir, 2, id), expected);
    }
  }
}

TEST(MalformedFiles, PVDEntryWithOutOfRangeIds)
{
  TempDir dir("animseg-malformed-");
  const FileKind kind = Kind("vtp appended zlib raw");
  WriteBytes(dir / "data/a.vtp", kind.Make(dir, 1, 0));
  WriteBytes(dir / "data/b.vtp", kind.Make(dir, 2, 100000));
  WriteBytes(dir / "anim.pvd",
    "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" file=\"data/a.vtp\"/>"
    "<DataSet timestep=\"1\" file=\"data/b.vtp\"/></Collection></VTKFile>");
  const Outcome outcome = ReadFolder(dir / "anim.pvd");
  EXPECT_FALSE(outcome.Succeeded);
  EXPECT_NE(outcome.Errors.find("b.vtp"), std::string::npos) << outcome.Errors;
  EXPECT_NE(outcome.Errors.find("refers to point 100000"), std::string::npos) << outcome.Errors;
}

TEST(MalformedFiles, HugeHeaderCountsFailFast)
{
  TempDir dir("animseg-malformed-");
  const FileKind plyAscii = Kind("ply ascii");
  ExpectRejected(plyAscii,
    Replaced(plyAscii.Make(dir, 2, 0), "element vertex 6", "element vertex 2000000000"),
    "declares 2000000000 'vertex' elements");
  ExpectRejected(plyAscii,
    Replaced(plyAscii.Make(dir, 2, 0), "element face 8", "element face 4000000000"),
    "declares 4000000000 'face' elements");
  const FileKind plyBinary = Kind("ply binary_little_endian");
  ExpectRejected(plyBinary,
    Replaced(plyBinary.Make(dir, 2, 0), "element vertex 6", "element vertex 2000000000"),
    "declares 2000000000 'vertex' elements");
  for (const std::string mode :
    { "ascii", "appended zlib raw", "appended uncompressed raw", "appended zlib base64", "inline binary" })
  {
    const FileKind vtp = Kind("vtp " + mode);
    const std::string bytes = vtp.Make(dir, 2, 0);
    ExpectRejected(vtp, Replaced(bytes, "NumberOfPoints=\"6\"", "NumberOfPoints=\"99999999999\""),
      "NumberOfPoints=\"99999999999\"");
    ExpectRejected(vtp, Replaced(bytes, "NumberOfPolys=\"8\"", "NumberOfPolys=\"99999999999\""),
      "NumberOfPolys=\"99999999999\"");
    ExpectRejected(vtp,
      Replaced(bytes, "Name=\"Weight\"", "Name=\"Weight\" NumberOfComponents=\"2000000000\""),
      "NumberOfComponents=\"2000000000\"");
  }
  for (const std::string mode : { "ascii 5.1", "binary 5.1", "ascii 4.2", "binary 4.2" })
  {
    const FileKind legacy = Kind("vtk " + mode);
    const std::string bytes = legacy.Make(dir, 2, 0);
    ExpectRejected(legacy, Replaced(bytes, "POINTS 6 ", "POINTS 2000000000 "), "truncated");
    const std::string polygons = mode.back() == '1' ? "POLYGONS 9 24" : "POLYGONS 8 32";
    ExpectRejected(legacy, Replaced(bytes, polygons, "POLYGONS 2000000000 32"), "POLYGONS");
  }
  const FileKind stl = Kind("stl binary");
  std::string bytes = stl.Make(dir, 2, 0);
  bytes.replace(80, 4, std::string("\xff\xff\xff\x7f", 4));
  ExpectRejected(stl, bytes, "declares 2147483647 triangles");
}

TEST(MalformedFiles, TruncatedLegacyVTKSaysTruncated)
{
  TempDir dir("animseg-malformed-");
  for (const std::string mode : { "ascii 5.1", "binary 5.1", "ascii 4.2", "binary 4.2" })
  {
    const FileKind legacy = Kind("vtk " + mode);
    const std::string bytes = legacy.Make(dir, 2, 0);
    // Cut in the middle of the cell section.
    const size_t polygons = bytes.find("POLYGONS");
    const size_t cut = polygons + (bytes.find("POINT_DATA") - polygons) / 2;
    ExpectRejected(legacy, bytes.substr(0, cut), "truncated");
  }
}

TEST(MalformedFiles, LegacyVTKOffsetsThatDecreaseOrPassTheIds)
{
  // Version 5 cells: VTK's reader takes the offsets as they are.
  const FileKind legacy = Kind("vtk ascii 5.1");
  TempDir dir("animseg-malformed-");
  const std::string bytes = legacy.Make(dir, 2, 0);
  for (const std::string offsets : { "0 3 6 99 12 15 18 21 24", "0 3 6 5 12 15 18 21 24" })
  {
    ExpectRejected(legacy, Replaced(bytes, "0 3 6 9 12 15 18 21 24", offsets),
      "the polygon offsets decrease or pass the 24 point ids at polygon 2");
  }
}

TEST(MalformedFiles, PVDWithNonFiniteTimestepsOrParts)
{
  TempDir dir("animseg-malformed-");
  const FileKind kind = Kind("vtp ascii");
  WriteBytes(dir / "a.vtp", kind.Make(dir, 1, 0));
  WriteBytes(dir / "b.vtp", kind.Make(dir, 2, 0));
  auto pvd = [&](const std::string& second) {
    WriteBytes(dir / "anim.pvd",
      "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" part=\"0\" "
      "file=\"a.vtp\"/><DataSet " + second + " file=\"b.vtp\"/></Collection></VTKFile>");
    return ReadFolder(dir / "anim.pvd");
  };
  for (const std::string time : { "nan", "inf", "-inf", "1e999", "NaN" })
  {
    const Outcome outcome = pvd("timestep=\"" + time + "\"");
    EXPECT_FALSE(outcome.Succeeded) << time;
    EXPECT_NE(outcome.Errors.find(dir / "anim.pvd"), std::string::npos) << outcome.Errors;
    EXPECT_NE(outcome.Errors.find("timestep '" + time + "' of 'b.vtp' is not a finite number"),
      std::string::npos) << outcome.Errors;
  }
  for (const std::string part : { "1", "-2" })
  {
    const Outcome outcome = pvd("timestep=\"0\" part=\"" + part + "\"");
    EXPECT_FALSE(outcome.Succeeded) << part;
    EXPECT_NE(outcome.Errors.find(dir / "anim.pvd"), std::string::npos) << outcome.Errors;
    EXPECT_NE(outcome.Errors.find("multi-part .pvd files are not supported"), std::string::npos)
      << outcome.Errors;
  }
  EXPECT_TRUE(pvd("timestep=\"1\" part=\"0\"").Succeeded);
}

// One test per file kind, so that ctest runs them in parallel.
#define ANIMSEG_MALFORMED_TESTS(name, kind)                                                        \
  TEST(MalformedFiles, Truncated##name) { TruncateEverywhere(kind); }                              \
  TEST(MalformedFiles, BitFlips##name) { FlipBitsEverywhere(kind); }

ANIMSEG_MALFORMED_TESTS(OBJ, "obj")
ANIMSEG_MALFORMED_TESTS(PLYAscii, "ply ascii")
ANIMSEG_MALFORMED_TESTS(PLYBinaryLittleEndian, "ply binary_little_endian")
ANIMSEG_MALFORMED_TESTS(PLYBinaryBigEndian, "ply binary_big_endian")
ANIMSEG_MALFORMED_TESTS(VTPAppendedZlibRaw, "vtp appended zlib raw")
ANIMSEG_MALFORMED_TESTS(VTPAppendedUncompressedRaw, "vtp appended uncompressed raw")
ANIMSEG_MALFORMED_TESTS(VTPAppendedZlibBase64, "vtp appended zlib base64")
ANIMSEG_MALFORMED_TESTS(VTPAppendedUncompressedBase64, "vtp appended uncompressed base64")
ANIMSEG_MALFORMED_TESTS(VTPAppendedLZ4Raw, "vtp appended lz4 raw")
ANIMSEG_MALFORMED_TESTS(VTPInlineBinary, "vtp inline binary")
ANIMSEG_MALFORMED_TESTS(VTPAscii, "vtp ascii")
ANIMSEG_MALFORMED_TESTS(LegacyVTKBinary51, "vtk binary 5.1")
ANIMSEG_MALFORMED_TESTS(LegacyVTKBinary42, "vtk binary 4.2")
ANIMSEG_MALFORMED_TESTS(LegacyVTKAscii51, "vtk ascii 5.1")
ANIMSEG_MALFORMED_TESTS(LegacyVTKAscii42, "vtk ascii 4.2")
ANIMSEG_MALFORMED_TESTS(STLBinary, "stl binary")
ANIMSEG_MALFORMED_TESTS(STLAscii, "stl ascii")
