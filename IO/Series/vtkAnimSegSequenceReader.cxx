#include "vtkAnimSegSequenceReader.h"

#include "AnimSegFileChecks.h"
#include "AnimSegIOUtilities.h"
#include "AnimSegPLYReader.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataCompressor.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLReader.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

vtkStandardNewMacro(vtkAnimSegSequenceReader);

namespace
{
using AnimSegIOUtilities::ErrorCollector;
using AnimSegIOUtilities::Quote;
using AnimSegIOUtilities::ReadWholeFile;

const char* const kSupportedExtensions[] = { ".obj", ".ply", ".stl", ".vtp", ".vtk" };

std::string ToLower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string LowerExtension(const std::string& path)
{
  return ToLower(fs::path(path).extension().string());
}

bool IsSupportedExtension(const std::string& ext)
{
  for (const char* e : kSupportedExtensions)
  {
    if (ext == e)
    {
      return true;
    }
  }
  return false;
}

void Observe(vtkObject* object, ErrorCollector* collector)
{
  object->AddObserver(vtkCommand::ErrorEvent, collector);
}

inline bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Parses a double at [p, end) (after blanks); advances p. False when there is none.
bool ParseDouble(const char*& p, const char* end, double& value)
{
  while (p < end && IsBlank(*p))
  {
    ++p;
  }
  if (p < end && *p == '+')
  {
    ++p;
  }
  const auto result = std::from_chars(p, end, value);
  if (result.ec != std::errc() || (result.ptr < end && !IsBlank(*result.ptr)))
  {
    return false;
  }
  p = result.ptr;
  return true;
}

/**
 * The faces of an OBJ file that follow all of its vertices, as text and as parsed. The frames of
 * an animation repeat the same face lines: a frame whose text from its first face line on is the
 * reference's, byte for byte, after as many vertices, would parse to the same polygons, and
 * takes the reference's instead (about 40 % of a frame's parsing).
 */
struct OBJFaces
{
  std::string Text; ///< from the first face line to the end of the file ("" when not reusable)
  vtkIdType NumberOfVertices = 0; ///< the vertices before it (relative indices depend on them)
  vtkSmartPointer<vtkCellArray> Polys;
};

/**
 * Exact OBJ parser: the `v` statements in file order are the points (double precision), the `f`
 * statements the polygons (vertex indices of `a`, `a/b`, `a//c`, `a/b/c`; negative = relative).
 * Everything else is ignored. `reuse`: faces of a reference file to take when this file repeats
 * them; `capture`: receives this file's faces for reuse (either may be null).
 */
std::string ReadOBJ(
  const std::string& fileName, vtkPolyData* output, const OBJFaces* reuse, OBJFaces* capture)
{
  std::string text;
  if (!ReadWholeFile(fileName, text))
  {
    return "cannot open file " + Quote(fileName);
  }
  std::vector<double> coords;
  coords.reserve(text.size() / 12);
  std::vector<vtkIdType> offsets{ 0 };
  std::vector<vtkIdType> connectivity;
  connectivity.reserve(text.size() / 8);
  std::vector<long long> faceLines; // line of each face, for the index check at the end

  const char* p = text.data();
  const char* const end = p + text.size();
  const char* firstFace = nullptr; // where the face text starts
  bool vertexAfterFace = false;    // a vertex after the first face: the faces are not reusable
  vtkSmartPointer<vtkCellArray> reusedPolys;
  long long line = 0;
  auto malformed = [&](const std::string& what) {
    return "malformed OBJ file " + Quote(fileName) + ", line " + std::to_string(line) + ": " +
      what;
  };
  while (p < end)
  {
    ++line;
    const char* lineEnd = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!lineEnd)
    {
      lineEnd = end;
    }
    const char* q = p;
    while (q < lineEnd && IsBlank(*q))
    {
      ++q;
    }
    if (q + 1 < lineEnd && q[0] == 'v' && IsBlank(q[1]))
    {
      vertexAfterFace = vertexAfterFace || firstFace;
      q += 1;
      double xyz[3];
      for (double& c : xyz)
      {
        if (!ParseDouble(q, lineEnd, c))
        {
          return malformed("a vertex needs three numeric coordinates");
        }
      }
      coords.insert(coords.end(), xyz, xyz + 3);
      // Any further numbers (w, colours) are ignored.
    }
    else if (q + 1 < lineEnd && q[0] == 'f' && IsBlank(q[1]))
    {
      if (!firstFace)
      {
        firstFace = p;
        if (reuse && !reuse->Text.empty() &&
          reuse->NumberOfVertices == static_cast<vtkIdType>(coords.size() / 3) &&
          static_cast<size_t>(end - p) == reuse->Text.size() &&
          std::memcmp(p, reuse->Text.data(), reuse->Text.size()) == 0)
        {
          reusedPolys = reuse->Polys;
          break;
        }
      }
      q += 1;
      vtkIdType corners = 0;
      const auto numberOfVertices = static_cast<long long>(coords.size() / 3);
      while (true)
      {
        while (q < lineEnd && IsBlank(*q))
        {
          ++q;
        }
        if (q >= lineEnd || *q == '#')
        {
          break;
        }
        long long index = 0;
        const auto result = std::from_chars(q, lineEnd, index);
        if (result.ec != std::errc() ||
          (result.ptr < lineEnd && !IsBlank(*result.ptr) && *result.ptr != '/'))
        {
          return malformed("a face corner is not a vertex index");
        }
        q = result.ptr;
        while (q < lineEnd && !IsBlank(*q)) // skip "/vt/vn"
        {
          ++q;
        }
        if (index == 0)
        {
          return malformed("vertex index 0 (OBJ indices start at 1)");
        }
        if (index < 0)
        {
          index += numberOfVertices;
          if (index < 0)
          {
            return malformed("relative vertex index before the first vertex");
          }
        }
        else
        {
          index -= 1;
        }
        connectivity.push_back(static_cast<vtkIdType>(index));
        ++corners;
      }
      if (corners < 3)
      {
        return malformed("a face needs at least three vertices");
      }
      offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
      faceLines.push_back(line);
    }
    p = lineEnd + 1;
  }
  const auto numberOfVertices = static_cast<vtkIdType>(coords.size() / 3);
  if (numberOfVertices == 0)
  {
    return "malformed OBJ file " + Quote(fileName) + ": no vertices ('v' lines)";
  }
  for (size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    for (vtkIdType k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      if (connectivity[k] >= numberOfVertices)
      {
        line = faceLines[f];
        return malformed("vertex index " + std::to_string(connectivity[k] + 1) +
          " is beyond the " + std::to_string(numberOfVertices) + " vertices of the file");
      }
    }
  }

