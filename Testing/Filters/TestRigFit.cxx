/**
 * Filter tests of vtkAnimSegRigFit and vtkAnimSegGLTFRigWriter: exact rigs of rigid parts, the
 * output arrays and tables, bad input, thread determinism, and the .glb round trip (tinygltf and
 * VTK's glTF reader), whose skin evaluated frame by frame reproduces the fitted animation.
 */
#include "vtkAnimSegGLTFRigWriter.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegRigFit.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSyntheticAnimationSource.h"

#include "FilterTestUtilities.h"
#include "KernelTestUtilities.h"
#include "SeriesTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFieldData.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkGLTFReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/stat.h>

namespace
{
using ErrorCatcher = animseg_test::ErrorTextCatcher;

vtkSmartPointer<vtkAnimSegSyntheticAnimationSource> MakeSource(
  int parts, double blend, int poses = 12)
{
  auto source = vtkSmartPointer<vtkAnimSegSyntheticAnimationSource>::New();
  source->SetShapeToQuadruped();
  source->SetNumberOfParts(parts);
  source->SetNumberOfPoses(poses);
  source->SetResolution(8);
  source->SetBlendWidth(blend);
  source->SetTruePartIdArrayName("SegmentId");
  source->Update();
  return source;
}

vtkSmartPointer<vtkAnimSegRigFit> MakeRig(vtkAnimSegSyntheticAnimationSource* source)
{
  auto rig = vtkSmartPointer<vtkAnimSegRigFit>::New();
  rig->SetInputConnection(0, source->GetOutputPort(0));
  rig->SetRestPoseConnection(source->GetOutputPort(1));
  return rig;
}

double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
}

/// The fitted skin at frame f from the filter's outputs (double): sum_i w_i (R_bf r + t_bf).
Eigen::Vector3d FittedPoint(vtkAnimSegRigFit* rig, vtkIdType v, int f, int k)
{
  vtkPolyData* mesh = rig->GetRestMesh();
  vtkTable* table = rig->GetTransformTable();
  vtkDataArray* bones = mesh->GetPointData()->GetArray("JointIndices");
  vtkDataArray* weights = mesh->GetPointData()->GetArray("JointWeights");
  double r[3];
  mesh->GetPoint(v, r);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i)
  {
    const int b = static_cast<int>(bones->GetComponent(v, i));
    if (b < 0)
    {
      continue;
    }
    const vtkIdType row = static_cast<vtkIdType>(b) * k + f;
    auto value = [&](const char* name) { return table->GetValueByName(row, name).ToDouble(); };
    const Eigen::Quaterniond q(value("QW"), value("QX"), value("QY"), value("QZ"));
    const Eigen::Vector3d t(value("TX"), value("TY"), value("TZ"));
    sum += weights->GetComponent(v, i) * (q * Eigen::Vector3d(r[0], r[1], r[2]) + t);
  }
  return sum;
}

/// Typed view of a tightly packed tinygltf accessor.
template <class T>
const T* AccessorData(const tinygltf::Model& model, int accessor)
{
  const tinygltf::Accessor& a = model.accessors[accessor];
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  return reinterpret_cast<const T*>(
    model.buffers[view.buffer].data.data() + view.byteOffset + a.byteOffset);
}

TEST(RigFitFilter, RigidPartsGiveAnExactRigAndTheInputIsUntouched)
{
  auto source = MakeSource(10, 0.0);
  const auto before = animseg_test::SnapshotCoordinates(source->GetOutputDataObject(0));
  const auto arrays = animseg_test::PointArrayCounts(source->GetOutputDataObject(0));
  auto rig = MakeRig(source);
  rig->SetNumberOfBones(10);
  rig->Update();
  EXPECT_LT(rig->GetERMS(), 1e-6);
  EXPECT_EQ(rig->GetFittedNumberOfBones(), 10);

  vtkPolyData* mesh = rig->GetRestMesh();
  const vtkIdType n = source->GetRestPoseOutput()->GetNumberOfPoints();
  ASSERT_EQ(mesh->GetNumberOfPoints(), n);
  vtkDataArray* indices = mesh->GetPointData()->GetArray("JointIndices");
  vtkDataArray* weights = mesh->GetPointData()->GetArray("JointWeights");
  ASSERT_TRUE(indices && weights);
  EXPECT_EQ(indices->GetNumberOfComponents(), 4);
  EXPECT_EQ(weights->GetNumberOfComponents(), 4);
  for (vtkIdType v = 0; v < n; ++v)
  {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      EXPECT_GE(weights->GetComponent(v, i), 0.0);
      sum += weights->GetComponent(v, i);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
  }
  EXPECT_NEAR(mesh->GetFieldData()->GetArray("ERMS")->GetComponent(0, 0), rig->GetERMS(), 0.0);
  EXPECT_TRUE(mesh->GetFieldData()->GetArray("ScaleFreeERMS"));
  EXPECT_EQ(rig->GetBoneTable()->GetNumberOfRows(), 10);
  EXPECT_EQ(rig->GetTransformTable()->GetNumberOfRows(), 10 * 12);
  EXPECT_EQ(rig->GetBoneTable()->GetValueByName(0, "Parent").ToInt(), -1) << "torso is the root";
  EXPECT_EQ(animseg_test::SnapshotCoordinates(source->GetOutputDataObject(0)), before);
  EXPECT_EQ(animseg_test::PointArrayCounts(source->GetOutputDataObject(0)), arrays);
  EXPECT_EQ(source->GetRestPoseOutput()->GetPointData()->GetArray("JointIndices"), nullptr);
}

