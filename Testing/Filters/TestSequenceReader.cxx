// Tests of vtkAnimSegSequenceReader: frame folders of every supported format, natural order,
// exact OBJ vertex order, .pvd collections, the rest-pose convention, frame range and stride,
// errors naming the file, thread-count independence, and the real animations.
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"
#include "vtkAnimSegSequenceReader.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include "SeriesTestUtilities.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
/// A fresh temporary folder, removed with its contents at the end of the test.
using animseg_test::Connectivity;

struct TempDir : animseg_test::TempDir
{
  TempDir()
    : animseg_test::TempDir("animseg-reader-test-")
  {
  }
};

void WriteText(const std::string& path, const std::string& text)
{
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

/// An octahedron (6 vertices, 8 triangles) moved by frame k: vertex v = base(v) * (1 + k/10) + k.
std::vector<std::array<double, 3>> OctahedronPoints(int k)
{
  const double base[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  std::vector<std::array<double, 3>> pts(6);
  for (int v = 0; v < 6; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      pts[v][c] = base[v][c] * (1.0 + 0.1 * k) + 0.25 * k + 0.125 * c;
    }
  }
  return pts;
}

const int kTriangles[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
  { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };

std::string Num(double v)
{
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string OctahedronOBJ(int k)
{
  std::string text = "# frame " + std::to_string(k) + "\n";
  for (const auto& p : OctahedronPoints(k))
  {
    text += "v " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
  }
  for (const auto& t : kTriangles)
  {
    text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
      std::to_string(t[2] + 1) + "\n";
  }
  return text;
}

std::string OctahedronPLY(int k)
{
  std::string text = "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float "
                     "y\nproperty float z\nelement face 8\nproperty list uchar int "
                     "vertex_indices\nend_header\n";
  for (const auto& p : OctahedronPoints(k))
  {
    text += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
  }
  for (const auto& t : kTriangles)
  {
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
      std::to_string(t[2]) + "\n";
  }
  return text;
}

std::string OctahedronSTL(int k)
{
  const auto pts = OctahedronPoints(k);
  std::string text = "solid frame\n";
  for (const auto& t : kTriangles)
  {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (int c = 0; c < 3; ++c)
    {
      const auto& p = pts[t[c]];
      text += "   vertex " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
    }
    text += "  endloop\n endfacet\n";
  }
  return text + "endsolid frame\n";
}

/// The octahedron of frame k as an ASCII VTK XML PolyData file, with a point array "Weight".
void WriteVTP(const std::string& path, int k)
{
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
                     "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"6\" "
                     "NumberOfPolys=\"8\">\n<PointData>\n<DataArray type=\"Float32\" "
                     "Name=\"Weight\" format=\"ascii\">";
  for (int v = 0; v < 6; ++v)
  {
    text += " " + std::to_string(10 * k + v);
  }
  text += "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" "
          "NumberOfComponents=\"3\" format=\"ascii\">";
  for (const auto& p : OctahedronPoints(k))
  {
    text += " " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]);
  }
  text += "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
          "format=\"ascii\">";
  for (const auto& t : kTriangles)
  {
    text += " " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
  }
  text += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">";
  for (int c = 1; c <= 8; ++c)
  {
    text += " " + std::to_string(3 * c);
  }
  text += "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  WriteText(path, text);
}

/// The points of the octahedron of frame k as an ASCII VTK XML PolyData file without cells (as
/// the series writer writes frames with WriteFrameCells off).
void WritePointsOnlyVTP(const std::string& path, int k)
{
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
                     "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"6\">\n"
                     "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                     "format=\"ascii\">";
  for (const auto& p : OctahedronPoints(k))
  {
    text += " " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]);
  }
  text += "</DataArray>\n</Points>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  WriteText(path, text);
}

/// The octahedron of frame k as an ASCII legacy VTK POLYDATA file, with a point array "Weight".
void WriteLegacyVTK(const std::string& path, int k)
{
  std::string text = "# vtk DataFile Version 3.0\nframe " + std::to_string(k) +
    "\nASCII\nDATASET POLYDATA\nPOINTS 6 double\n";
  for (const auto& p : OctahedronPoints(k))
  {
    text += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
  }
  text += "POLYGONS 8 32\n";
  for (const auto& t : kTriangles)
  {
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
      std::to_string(t[2]) + "\n";
  }
  text += "POINT_DATA 6\nSCALARS Weight float 1\nLOOKUP_TABLE default\n";
  for (int v = 0; v < 6; ++v)
  {
    text += std::to_string(10 * k + v) + "\n";
  }
  WriteText(path, text);
}

/// Runs an algorithm, collecting its error messages; true when it succeeded without error.
bool RunAlgorithm(vtkAlgorithm* algorithm, std::string* errors = nullptr)
{
  using Collector = animseg_test::MessageCollector;
  vtkNew<Collector> collector;
  const unsigned long t1 = algorithm->AddObserver(vtkCommand::ErrorEvent, collector);
  const unsigned long t2 = algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collector);
  algorithm->Modified();
  const int ok = algorithm->GetExecutive()->Update();
  algorithm->RemoveObserver(t1);
  algorithm->GetExecutive()->RemoveObserver(t2);
  if (errors)
  {
    *errors = collector->Text;
  }
  return ok && collector->Text.empty();
}