  vtkNew<vtkDoubleArray> pointArray;
  pointArray->SetNumberOfComponents(3);
  pointArray->SetNumberOfTuples(numberOfVertices);
  std::copy(coords.begin(), coords.end(), pointArray->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(pointArray);

  output->Initialize();
  output->SetPoints(points);
  if (reusedPolys)
  {
    output->SetPolys(reusedPolys);
    return std::string();
  }
  vtkNew<vtkIdTypeArray> offsetArray;
  offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivityArray;
  connectivityArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), connectivityArray->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsetArray, connectivityArray);
  output->SetPolys(polys);
  if (capture)
  {
    capture->Text = firstFace && !vertexAfterFace ? std::string(firstFace, end) : std::string();
    capture->NumberOfVertices = numberOfVertices;
    capture->Polys = polys.Get();
  }
  return std::string();
}

/// Splits every polygon with more than three corners into the fan (0,i,i+1).
void FanTriangulate(vtkPolyData* pd)
{
  vtkCellArray* polys = pd->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0 ||
    polys->GetNumberOfConnectivityIds() == 3 * polys->GetNumberOfCells())
  {
    return;
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateEstimate(polys->GetNumberOfCells() * 2, 3);
  vtkIdType n;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, n, ids);
    for (vtkIdType i = 1; i + 1 < n; ++i)
    {
      const vtkIdType tri[3] = { ids[0], ids[i], ids[i + 1] };
      triangles->InsertNextCell(3, tri);
    }
  }
  pd->SetPolys(triangles);
}

bool SameIds(vtkDataArray* a, vtkDataArray* b)
{
  if (a == b)
  {
    return true;
  }
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    return false;
  }
  const vtkIdType n = a->GetNumberOfValues();
  if (a->GetDataType() == b->GetDataType())
  {
    return n == 0 ||
      std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
        static_cast<size_t>(n) * static_cast<size_t>(a->GetDataTypeSize())) == 0;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (a->GetTuple1(i) != b->GetTuple1(i))
    {
      return false;
    }
  }
  return true;
}

bool SameCells(vtkCellArray* a, vtkCellArray* b)
{
  if (a == b)
  {
    return true;
  }
  if (!a || !b)
  {
    return false;
  }
  return a->GetNumberOfCells() == b->GetNumberOfCells() &&
    a->GetNumberOfConnectivityIds() == b->GetNumberOfConnectivityIds() &&
    SameIds(a->GetOffsetsArray(), b->GetOffsetsArray()) &&
    SameIds(a->GetConnectivityArray(), b->GetConnectivityArray());
}

/// Makes `pose` share the cell arrays of `reference` where they are identical and not empty
/// (empty ones are left alone: vtkPolyData returns a static placeholder for a missing array).
void ShareCells(vtkPolyData* pose, vtkPolyData* reference)
{
  auto shareable = [](vtkCellArray* mine, vtkCellArray* theirs) {
    return mine != theirs && theirs->GetNumberOfCells() > 0 && SameCells(mine, theirs);
  };
  if (shareable(pose->GetPolys(), reference->GetPolys()))
  {
    pose->SetPolys(reference->GetPolys());
  }
  if (shareable(pose->GetVerts(), reference->GetVerts()))
  {
    pose->SetVerts(reference->GetVerts());
  }
  if (shareable(pose->GetLines(), reference->GetLines()))
  {
    pose->SetLines(reference->GetLines());
  }
  if (shareable(pose->GetStrips(), reference->GetStrips()))
  {
    pose->SetStrips(reference->GetStrips());
  }
}