TEST(RigFitFilter, BadInputGivesOneClearError)
{
  auto source = MakeSource(6, 0.0);
  {
    auto rig = MakeRig(source);
    rig->SetNumberOfBones(7);
    ErrorCatcher errors(rig);
    rig->Update();
    EXPECT_NE(errors.Text.find("7 bones requested but the segmentation has 6 segments"),
      std::string::npos)
      << errors.Text;
    EXPECT_EQ(rig->GetBoneTable()->GetNumberOfRows(), 0);
  }
  {
    auto single = MakeSource(6, 0.0, 1);
    auto rig = MakeRig(single);
    ErrorCatcher errors(rig);
    rig->Update();
    EXPECT_NE(errors.Text.find("at least 2"), std::string::npos) << errors.Text;
  }
  {
    auto rig = MakeRig(source);
    rig->SetSegmentArrayName("NoSuchArray");
    ErrorCatcher errors(rig);
    rig->Update();
    EXPECT_NE(errors.Text.find("has no point array 'NoSuchArray'"), std::string::npos)
      << errors.Text;
    EXPECT_EQ(rig->GetRestMesh()->GetNumberOfPoints(), 0);
  }
}

TEST(RigFitFilter, SameOutputForOneAndTwoThreads)
{
  auto source = MakeSource(10, 0.3);
  auto one = MakeRig(source);
  one->SetNumberOfThreads(1);
  one->SetNumberOfIterations(3);
  one->Update();
  auto two = MakeRig(source);
  two->SetNumberOfThreads(2);
  two->SetNumberOfIterations(3);
  two->Update();
  EXPECT_EQ(one->GetERMS(), two->GetERMS());
  vtkTable* a = one->GetTransformTable();
  vtkTable* b = two->GetTransformTable();
  ASSERT_EQ(a->GetNumberOfRows(), b->GetNumberOfRows());
  ASSERT_EQ(a->GetNumberOfColumns(), b->GetNumberOfColumns());
  for (vtkIdType r = 0; r < a->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < a->GetNumberOfColumns(); ++c)
    {
      ASSERT_EQ(a->GetValue(r, c).ToDouble(), b->GetValue(r, c).ToDouble()) << r << " " << c;
    }
  }
  vtkDataArray* wa = one->GetRestMesh()->GetPointData()->GetArray("JointWeights");
  vtkDataArray* wb = two->GetRestMesh()->GetPointData()->GetArray("JointWeights");
  for (vtkIdType i = 0; i < wa->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(wa->GetComponent(i / 4, i % 4), wb->GetComponent(i / 4, i % 4));
  }
}