std::string BlockName(vtkMultiBlockDataSet* mb, unsigned int i)
{
  vtkInformation* md = mb->HasMetaData(i) ? mb->GetMetaData(i) : nullptr;
  return (md && md->Has(vtkCompositeDataSet::NAME())) ? md->Get(vtkCompositeDataSet::NAME()) : "";
}

void ExpectPointsEqual(vtkPolyData* a, const std::vector<std::array<double, 3>>& pts,
  double tolerance = 0.0)
{
  ASSERT_EQ(a->GetNumberOfPoints(), static_cast<vtkIdType>(pts.size()));
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double p[3];
    a->GetPoint(v, p);
    for (int c = 0; c < 3; ++c)
    {
      if (tolerance == 0.0)
      {
        ASSERT_EQ(p[c], pts[v][c]) << "vertex " << v;
      }
      else
      {
        ASSERT_NEAR(p[c], pts[v][c], tolerance) << "vertex " << v;
      }
    }
  }
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
} // namespace

//------------------------------------------------------------------------------
TEST(SequenceReader, NaturalOrder)
{
  using R = vtkAnimSegSequenceReader;
  EXPECT_TRUE(R::NaturalLess("2.obj", "10.obj"));
  EXPECT_FALSE(R::NaturalLess("10.obj", "2.obj"));
  EXPECT_TRUE(R::NaturalLess("frame_9.ply", "frame_10.ply"));
  EXPECT_TRUE(R::NaturalLess("0009.obj", "0010.obj"));
  EXPECT_TRUE(R::NaturalLess("a2b3", "a2b10"));
  EXPECT_TRUE(R::NaturalLess("a.obj", "b.obj"));
  // Equal values with different zero padding still have a total, strict order.
  EXPECT_NE(R::NaturalLess("01.obj", "1.obj"), R::NaturalLess("1.obj", "01.obj"));
  EXPECT_FALSE(R::NaturalLess("5.obj", "5.obj"));
}

TEST(SequenceReader, FolderOfOBJInNaturalOrderKeepsVerticesExactly)
{
  TempDir dir;
  // Created out of order; frame k's coordinates depend on k, so the order is checkable.
  for (int k : { 10, 2, 1, 33, 3 })
  {
    WriteText(dir / (std::to_string(k) + ".obj"), OctahedronOBJ(k));
  }
  WriteText(dir / "notes.txt", "not a frame");
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(dir.str().c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 5);
  const int order[5] = { 1, 2, 3, 10, 33 };
  for (int i = 0; i < 5; ++i)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
    ASSERT_NE(pose, nullptr);
    EXPECT_EQ(BlockName(series, i), std::to_string(order[i]) + ".obj");
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1), static_cast<double>(i));
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseFileName(pose), dir / (std::to_string(order[i]) + ".obj"));
    ExpectPointsEqual(pose, OctahedronPoints(order[i]));
    EXPECT_EQ(pose->GetPoints()->GetDataType(), VTK_DOUBLE);
    ASSERT_EQ(pose->GetNumberOfPolys(), 8);
    // Frames with the same cells share frame 0's cell array.
    EXPECT_EQ(pose->GetPolys(), vtkAnimSegPoseSeries::GetPose(series, 0)->GetPolys());
  }
  std::vector<vtkIdType> expected;
  for (const auto& t : kTriangles)
  {
    expected.insert(expected.end(), { 3, t[0], t[1], t[2] });
  }
  EXPECT_EQ(Connectivity(vtkAnimSegPoseSeries::GetPose(series, 0)), expected);
  EXPECT_STREQ(reader->GetRestPoseSource(), "first frame");
  ExpectPointsEqual(reader->GetRestPoseOutput(), OctahedronPoints(1));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(reader->GetRestPoseOutput(), -7.0), -7.0);
}

