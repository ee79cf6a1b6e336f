/**
 * @class   vtkAnimSegSeriesWriter
 * @brief   Writes a pose series as a ParaView .pvd collection of .vtp files, atomically.
 *
 * Input port 0: a pose series (vtkMultiBlockDataSet or vtkPartitionedDataSetCollection whose
 * leaves are vtkPolyData, see vtkAnimSegPoseSeries). Input port 1 (optional): a rest pose
 * (vtkPolyData).
 *
 * FileName names the target FOLDER `DIR`; with SeriesName `NAME` (default "series") the writer
 * makes:
 * ```
 * DIR/NAME.pvd                    the collection: one DataSet per pose, timestep = pose time
 * DIR/frames/NAME_0000.vtp ...    one file per pose, in series order (4 digits or more)
 * DIR/rest.vtp                    the rest pose, only when port 1 has one
 * DIR/.animseg-manifest           the files above, each listed before it is written
 * ```
 * Each .vtp is binary, compressed (Compressor), appended (raw) data, with every point, cell and
 * field array of the pose; with WriteFrameCells off the frames hold no cells (the rest pose
 * carries them), and PointPrecision may convert the points. The timestep of pose i is
 * vtkAnimSegPoseSeries::GetPoseTime(pose, i); when those times are not strictly increasing the indices 0,1,2.. are written instead (with a
 * warning), so that the series' order survives any .pvd reader. Times are written with 17
 * significant digits, so they read back exactly. vtkAnimSegSequenceReader reads DIR (or
 * DIR/NAME.pvd) back into the same series and the same rest pose (DIR/rest.vtp is found by its
 * rest-file convention).
 *
 * Safety (AnimSegStagedFolder.h, AnimSegOutputManifest.h, AnimSegOutputSafety.h): everything is
 * written into a new hidden folder `.DIR.tmp-*` beside DIR (same parent, hence same file system),
 * its manifest first, and renamed to DIR only once complete. An existing DIR is replaced only when
 * it is empty or AnimSeg's own (its manifest lists everything in it, at any depth); a folder
 * holding anything else, or no manifest, is refused before anything is written, and so is a DIR
 * that is, lies inside, or contains a file a pose or the rest pose was read from, or the folder
 * of a pose's file (vtkAnimSegPoseSeries::GetPoseFileName; for a stream, checked as each pose
 * comes). The earlier DIR is renamed aside (`.DIR.old-*`), the new folder renamed in, and the
 * old one removed by its manifest; a failure at any step removes the temporary folder and leaves
 * the earlier DIR untouched. Leftovers of a killed write to DIR (such siblings of a process that
 * no longer runs, AnimSeg's own by their manifest) are removed by the next write to DIR. The
 * parent of DIR must exist. Every failure is one vtkErrorMacro line naming the path, and Write()
 * returns 0 (also when the input failed to update, so that nothing was written).
 *
 * Streaming: when the input advertises time steps (a streaming producer, see
 * vtkAnimSegPoseStreaming, e.g. vtkAnimSegSyntheticAnimationSource with StreamPoses on), Write()
 * asks for the poses one at a time (CONTINUE_EXECUTING), writes each pose's file as it arrives
 * and the .pvd at the end, so that memory does not grow with the number of poses; each update
 * must bring a series of one pose. The files are the same as for the whole series in memory, and
 * so are the atomicity guarantees: a pose the input fails to produce, like any other failure,
 * removes the temporary folder and leaves DIR untouched. NumberOfThreads does not apply (one pose
 * is written at a time).
 */
#ifndef vtkAnimSegSeriesWriter_h
#define vtkAnimSegSeriesWriter_h

#include "AnimSegIOModule.h"
#include "vtkWriter.h"

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithmOutput;
class vtkPolyData;