TEST(GLTFRigWriter, RoundTripReproducesTheFittedAnimation)
{
  auto source = MakeSource(10, 0.3);
  auto rig = MakeRig(source);
  rig->SetNumberOfIterations(2);
  rig->Update();
  ASSERT_GT(rig->GetERMS(), 0.0) << "blended joints: a non-trivial skin";
  animseg_test::TempDir dir("animseg-rig-");
  const std::string file = dir / "rig.glb";
  vtkNew<vtkAnimSegGLTFRigWriter> writer;
  writer->SetRigConnection(rig);
  writer->SetFileName(file.c_str());
  ASSERT_EQ(writer->Write(), 1);

  const int bones = 10, k = 12;
  const vtkIdType n = rig->GetRestMesh()->GetNumberOfPoints();
  const double tolerance = 1e-5 * Diagonal(rig->GetRestMesh());

  // tinygltf: structure, then the skin evaluated at every key frame.
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, file)) << error;
  ASSERT_EQ(model.skins.size(), 1u);
  ASSERT_EQ(model.skins[0].joints.size(), static_cast<size_t>(bones));
  ASSERT_EQ(model.nodes.size(), static_cast<size_t>(bones + 1));
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].channels.size(), static_cast<size_t>(2 * bones));
  const tinygltf::Primitive& primitive = model.meshes.at(0).primitives.at(0);
  const int positionAccessor = primitive.attributes.at("POSITION");
  const int jointAccessor = primitive.attributes.at("JOINTS_0");
  const int weightAccessor = primitive.attributes.at("WEIGHTS_0");
  ASSERT_EQ(model.accessors[positionAccessor].count, static_cast<size_t>(n));
  ASSERT_EQ(model.accessors[jointAccessor].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const float* positions = AccessorData<float>(model, positionAccessor);
  const std::uint16_t* joints = AccessorData<std::uint16_t>(model, jointAccessor);
  const float* weights = AccessorData<float>(model, weightAccessor);
  for (vtkIdType v = 0; v < n; ++v)
  {
    EXPECT_NEAR(weights[4 * v] + weights[4 * v + 1] + weights[4 * v + 2] + weights[4 * v + 3],
      1.0f, 1e-6f);
  }
  const float* inverseBind = AccessorData<float>(model, model.skins[0].inverseBindMatrices);
  std::vector<int> parent(bones + 1, -1);
  for (size_t i = 0; i < model.nodes.size(); ++i)
  {
    for (int child : model.nodes[i].children)
    {
      parent[child] = static_cast<int>(i);
    }
  }
  // Keyframe values per joint node and path.
  std::vector<const float*> rotation(bones), translation(bones);
  for (const auto& channel : model.animations[0].channels)
  {
    const auto& sampler = model.animations[0].samplers[channel.sampler];
    EXPECT_EQ(model.accessors[sampler.input].count, static_cast<size_t>(k));
    (channel.target_path == "rotation" ? rotation : translation)[channel.target_node] =
      AccessorData<float>(model, sampler.output);
  }
  double largest = 0.0;
  for (int f = 0; f < k; ++f)
  {
    std::vector<Eigen::Matrix4d> local(bones), world(bones), skin(bones);
    for (int b = 0; b < bones; ++b)
    {
      ASSERT_TRUE(rotation[b] && translation[b]);
      const float* q = rotation[b] + 4 * f;
      const float* t = translation[b] + 3 * f;
      local[b].setIdentity();
      local[b].topLeftCorner<3, 3>() =
        Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
      local[b].topRightCorner<3, 1>() = Eigen::Vector3d(t[0], t[1], t[2]);
    }
    for (int b = 0; b < bones; ++b)
    {
      world[b] = local[b];
      for (int p = parent[b]; p >= 0; p = parent[p])
      {
        world[b] = local[p] * world[b];
      }
      skin[b] = world[b] * Eigen::Map<const Eigen::Matrix4f>(inverseBind + 16 * b).cast<double>();
    }
    for (vtkIdType v = 0; v < n; ++v)
    {
      const Eigen::Vector4d r(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], 1.0);
      Eigen::Vector4d p = Eigen::Vector4d::Zero();
      for (int i = 0; i < 4; ++i)
      {
        p += weights[4 * v + i] * (skin[joints[4 * v + i]] * r);
      }
      largest = std::max(largest, (p.head<3>() - FittedPoint(rig, v, f, k)).norm());
    }
  }
  EXPECT_LT(largest, tolerance) << "largest deviation of the file's skin from the fitted one";

  // VTK's glTF reader: the mesh, its skinning arrays, the animation, the skin's joints.
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfAnimations(), 1);
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(reader->GetOutput()->NewTreeIterator());
  int meshes = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    ASSERT_TRUE(pd);
    ++meshes;
    EXPECT_EQ(pd->GetNumberOfPoints(), n);
    vtkDataArray* w = pd->GetPointData()->GetArray("WEIGHTS_0");
    ASSERT_TRUE(w);
    ASSERT_TRUE(pd->GetPointData()->GetArray("JOINTS_0"));
    for (vtkIdType v = 0; v < n; ++v)
    {
      double sum = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        sum += w->GetComponent(v, i);
      }
      EXPECT_NEAR(sum, 1.0, 1e-6);
    }
  }
  EXPECT_EQ(meshes, 1);
  // VTK's own skinning of the file's animation, sampled at the frame times (the synthetic
  // source's time values are the frame indices: 1 frame per second).
  vtkNew<vtkGLTFReader> animated;
  animated->SetFileName(file.c_str());
  animated->UpdateInformation();
  animated->SetFrameRate(1);
  animated->EnableAnimation(0);
  animated->ApplyDeformationsToGeometryOn();
  animated->UpdateInformation();
  double vtkLargest = 0.0;
  for (int f = 0; f < k; f += 5)
  {
    animated->UpdateTimeStep(f);
    it.TakeReference(animated->GetOutput()->NewTreeIterator());
    it->InitTraversal();
    auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    ASSERT_TRUE(pd && pd->GetNumberOfPoints() == n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      double p[3];
      pd->GetPoint(v, p);
      vtkLargest = std::max(vtkLargest, (Eigen::Vector3d(p) - FittedPoint(rig, v, f, k)).norm());
    }
  }
  EXPECT_LT(vtkLargest, tolerance) << "vtkGLTFReader's skinning differs from the fitted skin";
  vtkNew<vtkGLTFDocumentLoader> document;
  ASSERT_TRUE(document->LoadModelMetaDataFromFile(file));
  ASSERT_EQ(document->GetInternalModel()->Skins.size(), 1u);
  EXPECT_EQ(document->GetInternalModel()->Skins[0].Joints.size(), static_cast<size_t>(bones));
}