TEST(SequenceReader, OBJFramesRepeatingTheFaceLinesEqualTheirOwnParse)
{
  // Frames whose text from the first face line on repeats the first frame's take its parsed
  // faces instead of parsing them again. Every frame must still read exactly as its own file read
  // alone, whichever way it differs from the first frame.
  const auto vertices = [](int k) {
    std::string text;
    for (const auto& p : OctahedronPoints(k))
    {
      text += "v " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
    }
    return text;
  };
  const auto faces = [](const std::string& separator) {
    std::string text = "f -6 -4 -2\n"; // relative indices: the first triangle, after 6 vertices
    for (int t = 1; t < 8; ++t)
    {
      text += "f";
      for (int c = 0; c < 3; ++c)
      {
        text += " " + std::to_string(kTriangles[t][c] + 1) + separator;
      }
      text += "\n";
    }
    return text;
  };
  TempDir dir;
  WriteText(dir / "repeat/0.obj", "# the first frame\n" + vertices(0) + faces(""));
  WriteText(dir / "repeat/1.obj", "# same faces\n" + vertices(1) + faces(""));
  WriteText(dir / "repeat/2.obj", vertices(2) + faces("/1")); // same cells, other text
  WriteText(dir / "repeat/3.obj", vertices(3) + faces("") + "f 1 2 3\n"); // one more face
  WriteText(dir / "repeat/4.obj", "v 9 9 9\n" + vertices(4) + faces("")); // 7 vertices before
  // A vertex after the faces: they are not taken, or a frame with one more vertex before the
  // same text would lose its trailing vertex.
  WriteText(dir / "interleaved/0.obj", vertices(0) + faces("") + "v 7 7 7\n");
  WriteText(dir / "interleaved/1.obj", "v 9 9 9\n" + vertices(1) + faces("") + "v 7 7 7\n");
  for (const char* folder : { "repeat", "interleaved" })
  {
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName((dir / folder).c_str());
    reader->SetNumberOfThreads(2);
    std::string errors;
    ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
    vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
    const int count = vtkAnimSegPoseSeries::GetNumberOfPoses(series);
    ASSERT_EQ(count, std::string(folder) == "repeat" ? 5 : 2);
    for (int i = 0; i < count; ++i)
    {
      vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
      vtkNew<vtkPolyData> alone;
      const std::string file = (fs::path(dir / folder) / (std::to_string(i) + ".obj")).string();
      ASSERT_EQ(vtkAnimSegSequenceReader::ReadMeshFile(file, alone), "");
      EXPECT_EQ(Connectivity(pose), Connectivity(alone)) << folder << " " << i;
      ASSERT_EQ(pose->GetNumberOfPoints(), alone->GetNumberOfPoints()) << folder << " " << i;
      for (vtkIdType v = 0; v < pose->GetNumberOfPoints(); ++v)
      {
        double a[3], b[3];
        pose->GetPoint(v, a);
        alone->GetPoint(v, b);
        ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << folder << " " << i;
      }
    }
  }
}

TEST(SequenceReader, OBJParserKeepsFileIndices)
{
  TempDir dir;
  // Texture coordinates and normals with other indices, negative (relative) indices, comments,
  // groups, blank lines and CRLF: the points stay the v lines, in order, and are never duplicated.
  WriteText(dir / "0.obj",
    "# header\r\nmtllib x.mtl\r\no thing\r\nv 0.1 0.2 0.3\r\nv 1e-3 -2.5 +4\r\n"
    "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n\n  v 7 8 9 1.0\nv 3 3 3\n"
    "g part\nusemtl m\ns 1\nf 1/1/1 2/2/1 3/3/1\nf -1//1 -2//1 -3//1 # relative\n"
    "f 4/3 1/2 2/1 3/1\n");
  vtkNew<vtkPolyData> pd;
  const std::string error =
    vtkAnimSegSequenceReader::ReadMeshFile(dir / "0.obj", pd, /*triangulate*/ false);
  ASSERT_EQ(error, "");
  ExpectPointsEqual(pd, { { 0.1, 0.2, 0.3 }, { 1e-3, -2.5, 4 }, { 7, 8, 9 }, { 3, 3, 3 } });
  EXPECT_EQ(Connectivity(pd), (std::vector<vtkIdType>{ 3, 0, 1, 2, 3, 3, 2, 1, 4, 3, 0, 1, 2 }));

  // The quad is kept as a quad by default, and fanned on request.
  vtkNew<vtkPolyData> triangulated;
  ASSERT_EQ(vtkAnimSegSequenceReader::ReadMeshFile(dir / "0.obj", triangulated, true), "");
  EXPECT_EQ(Connectivity(triangulated),
    (std::vector<vtkIdType>{ 3, 0, 1, 2, 3, 3, 2, 1, 3, 3, 0, 1, 3, 3, 1, 2 }));
}

TEST(SequenceReader, TriangulatePolygonsOption)
{
  TempDir dir;
  for (int k = 0; k < 2; ++k)
  {
    WriteText(dir / ("q" + std::to_string(k) + ".obj"),
      "v 0 0 " + std::to_string(k) + "\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3 4\nf 2 5 3\n");
  }
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(dir.str().c_str());
  ASSERT_TRUE(RunAlgorithm(reader));
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 1);
  EXPECT_EQ(pose->GetNumberOfCells(), 2);
  EXPECT_EQ(pose->GetCell(0)->GetNumberOfPoints(), 4);
  // Validation rejects the polygon with a message.
  EXPECT_NE(vtkAnimSegPoseSeries::Validate(reader->GetSeriesOutput(), nullptr, 1, false), "");

  reader->TriangulatePolygonsOn();
  ASSERT_TRUE(RunAlgorithm(reader));
  pose = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 1);
  EXPECT_EQ(Connectivity(pose), (std::vector<vtkIdType>{ 3, 0, 1, 2, 3, 0, 2, 3, 3, 1, 4, 2 }));
  EXPECT_EQ(pose->GetPolys(), vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 0)->GetPolys());
}

