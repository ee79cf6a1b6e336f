/**
 * @class   vtkAnimSegSequenceReader
 * @brief   Reads a mesh animation: a folder of frame files or a ParaView .pvd collection.
 *
 * Output port 0 is the pose series: a vtkMultiBlockDataSet with one vtkPolyData block per
 * frame, in order; each block is named after its file (base name), and each pose carries its
 * time value and source path in its field data (vtkAnimSegPoseSeries::SetPoseTime /
 * SetPoseFileName). Output port 1 is the rest pose (a vtkPolyData).
 *
 * What FileName may name:
 * - a folder of frames: the regular files ending in .obj, .ply, .stl, .vtp or .vtk
 *   (case-insensitive; hidden files skipped), all of one format, ordered by natural numeric
 *   sort ("2.obj" before "10.obj"; see NaturalLess()). A folder that holds a `.pvd` file is read
 *   through that .pvd instead (exactly one .pvd is allowed), so that a folder written by
 *   vtkAnimSegSeriesWriter reads back as written.
 * - a `.pvd` collection: the DataSet entries of its Collection, ordered by their `timestep`
 *   attribute (finite numbers, one entry per timestep; without any timestep the file order and
 *   times 0,1,2..). Relative `file` paths are relative to the .pvd's folder. Multi-part .pvd
 *   files are not supported: a `part` other than 0 is an error.
 *
 * Rest pose (port 1), in this order of precedence:
 * 1. RestPoseFileName, when set: that file (it is not a frame).
 * 2. UseFirstFrameAsRest on: a copy of the first frame read (after range and stride).
 * 3. A file named `rest.<ext>` (ext one of the supported ones, case-insensitive) beside the
 *    frames — in the folder read, or for a .pvd in the .pvd's folder, else in the folder of its
 *    first frame. Such a file is never a frame. With several, the one with the frames' extension
 *    wins, else the first in the order obj, ply, stl, vtp, vtk.
 * 4. Otherwise a (deep) copy of the first frame read.
 * GetRestPoseSource() tells which: the rest file's path, or "first frame".
 *
 * Frame selection: FirstFrame..LastFrame (indices into the full ordered list, LastFrame -1 or
 * beyond the end = the last frame) every Stride frames. Time values are the .pvd timesteps,
 * else the frame index in the full list (so that a stride keeps meaningful times).
 *
 * Vertex order is the file's: OBJ files are read by an exact parser of this class (only
 * `v` and `f` statements are used, `f a/b/c` takes the vertex index, negative indices are
 * relative; `vt`, `vn`, `l`, `p`, groups and materials are ignored; points are kept in double
 * precision), because vtkOBJReader stores float32 and duplicates vertices whose texture or normal
 * indices differ. PLY files are read by a bounds-checked parser of this module (the vertex
 * element's x, y, z and the face element's vertex_indices; other properties are not read), because
 * VTK 9.1's vtkPLYReader crashes on truncated or corrupted files. VTP (vtkXMLPolyDataReader) and
 * legacy VTK (vtkPolyDataReader, which must hold POLYDATA) keep the file's points and arrays.
 * Nothing is welded, with one
 * exception: STL stores no shared vertices, so vtkSTLReader merges exactly coincident corners (in
 * first-occurrence order), which is the only way an STL file describes a connected mesh.
 * Non-triangle polygons are kept as they are (pose-series validation rejects them with a message)
 * unless TriangulatePolygons is on, which splits each polygon into a fan (0,i,i+1), the same for
 * every frame so that connectivity stays identical across frames.
 *
 * When a frame's cells are identical to the first frame's, the frame shares the first frame's
 * vtkCellArray objects (and the rest pose too), which saves memory and makes structural validation
 * O(1) per pose.
 *
 * A frame file without any cell (points and arrays only, as vtkAnimSegSeriesWriter writes them
 * with WriteFrameCells off) takes the rest file's cells; without a rest file that is an error.
 *
 * Frames are read in parallel, one reader object per file, with NumberOfThreads threads; the
 * result does not depend on the thread count.
 *
 * Streaming (StreamPoses on, see vtkAnimSegPoseStreaming): the reader advertises one time step
 * per selected frame on port 0 and each update reads only the frame requested by
 * UPDATE_TIME_STEP, giving a series of that one pose (the first frame when no time is
 * requested); the rest pose is read once and kept while the reader is unchanged. Memory is then
 * that of one frame and the rest pose, whatever the number of frames.
 *
 * Every file is validated before its contents are trusted: the counts a header declares are
 * checked against the file's size before VTK's reader sees it, a file cut short is reported as
 * truncated, and every cell's point ids must be in range (see AnimSegFileChecks.h).
 *
 * Errors (a missing path, an empty folder or .pvd, a folder of mixed formats, a malformed .pvd,
 * a missing, unreadable, truncated or malformed frame or rest file, a frame range out of bounds)
 * are reported with vtkErrorMacro naming the file, and the request fails.
 */
#ifndef vtkAnimSegSequenceReader_h
#define vtkAnimSegSequenceReader_h

#include "AnimSegIOModule.h"
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkWrappingHints.h"

#include <string>
#include <vector>

class vtkMultiBlockDataSet;
class vtkPolyData;
class vtkStringArray;