TEST(GLTFRigWriter, FailuresLeaveNoFile)
{
  auto source = MakeSource(6, 0.0);
  auto rig = MakeRig(source);
  rig->Update();
  animseg_test::TempDir dir("animseg-rig-");
  vtkNew<vtkAnimSegGLTFRigWriter> writer;
  writer->SetRigConnection(rig);
  ErrorCatcher errors(writer);
  {
    const std::string file = dir / "missing-folder/rig.glb";
    writer->SetFileName(file.c_str());
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(errors.Text.find("cannot write rig '" + file + "'"), std::string::npos)
      << errors.Text;
    EXPECT_FALSE(std::filesystem::exists(dir / "missing-folder"));
  }
  errors.Text.clear();
  // An earlier rig survives a failed write (bad input: no weights) untouched.
  const std::string file = dir / "rig.glb";
  writer->SetFileName(file.c_str());
  ASSERT_EQ(writer->Write(), 1) << errors.Text;
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string earlier = slurp(file);
  vtkNew<vtkPolyData> bare;
  bare->ShallowCopy(rig->GetRestMesh());
  bare->GetPointData()->RemoveArray("JointWeights");
  writer->SetInputData(0, bare);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_NE(errors.Text.find("JointWeights"), std::string::npos) << errors.Text;
  EXPECT_EQ(slurp(file), earlier);
  // A file AnimSeg did not write is never replaced, whatever the input.
  errors.Text.clear();
  writer->SetRigConnection(rig);
  const std::string foreign = dir / "foreign.glb";
  {
    std::ofstream(foreign) << "previous";
  }
  writer->SetFileName(foreign.c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_NE(errors.Text.find("AnimSeg did not write it"), std::string::npos) << errors.Text;
  EXPECT_EQ(slurp(foreign), "previous");
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.Path))
  {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 2) << "no temporary file left behind";
}

TEST(RigFitFilter, HorseGallopBeatsSSDRAtTenBones)
{
  const std::string data = animseg_test::SharedDataDirectory();
  struct stat info;
  if (data.empty() || stat((data + "/horse-gallop").c_str(), &info) != 0)
  {
    GTEST_SKIP() << "shared data not found (ANIMSEG_SHARED_DATA/horse-gallop)";
  }
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((data + "/horse-gallop").c_str());
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetNumberOfSegments(10);
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  vtkNew<vtkAnimSegRigFit> rig;
  rig->SetNumberOfBones(10);
  rig->SetInputConnection(0, segmentation->GetOutputPort());
  rig->SetRestPoseConnection(reader->GetOutputPort(1));
  rig->Update();
  EXPECT_EQ(rig->GetFittedNumberOfBones(), 10);
  EXPECT_EQ(rig->GetRestMesh()->GetNumberOfPoints(), 8431);
  // dem-bones' rigid-bone SSDR with 4 influences reaches 13.72 on this animation.
  EXPECT_LT(rig->GetERMS(), 13.72);
  EXPECT_LE(rig->GetERMS(), rig->GetInitialERMS());
}
} // namespace