TEST(SequenceReader, EveryFormat)
{
  for (const std::string ext : { "ply", "stl", "vtp", "vtk" })
  {
    SCOPED_TRACE(ext);
    TempDir dir;
    for (int k : { 12, 3, 7 })
    {
      const std::string path = dir / ("pose" + std::to_string(k) + "." + ext);
      if (ext == "ply")
      {
        WriteText(path, OctahedronPLY(k));
      }
      else if (ext == "stl")
      {
        WriteText(path, OctahedronSTL(k));
      }
      else if (ext == "vtp")
      {
        WriteVTP(path, k);
      }
      else
      {
        WriteLegacyVTK(path, k);
      }
    }
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(dir.str().c_str());
    std::string errors;
    ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
    vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
    ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 3);
    const int order[3] = { 3, 7, 12 };
    for (int i = 0; i < 3; ++i)
    {
      vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
      EXPECT_EQ(BlockName(series, i), "pose" + std::to_string(order[i]) + "." + ext);
      ASSERT_EQ(pose->GetNumberOfPolys(), 8);
      // PLY and STL store float32; STL merges the coincident corners in first-occurrence order,
      // which for this mesh is the original vertex order.
      const double tolerance = (ext == "ply" || ext == "stl") ? 1e-6 : 0.0;
      if (ext == "stl")
      {
        ASSERT_EQ(pose->GetNumberOfPoints(), 6);
        // First-occurrence order of the corners of kTriangles: 0, 2, 4, 1, 3, 5.
        const auto pts = OctahedronPoints(order[i]);
        ExpectPointsEqual(pose, { pts[0], pts[2], pts[4], pts[1], pts[3], pts[5] }, tolerance);
      }
      else
      {
        ExpectPointsEqual(pose, OctahedronPoints(order[i]), tolerance);
      }
      if (ext == "vtp" || ext == "vtk")
      {
        vtkDataArray* weight = pose->GetPointData()->GetArray("Weight");
        ASSERT_NE(weight, nullptr);
        EXPECT_EQ(weight->GetTuple1(5), 10.0 * order[i] + 5);
      }
    }
    EXPECT_EQ(vtkAnimSegPoseSeries::Validate(series, reader->GetRestPoseOutput()), "");
  }
}

TEST(SequenceReader, PLYBinaryFilesKeepTheirPrecisionAndSkipOtherProperties)
{
  // Big-endian doubles and little-endian floats, among properties, lists and an element that
  // are read past; the face list is named vertex_index and has ushort counts and uint ids.
  for (const bool big : { true, false })
  {
    SCOPED_TRACE(big ? "binary_big_endian, double" : "binary_little_endian, float");
    TempDir dir;
    auto append = [big](std::string& out, auto value) {
      char bytes[sizeof(value)];
      std::memcpy(bytes, &value, sizeof(value));
      if (big)
      {
        std::reverse(bytes, bytes + sizeof(value));
      }
      out.append(bytes, sizeof(value));
    };
    const std::string type = big ? "double" : "float";
    std::string text = std::string("ply\nformat ") +
      (big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nobj_info test\nelement material 2\nproperty uchar red\n"
      "element vertex 6\nproperty " + type + " x\nproperty short nx\nproperty " + type +
      " y\nproperty " + type + " z\nproperty list uchar float texture\n"
      "element face 8\nproperty list ushort uint vertex_index\nproperty int flags\nend_header\n";
    append(text, uint8_t(1));
    append(text, uint8_t(2));
    for (const auto& p : OctahedronPoints(5))
    {
      if (big)
      {
        append(text, p[0]), append(text, int16_t(-3)), append(text, p[1]), append(text, p[2]);
      }
      else
      {
        append(text, float(p[0])), append(text, int16_t(-3)), append(text, float(p[1]));
        append(text, float(p[2]));
      }
      append(text, uint8_t(2)), append(text, 0.5f), append(text, 0.25f);
    }
    for (const auto& t : kTriangles)
    {
      append(text, uint16_t(3));
      for (const int id : t)
      {
        append(text, uint32_t(id));
      }
      append(text, int32_t(-1));
    }
    WriteText(dir / "a.ply", text);
    vtkNew<vtkPolyData> pd;
    ASSERT_EQ(vtkAnimSegSequenceReader::ReadMeshFile(dir / "a.ply", pd), "");
    EXPECT_EQ(pd->GetPoints()->GetDataType(), big ? VTK_DOUBLE : VTK_FLOAT);
    ExpectPointsEqual(pd, OctahedronPoints(5), big ? 0.0 : 1e-6);
    std::vector<vtkIdType> expected;
    for (const auto& t : kTriangles)
    {
      expected.insert(expected.end(), { 3, t[0], t[1], t[2] });
    }
    EXPECT_EQ(Connectivity(pd), expected);
    EXPECT_EQ(pd->GetPointData()->GetNumberOfArrays(), 0);
  }
}

TEST(SequenceReader, PVDCollectionWithTimesAndRelativePaths)
{
  TempDir dir;
  for (int k = 0; k < 4; ++k)
  {
    WriteVTP(dir / ("data/f" + std::to_string(k) + ".vtp"), k);
  }
  // Listed out of time order; part 0 or no part.
  WriteText(dir / "anim.pvd",
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n <Collection>\n"
    "  <DataSet timestep=\"0.75\" part=\"0\" file=\"data/f2.vtp\"/>\n"
    "  <DataSet timestep=\"0.25\" part=\"0\" file=\"data/f0.vtp\"/>\n"
    "  <DataSet timestep=\"1e-1\" group=\"\" part=\"0\" file=\"./data/f3.vtp\"/>\n"
    "  <DataSet timestep=\"0.5\" file=\"" + (dir / "data/f1.vtp") + "\"/>\n"
    " </Collection>\n</VTKFile>\n");
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir / "anim.pvd").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 4);
  const int frame[4] = { 3, 0, 1, 2 };
  const double time[4] = { 0.1, 0.25, 0.5, 0.75 };
  for (int i = 0; i < 4; ++i)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1), time[i]);
    EXPECT_EQ(BlockName(series, i), "f" + std::to_string(frame[i]) + ".vtp");
    ExpectPointsEqual(pose, OctahedronPoints(frame[i]));
  }
  EXPECT_EQ(reader->GetNumberOfSelectedFrames(), 4);
  EXPECT_EQ(reader->GetSelectedFrameTime(3), 0.75);

  // The folder holding the .pvd reads through it.
  reader->SetFileName(dir.str().c_str());
  ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 4);

  // Without timesteps: file order, times 0, 1, 2.
  WriteText(dir / "anim.pvd",
    "<VTKFile type=\"Collection\"><Collection><DataSet file=\"data/f2.vtp\"/>"
    "<DataSet file=\"data/f0.vtp\"/><DataSet file=\"data/f1.vtp\"/></Collection></VTKFile>");
  reader->SetFileName((dir / "anim.pvd").c_str());
  ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
  series = reader->GetSeriesOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 3);
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(vtkAnimSegPoseSeries::GetPose(series, 2), -1), 2.0);
  ExpectPointsEqual(vtkAnimSegPoseSeries::GetPose(series, 0), OctahedronPoints(2));
}

