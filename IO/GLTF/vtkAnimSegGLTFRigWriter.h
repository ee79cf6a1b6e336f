/**
 * @class   vtkAnimSegGLTFRigWriter
 * @brief   Writes a skinning rig (vtkAnimSegRigFit's three outputs) as a glTF 2.0 binary (.glb).
 *
 * Inputs (connect vtkAnimSegRigFit's ports 0, 1, 2 to ports 0, 1, 2):
 * - port 0: the rest mesh (vtkPolyData, triangles) with point arrays "JointIndices" (4 integer
 *   components, -1 unused) and "JointWeights" (4 components);
 * - port 1: the bones (vtkTable: Parent, JointX, JointY, JointZ; row = bone);
 * - port 2: the transforms (vtkTable, bone-major rows bone * k + frame: Time, QX, QY, QZ, QW,
 *   TX, TY, TZ; the bone maps a rest point r to R(q) r + t).
 *
 * The file (written with tinygltf): one mesh (POSITION and NORMAL as float, the rest pose;
 * 32-bit indices; JOINTS_0 unsigned short, WEIGHTS_0 float, renormalised to sum to 1 in float),
 * one node per bone in the bones' hierarchy with its rest local transform (a translation: the
 * joint minus its parent's joint, no rotation), a skin over those nodes with inverse bind
 * matrices translate(-joint), and one animation with a LINEAR rotation and translation channel
 * per bone. glTF skins a vertex as sum_b w_b J_b(t) IBM_b v, J_b(t) the joint's world matrix
 * composed along the hierarchy; the nodes' local rotation and translation per frame are
 * therefore R_p^T R_b and R_p^T (g_b - g_p), with g_b = R_b j_b + t_b, so that
 * J_b(t) IBM_b is exactly the fitted bone transform.
 *
 * Times: FramesPerSecond 0 (the default) takes the transforms' Time column (the series' time
 * values, seconds) when it is strictly increasing, else frame / 30; FramesPerSecond > 0 gives
 * frame / FramesPerSecond. (A folder of frame files has the frame indices as time values, 1 fps.)
 *
 * The file's asset.generator is "AnimSeg <version> vtkAnimSegGLTFRigWriter", the mark by which
 * AnimSeg knows its own files (AnimSegOutputMarks.h). The file is written as AnimSegStagedFile.h
 * says: an existing FileName is replaced only when it carries that mark, and FileName may not be
 * the rest mesh's source file (vtkAnimSegPoseSeries::GetPoseFileName), both checked before any
 * work; it is written to a hidden temporary sibling and renamed over FileName, so a failure (bad
 * input, an unwritable folder) leaves no file and an existing file untouched. Every failure is
 * one vtkErrorMacro line naming the path, and Write() returns 0.
 */
#ifndef vtkAnimSegGLTFRigWriter_h
#define vtkAnimSegGLTFRigWriter_h

#include "AnimSegIOGLTFModule.h"
#include "vtkWriter.h"

#include <string>

class vtkPolyData;
class vtkTable;

class ANIMSEGIOGLTF_EXPORT vtkAnimSegGLTFRigWriter : public vtkWriter
{
public:
  static vtkAnimSegGLTFRigWriter* New();
  vtkTypeMacro(vtkAnimSegGLTFRigWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .glb file to write. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Animation rate: 0 (default) uses the series' time values, > 0 gives frame / rate seconds.
  vtkSetClampMacro(FramesPerSecond, double, 0.0, 1e6);
  vtkGetMacro(FramesPerSecond, double);
  ///@}

  /// Connects all three outputs of a vtkAnimSegRigFit-like producer (ports 0, 1, 2).
  void SetRigConnection(vtkAlgorithm* rig);

protected:
  vtkAnimSegGLTFRigWriter();
  ~vtkAnimSegGLTFRigWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// Unused: RequestData writes (and reports failures), see the class description.
  void WriteData() override {}

  /// Builds and writes the file; returns an error message, empty on success.
  std::string WriteRig(vtkPolyData* mesh, vtkTable* bones, vtkTable* transforms);

  std::string FileName;
  double FramesPerSecond = 0.0;

private:
  vtkAnimSegGLTFRigWriter(const vtkAnimSegGLTFRigWriter&) = delete;
  void operator=(const vtkAnimSegGLTFRigWriter&) = delete;
};

#endif