/// True for a mesh with points but no cells at all: a frame written without its connectivity
/// (vtkAnimSegSeriesWriter with WriteFrameCells off), which takes the rest pose's.
bool HasPointsOnly(vtkPolyData* mesh)
{
  return mesh->GetNumberOfPoints() > 0 && mesh->GetNumberOfCells() == 0;
}

/// Gives a frame without cells the cell arrays of `rest` (shared, not copied).
void TakeCellsOf(vtkPolyData* pose, vtkPolyData* rest)
{
  pose->SetPolys(rest->GetPolys());
  pose->SetVerts(rest->GetVerts());
  pose->SetLines(rest->GetLines());
  pose->SetStrips(rest->GetStrips());
}

/// Makes `pose` block `block` of `output`: its time and file in its field data, its file's name
/// as the block name.
void SetPoseBlock(vtkMultiBlockDataSet* output, unsigned int block, vtkPolyData* pose,
  const std::string& file, double time)
{
  vtkAnimSegPoseSeries::SetPoseTime(pose, time);
  vtkAnimSegPoseSeries::SetPoseFileName(pose, file);
  output->SetBlock(block, pose);
  output->GetMetaData(block)->Set(
    vtkCompositeDataSet::NAME(), fs::path(file).filename().string().c_str());
}

/// A DataSet of a .pvd: its time, its place in the file and its path.
struct PVDEntry
{
  double Time;
  size_t Order;
  std::string File;
};

/// Reads the DataSet element `ds` (number `entry.Order`) of `pvdFile`: its file (relative to
/// `folder`), its timestep (a finite number; `hasTime` when given) and its part (0: multi-part
/// collections are not supported, and dropping the other parts would change the animation).
std::string ReadPVDEntry(vtkXMLDataElement* ds, const std::string& pvdFile,
  const fs::path& folder, PVDEntry& entry, bool& hasTime)
{
  const char* file = ds->GetAttribute("file");
  if (!file || !*file)
  {
    return "malformed .pvd file " + Quote(pvdFile) + ": DataSet " +
      std::to_string(entry.Order) + " has no 'file' attribute";
  }
  const fs::path filePath(file);
  entry.File =
    (filePath.is_absolute() ? filePath : (folder / filePath)).lexically_normal().string();
  const char* t = ds->GetAttribute("timestep");
  hasTime = t != nullptr;
  if (t)
  {
    const char* end = t + std::strlen(t);
    const char* b = t;
    while (b < end && IsBlank(*b))
    {
      ++b;
    }
    if (!ParseDouble(b, end, entry.Time) || !std::isfinite(entry.Time))
    {
      return "malformed .pvd file " + Quote(pvdFile) + ": timestep '" + t + "' of " +
        Quote(file) + " is not a finite number";
    }
  }
  if (const char* part = ds->GetAttribute("part"))
  {
    const char* end = part + std::strlen(part);
    long long partNumber = 0;
    if (std::from_chars(part, end, partNumber).ec != std::errc())
    {
      return "malformed .pvd file " + Quote(pvdFile) + ": part '" + part + "' of " +
        Quote(file) + " is not an integer";
    }
    if (partNumber != 0)
    {
      return ".pvd file " + Quote(pvdFile) + ": " + Quote(file) + " is part " + part +
        " of its timestep, and multi-part .pvd files are not supported (one pose per "
        "timestep, part 0)";
    }
  }
  return std::string();
}

/// Reads a .pvd: the pose files (one per timestep, part 0) ordered by timestep, and their times.
std::string ReadPVD(
  const std::string& pvdFile, std::vector<std::string>& files, std::vector<double>& times)
{
  {
    std::ifstream probe(pvdFile, std::ios::binary);
    if (!probe)
    {
      return "cannot open .pvd file " + Quote(pvdFile);
    }
  }
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<ErrorCollector> errors;
  Observe(parser, errors);
  parser->SetFileName(pvdFile.c_str());
  if (!parser->Parse() || errors->HasError || !parser->GetRootElement())
  {
    return "malformed .pvd file " + Quote(pvdFile) + ": not valid XML" +
      (errors->Message.empty() ? std::string() : " (" + errors->Message + ")");
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* type = root->GetAttribute("type");
  if (std::strcmp(root->GetName(), "VTKFile") != 0 || !type ||
    std::strcmp(type, "Collection") != 0)
  {
    return "malformed .pvd file " + Quote(pvdFile) +
      ": the root element is not <VTKFile type=\"Collection\">";
  }
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection)
  {
    return "malformed .pvd file " + Quote(pvdFile) + ": no <Collection> element";
  }
  std::vector<PVDEntry> entries;
  int withTime = 0;
  const fs::path folder = fs::path(pvdFile).parent_path();
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* ds = collection->GetNestedElement(i);
    if (std::strcmp(ds->GetName(), "DataSet") != 0)
    {
      continue;
    }
    PVDEntry entry{ 0.0, entries.size(), std::string() };
    bool hasTime = false;
    const std::string fault = ReadPVDEntry(ds, pvdFile, folder, entry, hasTime);
    if (!fault.empty())
    {
      return fault;
    }
    withTime += hasTime ? 1 : 0;
    entries.push_back(entry);
  }
  if (entries.empty())
  {
    return ".pvd file " + Quote(pvdFile) + " lists no DataSet";
  }
  if (withTime != 0 && withTime != static_cast<int>(entries.size()))
  {
    return "malformed .pvd file " + Quote(pvdFile) +
      ": some DataSets have a 'timestep' attribute and others do not";
  }
  if (withTime == 0)
  {
    for (PVDEntry& e : entries)
    {
      e.Time = static_cast<double>(e.Order);
    }
  }
  // Order by time (stable: file order for equal times); one pose per time.
  std::stable_sort(entries.begin(), entries.end(),
    [](const PVDEntry& a, const PVDEntry& b) { return a.Time < b.Time; });
  files.clear();
  times.clear();
  for (size_t i = 0; i < entries.size(); ++i)
  {
    if (i > 0 && entries[i].Time == entries[i - 1].Time)
    {
      return "malformed .pvd file " + Quote(pvdFile) + ": " + Quote(entries[i - 1].File) +
        " and " + Quote(entries[i].File) + " have the same timestep";
    }
    files.push_back(entries[i].File);
    times.push_back(entries[i].Time);
  }
  return std::string();
}