TEST(SequenceReader, RestPoseConvention)
{
  TempDir dir;
  for (int k = 1; k <= 3; ++k)
  {
    WriteText(dir / ("000" + std::to_string(k) + ".obj"), OctahedronOBJ(k));
  }
  WriteText(dir / "rest.obj", OctahedronOBJ(20));
  WriteText(dir / "other.obj.bak", "ignored");
  WriteText(dir / "explicit/pose.obj", OctahedronOBJ(30));

  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(dir.str().c_str());
  ASSERT_TRUE(RunAlgorithm(reader));
  // rest.obj is the rest pose, not a frame.
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 3);
  EXPECT_EQ(std::string(reader->GetRestPoseSource()), dir / "rest.obj");
  ExpectPointsEqual(reader->GetRestPoseOutput(), OctahedronPoints(20));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseFileName(reader->GetRestPoseOutput()), dir / "rest.obj");
  EXPECT_EQ(reader->GetRestPoseOutput()->GetPolys(),
    vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 0)->GetPolys());

  std::vector<std::string> files;
  std::string rest;
  ASSERT_EQ(vtkAnimSegSequenceReader::ListFrameFiles(dir.str(), files, nullptr, &rest), "");
  EXPECT_EQ(files, (std::vector<std::string>{ dir / "0001.obj", dir / "0002.obj", dir / "0003.obj" }));
  EXPECT_EQ(rest, dir / "rest.obj");
  vtkNew<vtkStringArray> listed;
  EXPECT_TRUE(vtkAnimSegSequenceReader::ListFrameFiles(dir.str().c_str(), listed));
  EXPECT_EQ(listed->GetNumberOfValues(), 3);

  reader->UseFirstFrameAsRestOn();
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_STREQ(reader->GetRestPoseSource(), "first frame");
  ExpectPointsEqual(reader->GetRestPoseOutput(), OctahedronPoints(1));

  // An explicit rest file wins over both.
  reader->SetRestPoseFileName((dir / "explicit/pose.obj").c_str());
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_EQ(std::string(reader->GetRestPoseSource()), dir / "explicit/pose.obj");
  ExpectPointsEqual(reader->GetRestPoseOutput(), OctahedronPoints(30));

  // A missing explicit rest file is an error naming it.
  std::string errors;
  reader->SetRestPoseFileName((dir / "nope.obj").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, dir / "nope.obj")) << errors;
}

TEST(SequenceReader, RestPoseBesidePVDOrFrames)
{
  TempDir dir;
  for (int k = 0; k < 2; ++k)
  {
    WriteVTP(dir / ("frames/a_" + std::to_string(k) + ".vtp"), k);
  }
  WriteText(dir / "a.pvd",
    "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" file=\"frames/a_0.vtp\"/>"
    "<DataSet timestep=\"1\" file=\"frames/a_1.vtp\"/></Collection></VTKFile>");
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir / "a.pvd").c_str());
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_STREQ(reader->GetRestPoseSource(), "first frame");

  // Beside the frames ...
  WriteVTP(dir / "frames/rest.vtp", 40);
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_EQ(std::string(reader->GetRestPoseSource()), dir / "frames/rest.vtp");
  // ... and, preferred, beside the .pvd (the elephant's layout).
  WriteVTP(dir / "rest.vtp", 50);
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_EQ(std::string(reader->GetRestPoseSource()), dir / "rest.vtp");
  ExpectPointsEqual(reader->GetRestPoseOutput(), OctahedronPoints(50));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 2);
}