class ANIMSEGIO_EXPORT vtkAnimSegSequenceReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkAnimSegSequenceReader* New();
  vtkTypeMacro(vtkAnimSegSequenceReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The folder of frames or the .pvd file to read. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// A file to read as the rest pose, overriding the `rest.<ext>` convention and
  /// UseFirstFrameAsRest. Default: empty (none).
  vtkSetStdStringFromCharMacro(RestPoseFileName);
  vtkGetCharFromStdStringMacro(RestPoseFileName);
  ///@}

  ///@{
  /// Use a copy of the first frame read as the rest pose even when a `rest.<ext>` file exists.
  /// Ignored when RestPoseFileName is set. Default: off.
  vtkSetMacro(UseFirstFrameAsRest, bool);
  vtkGetMacro(UseFirstFrameAsRest, bool);
  vtkBooleanMacro(UseFirstFrameAsRest, bool);
  ///@}

  ///@{
  /// First frame to read (index into the ordered list of all frames). Default: 0.
  vtkSetClampMacro(FirstFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(FirstFrame, int);
  ///@}

  ///@{
  /// Last frame to read (inclusive); -1 or any index past the end means the last frame.
  /// Default: -1.
  vtkSetClampMacro(LastFrame, int, -1, VTK_INT_MAX);
  vtkGetMacro(LastFrame, int);
  ///@}

  ///@{
  /// Read every Stride-th frame from FirstFrame. Default: 1.
  vtkSetClampMacro(Stride, int, 1, VTK_INT_MAX);
  vtkGetMacro(Stride, int);
  ///@}

  ///@{
  /// Split every polygon with more than three corners into a triangle fan (0,i,i+1), the same
  /// in every frame. Default: off (polygons are left as they are).
  vtkSetMacro(TriangulatePolygons, bool);
  vtkGetMacro(TriangulatePolygons, bool);
  vtkBooleanMacro(TriangulatePolygons, bool);
  ///@}

  ///@{
  /// Number of threads reading frames; 0 (the default) uses the library-wide default
  /// (animseg::SetNumberOfThreads), which defaults to all cores.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Read one pose per request instead of the whole series (see the class description).
  /// Default: off.
  vtkSetMacro(StreamPoses, bool);
  vtkGetMacro(StreamPoses, bool);
  vtkBooleanMacro(StreamPoses, bool);
  ///@}

  ///@{
  /// The outputs after an update: the pose series (port 0) and the rest pose (port 1).
  vtkMultiBlockDataSet* GetSeriesOutput();
  vtkPolyData* GetRestPoseOutput();
  ///@}

  /// After an update: the rest file that was read, or "first frame" when the rest pose is a copy
  /// of the first frame read. Empty before the first successful update.
  const char* GetRestPoseSource() { return this->RestPoseSource.c_str(); }

  ///@{
  /// After UpdateInformation(): the frames that will be read (after range and stride), their
  /// paths and time values.
  int GetNumberOfSelectedFrames() { return static_cast<int>(this->SelectedFiles.size()); }
  const char* GetSelectedFrameFileName(int i);
  double GetSelectedFrameTime(int i);
  ///@}

  /**
   * Lists what `path` (a folder or a .pvd) would read, before any frame range: the frame files in
   * order, their time values and the `rest.<ext>` file found by the convention ("" when none).
   * Returns "" on success, else one error message naming the path (C++ only).
   */
  VTK_WRAPEXCLUDE static std::string ListFrameFiles(const std::string& path,
    std::vector<std::string>& files, std::vector<double>* times = nullptr,
    std::string* restFile = nullptr);

  /**
   * Wrappable form of ListFrameFiles: fills `files` with the frame paths in order and returns
   * true, or returns false (the error is then in `files`' single value "ERROR: ...").
   */
  static bool ListFrameFiles(const char* path, vtkStringArray* files);

  /// Natural order of file names: digit runs compare by numeric value ("2" < "10"), the rest by
  /// character; ties are broken by the plain string order so that the order is total.
  static bool NaturalLess(const std::string& a, const std::string& b);

  /**
   * Reads one mesh file (.obj, .ply, .stl, .vtp, .vtk) with the rules of this class into `output`.
   * Returns "" on success, else an error message naming the file (C++ only, thread-safe).
   */
  VTK_WRAPEXCLUDE static std::string ReadMeshFile(
    const std::string& fileName, vtkPolyData* output, bool triangulatePolygons = false);

protected:
  vtkAnimSegSequenceReader();
  ~vtkAnimSegSequenceReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Lists and selects the frames into SelectedFiles/SelectedTimes/RestFile; false on error.
  bool SelectFrames();
  /// The rest file to read after SelectFrames(), "" when the rest pose is the first frame.
  std::string RestFileToRead() const;
  /// RequestData in streaming mode: the requested frame and the (kept) rest pose.
  int RequestStreamedPose(
    vtkInformation* outInfo, vtkMultiBlockDataSet* output, vtkPolyData* restOutput);

  std::string FileName;
  std::string RestPoseFileName;
  bool UseFirstFrameAsRest = false;
  int FirstFrame = 0;
  int LastFrame = -1;
  int Stride = 1;
  bool TriangulatePolygons = false;
  int NumberOfThreads = 0;
  bool StreamPoses = false;

  std::vector<std::string> SelectedFiles;
  std::vector<double> SelectedTimes;
  std::string ConventionRestFile;
  std::string RestPoseSource;
  // The rest pose kept between streamed requests, what it was read from and when.
  vtkSmartPointer<vtkPolyData> StreamedRest;
  std::string StreamedRestKey;
  vtkMTimeType StreamedRestTime = 0;

private:
  vtkAnimSegSequenceReader(const vtkAnimSegSequenceReader&) = delete;
  void operator=(const vtkAnimSegSequenceReader&) = delete;
};

#endif