/// The `rest.<ext>` file in `folder`, "" when none; `preferredExt` wins when present.
std::string FindRestFile(const fs::path& folder, const std::string& preferredExt)
{
  std::error_code ec;
  std::vector<std::string> candidates(std::size(kSupportedExtensions));
  std::string preferred;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
  {
    const fs::path& p = it->path();
    const std::string ext = ToLower(p.extension().string());
    if (ToLower(p.stem().string()) != "rest" || !IsSupportedExtension(ext) ||
      !it->is_regular_file(ec))
    {
      continue;
    }
    for (size_t k = 0; k < std::size(kSupportedExtensions); ++k)
    {
      if (ext == kSupportedExtensions[k])
      {
        candidates[k] = p.string();
      }
    }
    if (ext == preferredExt)
    {
      preferred = p.string();
    }
  }
  if (!preferred.empty())
  {
    return preferred;
  }
  for (const std::string& c : candidates)
  {
    if (!c.empty())
    {
      return c;
    }
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkAnimSegSequenceReader::vtkAnimSegSequenceReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkAnimSegSequenceReader::~vtkAnimSegSequenceReader() = default;

//------------------------------------------------------------------------------
void vtkAnimSegSequenceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "RestPoseFileName: " << this->RestPoseFileName << "\n";
  os << indent << "UseFirstFrameAsRest: " << this->UseFirstFrameAsRest << "\n";
  os << indent << "FirstFrame: " << this->FirstFrame << "\n";
  os << indent << "LastFrame: " << this->LastFrame << "\n";
  os << indent << "Stride: " << this->Stride << "\n";
  os << indent << "TriangulatePolygons: " << this->TriangulatePolygons << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "StreamPoses: " << this->StreamPoses << "\n";
  os << indent << "RestPoseSource: " << this->RestPoseSource << "\n";
}

//------------------------------------------------------------------------------
int vtkAnimSegSequenceReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkMultiBlockDataSet" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkMultiBlockDataSet* vtkAnimSegSequenceReader::GetSeriesOutput()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkAnimSegSequenceReader::GetRestPoseOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

const char* vtkAnimSegSequenceReader::GetSelectedFrameFileName(int i)
{
  return (i >= 0 && i < static_cast<int>(this->SelectedFiles.size()))
    ? this->SelectedFiles[i].c_str()
    : nullptr;
}

double vtkAnimSegSequenceReader::GetSelectedFrameTime(int i)
{
  return (i >= 0 && i < static_cast<int>(this->SelectedTimes.size())) ? this->SelectedTimes[i]
                                                                       : 0.0;
}

//------------------------------------------------------------------------------
bool vtkAnimSegSequenceReader::NaturalLess(const std::string& a, const std::string& b)
{
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
  {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db)
    {
      size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei])))
      {
        ++ei;
      }
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej])))
      {
        ++ej;
      }
      // Compare the digit runs by value: skip leading zeros, then length, then digits.
      size_t si = i, sj = j;
      while (si + 1 < ei && a[si] == '0')
      {
        ++si;
      }
      while (sj + 1 < ej && b[sj] == '0')
      {
        ++sj;
      }
      if (ei - si != ej - sj)
      {
        return ei - si < ej - sj;
      }
      const int c = a.compare(si, ei - si, b, sj, ej - sj);
      if (c != 0)
      {
        return c < 0;
      }
      i = ei;
      j = ej;
    }
    else
    {
      if (a[i] != b[j])
      {
        return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      }
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j))
  {
    return (a.size() - i) < (b.size() - j);
  }
  return a < b;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSequenceReader::ListFrameFiles(const std::string& path,
  std::vector<std::string>& files, std::vector<double>* times, std::string* restFile)
{
  files.clear();
  std::vector<double> localTimes;
  std::string rest;
  if (path.empty())
  {
    return "no file name given (a folder of frames or a .pvd file)";
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
  {
    return Quote(path) + " does not exist";
  }

  std::string pvdFile;
  if (fs::is_directory(status))
  {
    std::vector<std::string> pvds;
    std::vector<std::string> frames;
    std::vector<std::string> extensions;
    fs::directory_iterator it(path, ec);
    if (ec)
    {
      return "cannot list folder " + Quote(path) + ": " + ec.message();
    }
    for (fs::directory_iterator end; it != end; it.increment(ec))
    {
      if (ec)
      {
        return "cannot list folder " + Quote(path) + ": " + ec.message();
      }
      const fs::path& p = it->path();
      const std::string name = p.filename().string();
      std::error_code fileEc;
      if (name.empty() || name[0] == '.' || !it->is_regular_file(fileEc))
      {
        continue;
      }
      const std::string ext = ToLower(p.extension().string());
      if (ext == ".pvd")
      {
        pvds.push_back(p.string());
      }
      else if (IsSupportedExtension(ext) && ToLower(p.stem().string()) != "rest")
      {
        frames.push_back(name);
        if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
        {
          extensions.push_back(ext);
        }
      }
    }
    if (pvds.size() > 1)
    {
      std::sort(pvds.begin(), pvds.end());
      std::string list;
      for (const std::string& p : pvds)
      {
        list += (list.empty() ? "" : ", ") + Quote(fs::path(p).filename().string());
      }
      return "folder " + Quote(path) + " holds several .pvd files (" + list +
        "); name the one to read";
    }
    if (pvds.size() == 1)
    {
      pvdFile = pvds[0];
    }
    else
    {
      if (frames.empty())
      {
        return "folder " + Quote(path) +
          " holds no frame files (.obj, .ply, .stl, .vtp, .vtk) and no .pvd file";
      }
      if (extensions.size() > 1)
      {
        std::sort(extensions.begin(), extensions.end());
        std::string list;
        for (const std::string& e : extensions)
        {
          list += (list.empty() ? "" : ", ") + e;
        }
        return "folder " + Quote(path) + " holds frames of several formats (" + list +
          "); keep one format per folder";
      }
      std::sort(frames.begin(), frames.end(), NaturalLess);
      for (size_t i = 0; i < frames.size(); ++i)
      {
        files.push_back((fs::path(path) / frames[i]).string());
        localTimes.push_back(static_cast<double>(i));
      }
      rest = FindRestFile(path, extensions[0]);
    }
  }
  else if (LowerExtension(path) == ".pvd")
  {
    pvdFile = path;
  }
  else
  {
    return Quote(path) + " is neither a folder of frames nor a .pvd file";
  }

  if (!pvdFile.empty())
  {
    const std::string error = ReadPVD(pvdFile, files, localTimes);
    if (!error.empty())
    {
      files.clear();
      return error;
    }
    const std::string frameExt = LowerExtension(files[0]);
    rest = FindRestFile(fs::path(pvdFile).parent_path().empty()
        ? fs::path(".")
        : fs::path(pvdFile).parent_path(),
      frameExt);
    if (rest.empty())
    {
      const fs::path frameFolder = fs::path(files[0]).parent_path();
      rest = FindRestFile(frameFolder.empty() ? fs::path(".") : frameFolder, frameExt);
    }
    // A rest file is never a frame, even when the .pvd lists it.
    if (!rest.empty())
    {
      for (size_t i = 0; i < files.size(); ++i)
      {
        std::error_code eq;
        if (fs::equivalent(files[i], rest, eq))
        {
          files.erase(files.begin() + static_cast<std::ptrdiff_t>(i));
          localTimes.erase(localTimes.begin() + static_cast<std::ptrdiff_t>(i));
          break;
        }
      }
      if (files.empty())
      {
        return ".pvd file " + Quote(pvdFile) + " lists only the rest pose " + Quote(rest);
      }
    }
  }
  if (times)
  {
    *times = localTimes;
  }
  if (restFile)
  {
    *restFile = rest;
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkAnimSegSequenceReader::ListFrameFiles(const char* path, vtkStringArray* files)
{
  if (!files)
  {
    return false;
  }
  files->Initialize();
  std::vector<std::string> list;
  const std::string error = ListFrameFiles(path ? std::string(path) : std::string(), list);
  if (!error.empty())
  {
    files->InsertNextValue("ERROR: " + error);
    return false;
  }
  for (const std::string& f : list)
  {
    files->InsertNextValue(f);
  }
  return true;
}

namespace
{
/// Makes `errors` collect the messages of the objects a VTK XML reader reads the data with once
/// it has parsed the markup (the XML elements, the decompressor), which would otherwise be shown
/// without the file's name.
void ObserveXMLInternals(vtkXMLReader* reader, ErrorCollector* errors)
{
  vtkXMLDataParser* parser = reader->GetXMLParser();
  if (!parser)
  {
    return;
  }
  if (parser->GetCompressor())
  {
    Observe(parser->GetCompressor(), errors);
  }
  std::vector<vtkXMLDataElement*> pending{ parser->GetRootElement() };
  while (!pending.empty())
  {
    vtkXMLDataElement* element = pending.back();
    pending.pop_back();
    if (element)
    {
      Observe(element, errors);
      for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
      {
        pending.push_back(element->GetNestedElement(i));
      }
    }
  }
}

/// Runs `reader` (a VTK reader of `fileName`) into `output`; "" or the error naming the file.
/// The messages of the reader and of the objects it reads with are collected rather than shown;
/// an exception (a failed allocation) is a failure too.
std::string RunVTKReader(vtkAlgorithm* reader, const std::string& fileName, vtkPolyData* output)
{
  vtkNew<ErrorCollector> errors;
  Observe(reader, errors);
  Observe(reader->GetExecutive(), errors);
  auto* xml = vtkXMLReader::SafeDownCast(reader);
  if (xml)
  {
    xml->SetReaderErrorObserver(errors);
    xml->SetParserErrorObserver(errors);
  }
  int ok = 0;
  try
  {
    ok = reader->GetExecutive()->UpdateInformation();
    if (ok && xml)
    {
      ObserveXMLInternals(xml, errors);
    }
    ok = ok && reader->GetExecutive()->Update();
  }
  catch (const std::bad_alloc&)
  {
    return "cannot read " + Quote(fileName) + ": out of memory (a corrupted count in the file?)";
  }
  catch (const std::exception& exception)
  {
    return "cannot read " + Quote(fileName) + ": " + exception.what();
  }
  // The executive's status and the reader's error code too: error events are not emitted
  // when the application turned vtkObject::GlobalWarningDisplay off.
  vtkPolyData* result = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!ok || errors->HasError || !result || reader->GetErrorCode() != vtkErrorCode::NoError)
  {
    return "cannot read " + Quote(fileName) + ": " +
      (errors->Message.empty() ? std::string("VTK's reader failed (a malformed file?)")
                               : errors->Message);
  }
  output->ShallowCopy(result);
  return std::string();
}

/// A legacy VTK reader of `fileName` reading every attribute, or null when the file does not
/// hold POLYDATA.
vtkSmartPointer<vtkPolyDataReader> MakeLegacyReader(const std::string& fileName)
{
  auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
  legacy->SetFileName(fileName.c_str());
  legacy->ReadAllScalarsOn();
  legacy->ReadAllVectorsOn();
  legacy->ReadAllNormalsOn();
  legacy->ReadAllTensorsOn();
  legacy->ReadAllColorScalarsOn();
  legacy->ReadAllTCoordsOn();
  legacy->ReadAllFieldsOn();
  vtkNew<ErrorCollector> probeErrors;
  Observe(legacy, probeErrors);
  const bool isPolyData = legacy->IsFilePolyData() != 0;
  legacy->RemoveAllObservers();
  return isPolyData ? legacy : nullptr;
}

/// Reads an STL, VTP or legacy VTK file with VTK's reader: the header's counts are checked
/// against the file before the reader sees it, and what it read afterwards.
std::string ReadWithVTK(const std::string& fileName, const std::string& ext, vtkPolyData* output)
{
  std::string contents;
  if (!ReadWholeFile(fileName, contents))
  {
    return "cannot open file " + Quote(fileName);
  }
  AnimSegFileChecks::DeclaredCounts declared;
  std::string fault, format;
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".stl")
  {
    format = "STL";
    fault = AnimSegFileChecks::CheckSTLBeforeReading(fileName, contents);
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(fileName.c_str());
    stl->MergingOn(); // STL has no shared vertices: merge exactly coincident corners
    reader = stl;
  }
  else if (ext == ".vtp")
  {
    format = "VTP";
    fault = AnimSegFileChecks::CheckVTPBeforeReading(fileName, contents);
    auto vtp = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    vtp->SetFileName(fileName.c_str());
    reader = vtp;
  }
  else
  {
    format = "VTK";
    reader = MakeLegacyReader(fileName);
    fault = reader ? AnimSegFileChecks::CheckLegacyVTKBeforeReading(fileName, contents, declared)
                   : "malformed VTK file " + Quote(fileName) + ": not a legacy VTK POLYDATA file";
  }
  contents = std::string(); // freed before VTK's reader reads the file again
  if (fault.empty())
  {
    fault = RunVTKReader(reader, fileName, output);
  }
  return fault.empty() ? AnimSegFileChecks::CheckReadMesh(fileName, format, output, declared)
                       : fault;
}

/// ReadMeshFile, with the faces of a reference OBJ file to reuse and this file's faces to capture
/// (ReadOBJ; both may be null, and are ignored for other formats).
std::string ReadMesh(const std::string& fileName, vtkPolyData* output, bool triangulatePolygons,
  const OBJFaces* reuse, OBJFaces* capture)
{
  const std::string ext = LowerExtension(fileName);
  if (!IsSupportedExtension(ext))
  {
    return "unsupported file type " + Quote(fileName) +
      " (supported: .obj, .ply, .stl, .vtp, .vtk)";
  }
  std::error_code ec;
  if (!fs::exists(fileName, ec))
  {
    return "file " + Quote(fileName) + " does not exist";
  }
  if (!fs::is_regular_file(fileName, ec))
  {
    return Quote(fileName) + " is not a regular file";
  }
  std::string error;
  // Frames are read on worker threads, where an exception (a failed allocation) would end the
  // process: it is this file's error instead.
  try
  {
    if (ext == ".obj")
    {
      error = ReadOBJ(fileName, output, reuse, capture);
    }
    else if (ext == ".ply")
    {
      // Our own parser: VTK 9.1's vtkPLYReader crashes on truncated or corrupted files.
      error = AnimSegPLYReader::ReadPLYFile(fileName, output);
      error = error.empty() ? AnimSegFileChecks::CheckReadMesh(
                                fileName, "PLY", output, AnimSegFileChecks::DeclaredCounts())
                            : error;
    }
    else
    {
      error = ReadWithVTK(fileName, ext, output);
    }
  }
  catch (const std::exception& exception)
  {
    error = "cannot read " + Quote(fileName) + ": " + exception.what();
  }
  if (error.empty() && output->GetNumberOfPoints() == 0)
  {
    error = "malformed file " + Quote(fileName) + ": no points";
  }
  if (!error.empty())
  {
    output->Initialize();
    return error;
  }
  if (triangulatePolygons)
  {
    FanTriangulate(output);
  }
  return std::string();
}

} // namespace

//------------------------------------------------------------------------------
std::string vtkAnimSegSequenceReader::ReadMeshFile(
  const std::string& fileName, vtkPolyData* output, bool triangulatePolygons)
{
  return ReadMesh(fileName, output, triangulatePolygons, nullptr, nullptr);
}

//------------------------------------------------------------------------------
bool vtkAnimSegSequenceReader::SelectFrames()
{
  this->SelectedFiles.clear();
  this->SelectedTimes.clear();
  this->ConventionRestFile.clear();
  std::vector<std::string> files;
  std::vector<double> times;
  const std::string error = ListFrameFiles(this->FileName, files, &times, &this->ConventionRestFile);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return false;
  }
  const int count = static_cast<int>(files.size());
  if (this->FirstFrame >= count)
  {
    vtkErrorMacro(<< "FirstFrame " << this->FirstFrame << " is past the last frame (index "
                  << count - 1 << ") of " << Quote(this->FileName));
    return false;
  }
  const int last = (this->LastFrame < 0 || this->LastFrame >= count) ? count - 1 : this->LastFrame;
  if (last < this->FirstFrame)
  {
    vtkErrorMacro(<< "LastFrame " << this->LastFrame << " is before FirstFrame "
                  << this->FirstFrame << " (reading " << Quote(this->FileName) << ")");
    return false;
  }
  for (int i = this->FirstFrame; i <= last; i += this->Stride)
  {
    this->SelectedFiles.push_back(files[i]);
    this->SelectedTimes.push_back(times[i]);
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkAnimSegSequenceReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (!this->SelectFrames())
  {
    return 0;
  }
  if (this->StreamPoses)
  {
    vtkAnimSegPoseStreaming::AdvertisePoses(outInfo, this->SelectedTimes);
  }
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSequenceReader::RestFileToRead() const
{
  if (!this->RestPoseFileName.empty())
  {
    return this->RestPoseFileName;
  }
  return this->UseFirstFrameAsRest ? std::string() : this->ConventionRestFile;
}

//------------------------------------------------------------------------------
int vtkAnimSegSequenceReader::RequestStreamedPose(
  vtkInformation* outInfo, vtkMultiBlockDataSet* output, vtkPolyData* restOutput)
{
  const std::string restFile = this->RestFileToRead();
  const int index = vtkAnimSegPoseStreaming::GetRequestedPose(outInfo, this->SelectedTimes);
  const std::string& frameFile = this->SelectedFiles[static_cast<size_t>(index)];

  // The rest pose is read once per configuration, not once per pose.
  const std::string restKey = restFile.empty() ? "first frame " + this->SelectedFiles.front() : restFile;
  if (!this->StreamedRest || this->StreamedRestKey != restKey ||
    this->StreamedRestTime < this->GetMTime())
  {
    vtkNew<vtkPolyData> rest;
    const std::string error = ReadMeshFile(
      restFile.empty() ? this->SelectedFiles.front() : restFile, rest, this->TriangulatePolygons);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    if (restFile.empty() && HasPointsOnly(rest))
    {
      vtkErrorMacro(<< "frame " << Quote(this->SelectedFiles.front())
                    << " has no cells and there is no rest file to take them from");
      return 0;
    }
    vtkAnimSegPoseSeries::SetPoseFileName(rest, restFile.empty() ? this->SelectedFiles.front() : restFile);
    this->StreamedRest = rest;
    this->StreamedRestKey = restKey;
    this->StreamedRestTime = this->GetMTime();
  }
  this->RestPoseSource = restFile.empty() ? "first frame" : restFile;

  vtkNew<vtkPolyData> pose;
  const std::string error = ReadMeshFile(frameFile, pose, this->TriangulatePolygons);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (HasPointsOnly(pose))
  {
    if (restFile.empty())
    {
      vtkErrorMacro(<< "frame " << Quote(frameFile)
                    << " has no cells and there is no rest file to take them from");
      return 0;
    }
    TakeCellsOf(pose, this->StreamedRest);
  }
  ShareCells(pose, this->StreamedRest);
  output->Initialize();
  output->SetNumberOfBlocks(1);
  SetPoseBlock(output, 0, pose, frameFile, this->SelectedTimes[static_cast<size_t>(index)]);
  output->GetInformation()->Set(
    vtkDataObject::DATA_TIME_STEP(), this->SelectedTimes[static_cast<size_t>(index)]);

  restOutput->ShallowCopy(this->StreamedRest);
  restOutput->GetFieldData()->RemoveArray(vtkAnimSegPoseSeries::TimeArrayName());
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegSequenceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->RestPoseSource.clear();
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkPolyData* restOutput = vtkPolyData::GetData(outputVector, 1);
  if (!output || !restOutput)
  {
    vtkErrorMacro(<< "the reader's outputs are missing");
    return 0;
  }
  if (!this->SelectFrames())
  {
    return 0;
  }

  if (this->StreamPoses)
  {
    return this->RequestStreamedPose(outputVector->GetInformationObject(0), output, restOutput);
  }
  this->StreamedRest = nullptr;

  // Jobs: every selected frame, then the rest file when there is one to read.
  const std::string restFile = this->RestFileToRead();
  std::vector<std::string> jobs = this->SelectedFiles;
  if (!restFile.empty())
  {
    jobs.push_back(restFile);
  }
  const size_t count = jobs.size();
  std::vector<vtkSmartPointer<vtkPolyData>> meshes(count);
  std::vector<std::string> errors(count);
  for (auto& m : meshes)
  {
    m = vtkSmartPointer<vtkPolyData>::New();
  }

  // The first frame on this thread (it initializes VTK's lazy singletons and is the reference
  // whose cell arrays identical frames share, and whose OBJ face lines they need not parse
  // again), then the others in parallel.
  vtkOutputWindow::GetInstance();
  OBJFaces firstFrameFaces;
  errors[0] = ReadMesh(jobs[0], meshes[0], this->TriangulatePolygons, nullptr, &firstFrameFaces);
  if (!errors[0].empty())
  {
    vtkErrorMacro(<< errors[0]);
    return 0;
  }
  this->UpdateProgress(1.0 / static_cast<double>(count));
  vtkPolyData* reference = meshes[0];
  const bool triangulate = this->TriangulatePolygons;
  std::atomic<size_t> next(1);
  std::atomic<size_t> done(1);
  auto work = [&](bool reportProgress) {
    for (size_t i = next++; i < count; i = next++)
    {
      errors[i] = ReadMesh(jobs[i], meshes[i], triangulate, &firstFrameFaces, nullptr);
      if (errors[i].empty())
      {
        ShareCells(meshes[i], reference);
      }
      const size_t finished = ++done;
      if (reportProgress)
      {
        this->UpdateProgress(static_cast<double>(finished) / static_cast<double>(count));
      }
    }
  };
  const int threads = std::max(1,
    std::min(animseg::ResolveThreadCount(this->NumberOfThreads), static_cast<int>(count - 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(work, false);
  }
  work(true);
  for (std::thread& t : pool)
  {
    t.join();
  }
  for (size_t i = 0; i < count; ++i)
  {
    if (!errors[i].empty())
    {
      vtkErrorMacro(<< errors[i]);
      return 0;
    }
  }

  const size_t numberOfFrames = this->SelectedFiles.size();
  for (size_t i = 0; i < numberOfFrames; ++i)
  {
    if (HasPointsOnly(meshes[i]))
    {
      if (restFile.empty())
      {
        vtkErrorMacro(<< "frame " << Quote(this->SelectedFiles[i])
                      << " has no cells and there is no rest file to take them from");
        return 0;
      }
      TakeCellsOf(meshes[i], meshes[count - 1]);
    }
  }
  output->Initialize();
  output->SetNumberOfBlocks(static_cast<unsigned int>(numberOfFrames));
  for (size_t i = 0; i < numberOfFrames; ++i)
  {
    SetPoseBlock(output, static_cast<unsigned int>(i), meshes[i], this->SelectedFiles[i],
      this->SelectedTimes[i]);
  }

  vtkNew<vtkPolyData> rest;
  if (!restFile.empty())
  {
    rest->ShallowCopy(meshes[count - 1]);
    vtkAnimSegPoseSeries::SetPoseFileName(rest, restFile);
    this->RestPoseSource = restFile;
  }
  else
  {
    rest->DeepCopy(reference);
    ShareCells(rest, reference);
    this->RestPoseSource = "first frame";
  }
  rest->GetFieldData()->RemoveArray(vtkAnimSegPoseSeries::TimeArrayName());
  restOutput->ShallowCopy(rest);
  return 1;
}