TEST(SequenceReader, FrameRangeAndStride)
{
  TempDir dir;
  for (int k = 0; k < 10; ++k)
  {
    WriteText(dir / ("f" + std::to_string(k) + ".obj"), OctahedronOBJ(k));
  }
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(dir.str().c_str());
  reader->SetFirstFrame(2);
  reader->SetLastFrame(7);
  reader->SetStride(2);
  ASSERT_TRUE(RunAlgorithm(reader));
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 3);
  for (int i = 0; i < 3; ++i)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1), 2.0 + 2 * i); // the frame index
    ExpectPointsEqual(pose, OctahedronPoints(2 + 2 * i));
  }
  // The rest pose is a copy of the first frame read.
  ExpectPointsEqual(reader->GetRestPoseOutput(), OctahedronPoints(2));

  reader->SetLastFrame(-1);
  reader->SetStride(3);
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 3); // 2, 5, 8
  reader->SetLastFrame(100); // past the end = the last frame
  reader->SetStride(1);
  ASSERT_TRUE(RunAlgorithm(reader));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 8);

  std::string errors;
  reader->SetFirstFrame(10);
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "FirstFrame 10")) << errors;
  reader->SetFirstFrame(5);
  reader->SetLastFrame(4);
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "LastFrame 4")) << errors;
}

TEST(SequenceReader, StreamedPosesEqualTheWholeSeries)
{
  TempDir dir;
  for (int k = 0; k < 6; ++k)
  {
    WriteVTP(dir / ("f" + std::to_string(k) + ".vtp"), k);
  }
  WriteVTP(dir / "rest.vtp", 100);
  vtkNew<vtkAnimSegSequenceReader> whole, streamed;
  whole->SetFileName(dir.str().c_str());
  whole->SetStride(2);
  ASSERT_TRUE(RunAlgorithm(whole));
  streamed->SetFileName(dir.str().c_str());
  streamed->SetStride(2);
  streamed->StreamPosesOn();
  streamed->UpdateInformation();
  const std::vector<double> times = vtkAnimSegPoseStreaming::GetPoseTimes(
    streamed->GetOutputInformation(0));
  ASSERT_EQ(times, (std::vector<double>{ 0.0, 2.0, 4.0 }));
  // Without a requested time: the first pose.
  ASSERT_TRUE(RunAlgorithm(streamed));
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(streamed->GetSeriesOutput()), 1);
  for (int i = 2; i >= 0; --i)
  {
    ASSERT_TRUE(streamed->UpdateTimeStep(times[i]));
    vtkMultiBlockDataSet* series = streamed->GetSeriesOutput();
    ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 1);
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, 0);
    ExpectPointsEqual(pose, OctahedronPoints(2 * i));
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1), times[i]);
    EXPECT_EQ(BlockName(series, 0), BlockName(whole->GetSeriesOutput(), i));
    EXPECT_EQ(Connectivity(pose), Connectivity(vtkAnimSegPoseSeries::GetPose(whole->GetSeriesOutput(), i)));
    // The pose shares the rest pose's cells, so structural validation is O(1).
    EXPECT_EQ(pose->GetPolys(), streamed->GetRestPoseOutput()->GetPolys());
    ExpectPointsEqual(streamed->GetRestPoseOutput(), OctahedronPoints(100));
    EXPECT_EQ(std::string(streamed->GetRestPoseSource()), (dir / "rest.vtp"));
  }
  // Between two times: the last pose at or before it.
  ASSERT_TRUE(streamed->UpdateTimeStep(3.5));
  ExpectPointsEqual(vtkAnimSegPoseSeries::GetPose(streamed->GetSeriesOutput(), 0), OctahedronPoints(2));
}

TEST(SequenceReader, FramesWithoutCellsTakeTheRestPoseCells)
{
  TempDir dir;
  for (int k = 0; k < 3; ++k)
  {
    WritePointsOnlyVTP(dir / ("f" + std::to_string(k) + ".vtp"), k);
  }
  WriteVTP(dir / "rest.vtp", 100);
  for (const bool stream : { false, true })
  {
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(dir.str().c_str());
    reader->SetStreamPoses(stream);
    std::string errors;
    ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
    vtkPolyData* rest = reader->GetRestPoseOutput();
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 0);
    ASSERT_EQ(pose->GetNumberOfPolys(), 8);
    EXPECT_EQ(pose->GetPolys(), rest->GetPolys());
    ExpectPointsEqual(pose, OctahedronPoints(0));
    EXPECT_EQ(vtkAnimSegPoseSeries::Validate(reader->GetSeriesOutput(), rest), "");
  }
  // Without a rest file there are no cells to take.
  fs::remove(dir / "rest.vtp");
  for (const bool stream : { false, true })
  {
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(dir.str().c_str());
    reader->SetStreamPoses(stream);
    std::string errors;
    EXPECT_FALSE(RunAlgorithm(reader, &errors));
    EXPECT_TRUE(Contains(errors, "has no cells and there is no rest file")) << errors;
    EXPECT_TRUE(Contains(errors, "f0.vtp")) << errors;
  }
}