class ANIMSEGIO_EXPORT vtkAnimSegSeriesWriter : public vtkWriter
{
public:
  static vtkAnimSegSeriesWriter* New();
  vtkTypeMacro(vtkAnimSegSeriesWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The target folder DIR (see the class description). Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// NAME of DIR/NAME.pvd and DIR/frames/NAME_NNNN.vtp: a plain file name (no '/', '\\', XML
  /// special characters, not starting with '.'). Default: "series".
  vtkSetStdStringFromCharMacro(SeriesName);
  vtkGetCharFromStdStringMacro(SeriesName);
  ///@}

  enum Compressors
  {
    NONE = 0,
    LZ4 = 1,
    ZLIB = 2
  };

  ///@{
  /// Compression of the .vtp files' appended data. Default: LZ4 (nearly as fast as NONE, about
  /// 40 % smaller files; ZLIB is smaller again but several times slower). VTK (since 8.0) and
  /// ParaView read all three.
  vtkSetClampMacro(Compressor, int, NONE, ZLIB);
  vtkGetMacro(Compressor, int);
  void SetCompressorToNone() { this->SetCompressor(NONE); }
  void SetCompressorToLZ4() { this->SetCompressor(LZ4); }
  void SetCompressorToZLib() { this->SetCompressor(ZLIB); }
  ///@}

  ///@{
  /// Compression level, 1 (fastest) to 9 (smallest), of the LZ4 and zlib compressors. Default:
  /// 1: on the elephant animation zlib level 5 took about twice and level 9 about thirty times
  /// as long as level 1, for files of about the same total size.
  vtkSetClampMacro(CompressionLevel, int, 1, 9);
  vtkGetMacro(CompressionLevel, int);
  ///@}

  ///@{
  /// Number of threads writing pose files (each writes a private copy of its pose); 0 (the
  /// default) uses the library-wide default (animseg::SetNumberOfThreads). The files are the
  /// same for any thread count.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Whether the frames' files hold the cells. Default on. Off: the frames are written with
   * their points, point data and field data only, and the rest pose, required then on port 1
   * with the same triangles as the poses (else the write fails), carries the triangles in
   * DIR/rest.vtp. For large animations the cells are most of the size: a million vertices have
   * two million triangles, 24 bytes each per frame against 12 bytes per vertex of float32 points.
   */
  vtkSetMacro(WriteFrameCells, bool);
  vtkGetMacro(WriteFrameCells, bool);
  vtkBooleanMacro(WriteFrameCells, bool);
  ///@}

  enum PointPrecisions
  {
    KEEP = 0,  ///< each pose's own point type
    FLOAT = 1, ///< float32
    DOUBLE = 2 ///< float64
  };

  ///@{
  /// Precision of the points written (frames and rest pose). Default KEEP. FLOAT halves the
  /// size of double-precision points but rounds every coordinate to the nearest float32 (about
  /// 7 significant digits), so the files no longer read back bit-identical; DOUBLE widens
  /// float32 points exactly.
  vtkSetClampMacro(PointPrecision, int, KEEP, DOUBLE);
  vtkGetMacro(PointPrecision, int);
  void SetPointPrecisionToKeep() { this->SetPointPrecision(KEEP); }
  void SetPointPrecisionToFloat() { this->SetPointPrecision(FLOAT); }
  void SetPointPrecisionToDouble() { this->SetPointPrecision(DOUBLE); }
  ///@}

  ///@{
  /// The rest pose to write as DIR/rest.vtp (input port 1, optional).
  void SetRestPoseData(vtkPolyData* rest);
  void SetRestPoseConnection(vtkAlgorithmOutput* output);
  ///@}

  ///@{
  /// For tests only: make the write fail (as an I/O error would) after this many files have been
  /// written into the temporary folder. Default: -1 (never).
  vtkSetMacro(TestingFailAfterFiles, int);
  vtkGetMacro(TestingFailAfterFiles, int);
  ///@}

  /// The .pvd path that a successful write made (DIR/NAME.pvd), "" before.
  const char* GetWrittenCollectionFileName() { return this->WrittenCollection.c_str(); }

  /// Writes the series (see the class description); 1 on success.
  int Write() override;

protected:
  vtkAnimSegSeriesWriter();
  ~vtkAnimSegSeriesWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkExecutive* CreateDefaultExecutive() override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  void WriteData() override {}

  /// Writes a whole series held in memory; "" on success, else the error message.
  std::string WriteSeries(vtkDataObject* series, vtkPolyData* rest);
  /// Writes the streamed pose `index` (a one-pose series); after the last (`last` set) the rest
  /// pose and the .pvd. "" on success, else the error message.
  std::string WriteStreamedPose(vtkDataObject* pose, vtkPolyData* rest, int index, bool& last);
  /// Writes the rest pose (when given) and the .pvd of the write in progress, then moves the
  /// folder into place; "" or the error.
  std::string FinishSeries(std::vector<double> times, vtkPolyData* rest);

  std::string FileName;
  std::string SeriesName = "series";
  int Compressor = LZ4;
  int CompressionLevel = 1;
  int NumberOfThreads = 0;
  bool WriteFrameCells = true;
  int PointPrecision = KEEP;
  int TestingFailAfterFiles = -1;
  std::string WrittenCollection;

private:
  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  vtkAnimSegSeriesWriter(const vtkAnimSegSeriesWriter&) = delete;
  void operator=(const vtkAnimSegSeriesWriter&) = delete;
};

#endif