TEST(SequenceReader, ThreadCountDoesNotChangeTheResult)
{
  TempDir dir;
  for (int k = 0; k < 9; ++k)
  {
    WriteVTP(dir / ("f" + std::to_string(k) + ".vtp"), k);
  }
  vtkNew<vtkAnimSegSequenceReader> one, two;
  one->SetFileName(dir.str().c_str());
  one->SetNumberOfThreads(1);
  two->SetFileName(dir.str().c_str());
  two->SetNumberOfThreads(2);
  ASSERT_TRUE(RunAlgorithm(one));
  ASSERT_TRUE(RunAlgorithm(two));
  for (int i = 0; i < 9; ++i)
  {
    vtkPolyData* a = vtkAnimSegPoseSeries::GetPose(one->GetSeriesOutput(), i);
    vtkPolyData* b = vtkAnimSegPoseSeries::GetPose(two->GetSeriesOutput(), i);
    EXPECT_EQ(BlockName(one->GetSeriesOutput(), i), BlockName(two->GetSeriesOutput(), i));
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
    for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
    {
      EXPECT_EQ(a->GetPoint(v)[0], b->GetPoint(v)[0]);
    }
    EXPECT_EQ(Connectivity(a), Connectivity(b));
  }
}

TEST(SequenceReader, ErrorsNameThePath)
{
  TempDir dir;
  vtkNew<vtkAnimSegSequenceReader> reader;
  std::string errors;

  // No file name; a missing folder.
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "no file name")) << errors;
  reader->SetFileName((dir / "missing").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, dir / "missing") && Contains(errors, "does not exist")) << errors;

  // An empty folder (and one with only non-frame files).
  fs::create_directory(dir / "empty");
  WriteText(dir / "empty/readme.txt", "x");
  reader->SetFileName((dir / "empty").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "holds no frame files")) << errors;

  // A malformed OBJ among good ones: the message names the file and line.
  WriteText(dir / "bad/1.obj", OctahedronOBJ(1));
  WriteText(dir / "bad/2.obj", "v 1 2 3\nv 1 2 oops\nf 1 2 1\n");
  reader->SetFileName((dir / "bad").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, dir / "bad/2.obj") && Contains(errors, "line 2")) << errors;
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 0);

  // Face index beyond the vertices; no vertices at all.
  vtkNew<vtkPolyData> pd;
  WriteText(dir / "idx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  errors = vtkAnimSegSequenceReader::ReadMeshFile(dir / "idx.obj", pd);
  EXPECT_TRUE(Contains(errors, dir / "idx.obj") && Contains(errors, "vertex index 4")) << errors;
  WriteText(dir / "none.obj", "# nothing\n");
  errors = vtkAnimSegSequenceReader::ReadMeshFile(dir / "none.obj", pd);
  EXPECT_TRUE(Contains(errors, "no vertices")) << errors;
  WriteText(dir / "face2.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
  errors = vtkAnimSegSequenceReader::ReadMeshFile(dir / "face2.obj", pd);
  EXPECT_TRUE(Contains(errors, "at least three")) << errors;

  // Unreadable files: garbage in a .vtp, a .ply, a .vtk; a folder named like a frame.
  const std::string garbage = "this is not a mesh file at all \x01\x02\x03";
  for (const std::string name : { "g.vtp", "g.ply", "g.vtk", "g.stl" })
  {
    WriteText(dir / ("garbage/" + name), garbage);
    errors = vtkAnimSegSequenceReader::ReadMeshFile(dir / ("garbage/" + name), pd);
    EXPECT_TRUE(Contains(errors, dir / ("garbage/" + name))) << name << ": " << errors;
  }
  fs::create_directories(dir / "dirframe/x.obj");
  errors = vtkAnimSegSequenceReader::ReadMeshFile(dir / "dirframe/x.obj", pd);
  EXPECT_TRUE(Contains(errors, "not a regular file")) << errors;

  // A truncated .vtp in a series read through a folder.
  WriteVTP(dir / "trunc/a.vtp", 1);
  WriteVTP(dir / "trunc/b.vtp", 2);
  {
    const auto size = fs::file_size(dir / "trunc/b.vtp");
    fs::resize_file(dir / "trunc/b.vtp", size / 2);
  }
  reader->SetFileName((dir / "trunc").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, dir / "trunc/b.vtp")) << errors;

  // Failures are detected even when the application turned VTK's warning display off (then no
  // error events are emitted).
  vtkObject::GlobalWarningDisplayOff();
  for (const std::string name : { "garbage/g.vtp", "garbage/g.ply", "garbage/g.vtk",
         "garbage/g.stl", "trunc/b.vtp" })
  {
    EXPECT_NE(vtkAnimSegSequenceReader::ReadMeshFile(dir / name, pd), "") << name;
  }
  vtkObject::GlobalWarningDisplayOn();

  // Mixed formats; several .pvd files; a malformed .pvd; a .pvd naming a missing file.
  WriteText(dir / "mixed/1.obj", OctahedronOBJ(1));
  WriteText(dir / "mixed/2.ply", OctahedronPLY(2));
  reader->SetFileName((dir / "mixed").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "several formats")) << errors;

  WriteText(dir / "pvds/a.pvd", "<VTKFile type=\"Collection\"><Collection/></VTKFile>");
  WriteText(dir / "pvds/b.pvd", "<VTKFile type=\"Collection\"><Collection/></VTKFile>");
  reader->SetFileName((dir / "pvds").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "several .pvd")) << errors;

  WriteText(dir / "broken.pvd", "<VTKFile type=\"Collection\"><Collection><DataSet file=");
  reader->SetFileName((dir / "broken.pvd").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, dir / "broken.pvd") && Contains(errors, "malformed")) << errors;

  WriteText(dir / "pvds/a.pvd", "<VTKFile type=\"Collection\"><Collection/></VTKFile>");
  reader->SetFileName((dir / "pvds/a.pvd").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "lists no DataSet")) << errors;

  WriteText(dir / "missing.pvd",
    "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" file=\"gone/f.vtp\"/>"
    "</Collection></VTKFile>");
  reader->SetFileName((dir / "missing.pvd").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, (dir.Path / "gone/f.vtp").string())) << errors;

  WriteText(dir / "badtime.pvd",
    "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"soon\" file=\"f.vtp\"/>"
    "</Collection></VTKFile>");
  reader->SetFileName((dir / "badtime.pvd").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "soon")) << errors;

  // A plain file that is neither a folder nor a .pvd.
  reader->SetFileName((dir / "idx.obj").c_str());
  EXPECT_FALSE(RunAlgorithm(reader, &errors));
  EXPECT_TRUE(Contains(errors, "neither a folder")) << errors;
}

//------------------------------------------------------------------------------
namespace
{
std::string SharedData()
{
  const char* env = std::getenv("ANIMSEG_SHARED_DATA");
  const std::string dir = env ? env : "";
  return (!dir.empty() && fs::is_directory(dir)) ? dir : std::string();
}
} // namespace

TEST(SequenceReader, RealHorseGallop)
{
  const std::string data = SharedData();
  if (data.empty() || !fs::exists(data + "/horse-gallop/0001.obj"))
  {
    GTEST_SKIP() << "shared data absent (ANIMSEG_SHARED_DATA/horse-gallop)";
  }
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((data + "/horse-gallop").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 48);
  for (int i = 0; i < 48; ++i)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
    ASSERT_EQ(pose->GetNumberOfPoints(), 8431);
    ASSERT_EQ(pose->GetNumberOfPolys(), 16843);
  }
  char first[16];
  std::snprintf(first, sizeof(first), "%04d.obj", 1);
  EXPECT_EQ(BlockName(series, 0), first);
  EXPECT_EQ(BlockName(series, 47), "0048.obj");
  EXPECT_EQ(std::string(reader->GetRestPoseSource()), data + "/horse-gallop/rest.obj");
  EXPECT_EQ(reader->GetRestPoseOutput()->GetNumberOfPoints(), 8431);
  EXPECT_EQ(vtkAnimSegPoseSeries::Validate(series, reader->GetRestPoseOutput(), 1, false), "");

  // The vertex order is the file's: compare with a direct parse of the v lines.
  std::ifstream in(data + "/horse-gallop/0001.obj");
  std::string line;
  std::vector<std::array<double, 3>> v;
  while (std::getline(in, line))
  {
    if (line.size() > 2 && line[0] == 'v' && line[1] == ' ')
    {
      std::array<double, 3> p{};
      const char* s = line.c_str() + 2;
      char* end = nullptr;
      for (double& c : p)
      {
        c = std::strtod(s, &end);
        s = end;
      }
      v.push_back(p);
    }
  }
  ASSERT_EQ(v.size(), 8431u);
  ExpectPointsEqual(vtkAnimSegPoseSeries::GetPose(series, 0), v);
}

TEST(SequenceReader, RealElephantGallop)
{
  const std::string data = SharedData();
  if (data.empty() || !fs::exists(data + "/elephant-gallop/elephant-gallop.pvd"))
  {
    GTEST_SKIP() << "shared data absent (ANIMSEG_SHARED_DATA/elephant-gallop)";
  }
  for (const std::string path :
    { data + "/elephant-gallop/elephant-gallop.pvd", data + "/elephant-gallop" })
  {
    SCOPED_TRACE(path);
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(path.c_str());
    std::string errors;
    ASSERT_TRUE(RunAlgorithm(reader, &errors)) << errors;
    vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
    ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(series), 48);
    for (int i = 0; i < 48; ++i)
    {
      vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, i);
      ASSERT_EQ(pose->GetNumberOfPoints(), 42321);
      ASSERT_EQ(pose->GetNumberOfPolys(), 84638);
      EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(pose, -1), static_cast<double>(i));
    }
    EXPECT_EQ(BlockName(series, 0), "elephant-gallop_0000.vtp");
    EXPECT_EQ(std::string(reader->GetRestPoseSource()), data + "/elephant-gallop/rest.vtp");
    EXPECT_EQ(reader->GetRestPoseOutput()->GetNumberOfPoints(), 42321);
    EXPECT_EQ(vtkAnimSegPoseSeries::Validate(series, reader->GetRestPoseOutput(), 1, false), "");
  }
}
