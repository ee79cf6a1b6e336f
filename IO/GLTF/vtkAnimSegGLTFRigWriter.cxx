#include "vtkAnimSegGLTFRigWriter.h"

#include "AnimSegOutputMarks.h"
#include "AnimSegStagedFile.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <Eigen/Geometry>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

vtkStandardNewMacro(vtkAnimSegGLTFRigWriter);

namespace
{
std::string Quote(const std::string& s)
{
  return "'" + s + "'";
}

/// Appends typed arrays to the single buffer as 4-byte aligned views with accessors.
class BufferBuilder
{
public:
  explicit BufferBuilder(tinygltf::Model& model)
    : Model(model)
  {
    this->Model.buffers.resize(1);
  }

  template <class T>
  int AddAccessor(const std::vector<T>& values, int componentType, int type, size_t count,
    int target, std::vector<double> minValues = {}, std::vector<double> maxValues = {})
  {
    auto& data = this->Model.buffers[0].data;
    while (data.size() % 4 != 0)
    {
      data.push_back(0);
    }
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    this->Model.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(this->Model.bufferViews.size()) - 1;
    accessor.byteOffset = 0;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = count;
    accessor.minValues = std::move(minValues);
    accessor.maxValues = std::move(maxValues);
    this->Model.accessors.push_back(accessor);
    return static_cast<int>(this->Model.accessors.size()) - 1;
  }

private:
  tinygltf::Model& Model;
};

vtkDataArray* TableColumn(vtkTable* table, const char* name, std::string& error)
{
  vtkDataArray* column = vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  if (!column && error.empty())
  {
    error = std::string("has no numeric column '") + name + "'";
  }
  return column;
}

/// The rig in the file's terms, read from the writer's three inputs and checked. Each Read step
/// returns an error message (empty on success) that starts with Where, and the steps run in the
/// order of the data: the mesh, the bones, the transforms, the vertices.
struct RigData
{
  std::string Where; // "cannot write rig 'FILE': "

  // The mesh: triangles and per-vertex data, as float (the rest pose).
  vtkIdType NumberOfPoints = 0;
  vtkDataArray* JointIndices = nullptr;
  vtkDataArray* JointWeights = nullptr;
  std::vector<std::uint32_t> Indices;
  std::vector<float> Positions, Normals, Weights;
  std::vector<std::uint16_t> Joints;
  std::vector<double> Low, High; // the positions' bounds

  // The bones: hierarchy and rest joints.
  int NumberOfBones = 0;
  std::vector<int> Parent;
  std::vector<Eigen::Vector3d> Joint;

  // The animation: per bone, k local rotations (x, y, z, w) and translations.
  int NumberOfFrames = 0;
  vtkDataArray* ValueColumns[7] = {};
  vtkDataArray* TimeColumn = nullptr;
  std::vector<float> Times;
  std::vector<std::vector<float>> Rotations, Translations;

  std::string ReadMesh(vtkPolyData* mesh);
  std::string ReadBones(vtkTable* bones);
  std::string ReadTransformColumns(vtkTable* transforms);
  void ReadTimes(double framesPerSecond);
  std::string ReadBoneMotion();
  std::string ReadVertices(vtkPolyData* mesh);
  void ComputeNormals();

private:
  std::string ReadFrame(int f, std::vector<Eigen::Matrix3d>& worldRotation,
    std::vector<Eigen::Vector3d>& worldTranslation);
  void AppendLocalTransforms(int f, const std::vector<Eigen::Matrix3d>& worldRotation,
    const std::vector<Eigen::Vector3d>& worldTranslation);
};

//------------------------------------------------------------------------------
std::string RigData::ReadMesh(vtkPolyData* mesh)
{
  this->NumberOfPoints = mesh->GetNumberOfPoints();
  const vtkIdType n = this->NumberOfPoints;
  if (n == 0 || mesh->GetNumberOfPolys() == 0 || mesh->GetNumberOfCells() != mesh->GetNumberOfPolys())
  {
    return this->Where + "the rest mesh must be a non-empty triangle mesh (polygons only)";
  }
  vtkDataArray* jointIndices = mesh->GetPointData()->GetArray("JointIndices");
  vtkDataArray* jointWeights = mesh->GetPointData()->GetArray("JointWeights");
  if (!jointIndices || !jointWeights || jointIndices->GetNumberOfComponents() != 4 ||
    jointWeights->GetNumberOfComponents() != 4 || jointIndices->GetNumberOfTuples() != n ||
    jointWeights->GetNumberOfTuples() != n)
  {
    return this->Where + "the rest mesh needs 4-component point arrays 'JointIndices' and "
                         "'JointWeights' (vtkAnimSegRigFit's output port 0)";
  }
  this->JointIndices = jointIndices;
  this->JointWeights = jointWeights;
  std::vector<std::uint32_t>& indices = this->Indices;
  indices.reserve(3 * static_cast<size_t>(mesh->GetNumberOfPolys()));
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    if (size != 3)
    {
      return this->Where + "the rest mesh has a polygon with " + std::to_string(size) +
        " points (triangles only)";
    }
    indices.insert(indices.end(), { static_cast<std::uint32_t>(ids[0]),
                                    static_cast<std::uint32_t>(ids[1]),
                                    static_cast<std::uint32_t>(ids[2]) });
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string RigData::ReadBones(vtkTable* bones)
{
  const int numberOfBones = static_cast<int>(bones->GetNumberOfRows());
  std::string columnError;
  vtkDataArray* parentColumn = TableColumn(bones, "Parent", columnError);
  vtkDataArray* jointColumns[3] = { TableColumn(bones, "JointX", columnError),
    TableColumn(bones, "JointY", columnError), TableColumn(bones, "JointZ", columnError) };
  if (!columnError.empty())
  {
    return this->Where + "the bone table " + columnError;
  }
  if (numberOfBones < 1 || numberOfBones > 65535)
  {
    return this->Where + "the bone table has " + std::to_string(numberOfBones) +
      " bones (1..65535 fit JOINTS_0)";
  }
  this->NumberOfBones = numberOfBones;
  std::vector<int>& parent = this->Parent;
  parent.resize(numberOfBones);
  this->Joint.resize(numberOfBones);
  for (int b = 0; b < numberOfBones; ++b)
  {
    const double p = parentColumn->GetComponent(b, 0);
    if (!(p >= -1.0 && p < numberOfBones) || p != std::floor(p))
    {
      return this->Where + "bone " + std::to_string(b) + " has the parent " + std::to_string(p);
    }
    parent[b] = static_cast<int>(p);
    for (int c = 0; c < 3; ++c)
    {
      this->Joint[b][c] = jointColumns[c]->GetComponent(b, 0);
    }
  }
  for (int b = 0; b < numberOfBones; ++b)
  {
    int steps = 0;
    for (int c = b; c >= 0; c = parent[c])
    {
      if (++steps > numberOfBones)
      {
        return this->Where + "the bone hierarchy has a cycle through bone " + std::to_string(b);
      }
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string RigData::ReadTransformColumns(vtkTable* transforms)
{
  const vtkIdType rows = transforms->GetNumberOfRows();
  const int numberOfBones = this->NumberOfBones;
  if (rows < numberOfBones || rows % numberOfBones != 0)
  {
    return this->Where + "the transform table has " + std::to_string(rows) +
      " rows, not a positive multiple of the " + std::to_string(numberOfBones) + " bones";
  }
  this->NumberOfFrames = static_cast<int>(rows / numberOfBones);
  const char* valueNames[7] = { "QX", "QY", "QZ", "QW", "TX", "TY", "TZ" };
  std::string columnError;
  for (int c = 0; c < 7; ++c)
  {
    this->ValueColumns[c] = TableColumn(transforms, valueNames[c], columnError);
  }
  this->TimeColumn = TableColumn(transforms, "Time", columnError);
  if (!columnError.empty())
  {
    return this->Where + "the transform table " + columnError;
  }
  return std::string();
}

//------------------------------------------------------------------------------
void RigData::ReadTimes(double framesPerSecond)
{
  // Frame times (seconds): see the class description.
  const int k = this->NumberOfFrames;
  std::vector<float>& times = this->Times;
  times.resize(k);
  bool increasing = true;
  for (int f = 0; f < k; ++f)
  {
    const double t = this->TimeColumn->GetComponent(f, 0);
    times[f] = static_cast<float>(t);
    increasing = increasing && std::isfinite(t) && (f == 0 || times[f] > times[f - 1]);
  }
  if (framesPerSecond > 0.0 || !increasing)
  {
    const double rate = framesPerSecond > 0.0 ? framesPerSecond : 30.0;
    for (int f = 0; f < k; ++f)
    {
      times[f] = static_cast<float>(f / rate);
    }
  }
}

//------------------------------------------------------------------------------
std::string RigData::ReadFrame(int f, std::vector<Eigen::Matrix3d>& worldRotation,
  std::vector<Eigen::Vector3d>& worldTranslation)
{
  const int k = this->NumberOfFrames;
  for (int b = 0; b < this->NumberOfBones; ++b)
  {
    const vtkIdType row = static_cast<vtkIdType>(b) * k + f;
    double v[7];
    for (int c = 0; c < 7; ++c)
    {
      v[c] = this->ValueColumns[c]->GetComponent(row, 0);
      if (!std::isfinite(v[c]))
      {
        return this->Where + "the transform of bone " + std::to_string(b) + " in frame " +
          std::to_string(f) + " is not finite";
      }
    }
    Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
    if (!(q.norm() > 0.5))
    {
      return this->Where + "the rotation of bone " + std::to_string(b) + " in frame " +
        std::to_string(f) + " is not a unit quaternion";
    }
    worldRotation[b] = q.normalized().toRotationMatrix();
    worldTranslation[b] = worldRotation[b] * this->Joint[b] + Eigen::Vector3d(v[4], v[5], v[6]);
  }
  return std::string();
}

//------------------------------------------------------------------------------
void RigData::AppendLocalTransforms(int f, const std::vector<Eigen::Matrix3d>& worldRotation,
  const std::vector<Eigen::Vector3d>& worldTranslation)
{
  for (int b = 0; b < this->NumberOfBones; ++b)
  {
    const int parent = this->Parent[b];
    Eigen::Matrix3d localRotation = worldRotation[b];
    Eigen::Vector3d localTranslation = worldTranslation[b];
    if (parent >= 0)
    {
      const Eigen::Matrix3d& rp = worldRotation[parent];
      localRotation = rp.transpose() * worldRotation[b];
      localTranslation = rp.transpose() * (worldTranslation[b] - worldTranslation[parent]);
    }
    Eigen::Quaterniond q(localRotation);
    q.normalize();
    auto& r = this->Rotations[b];
    // The sign nearest the previous frame's, so that interpolation takes the short way.
    if (f > 0 && q.x() * r[r.size() - 4] + q.y() * r[r.size() - 3] + q.z() * r[r.size() - 2] +
        q.w() * r[r.size() - 1] < 0.0)
    {
      q.coeffs() = -q.coeffs();
    }
    r.insert(r.end(), { static_cast<float>(q.x()), static_cast<float>(q.y()),
                        static_cast<float>(q.z()), static_cast<float>(q.w()) });
    this->Translations[b].insert(this->Translations[b].end(),
      { static_cast<float>(localTranslation.x()), static_cast<float>(localTranslation.y()),
        static_cast<float>(localTranslation.z()) });
  }
}

//------------------------------------------------------------------------------
std::string RigData::ReadBoneMotion()
{
  // Joint world matrices J_b(f) = T_bf translate(j_b): rotation R_b, translation R_b j_b + t_b;
  // the node's local TRS is its parent's inverse times that.
  this->Rotations.assign(this->NumberOfBones, {});
  this->Translations.assign(this->NumberOfBones, {});
  std::vector<Eigen::Matrix3d> worldRotation(this->NumberOfBones);
  std::vector<Eigen::Vector3d> worldTranslation(this->NumberOfBones);
  for (int f = 0; f < this->NumberOfFrames; ++f)
  {
    const std::string error = this->ReadFrame(f, worldRotation, worldTranslation);
    if (!error.empty())
    {
      return error;
    }
    this->AppendLocalTransforms(f, worldRotation, worldTranslation);
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string RigData::ReadVertices(vtkPolyData* mesh)
{
  const vtkIdType n = this->NumberOfPoints;
  this->Positions.assign(3 * static_cast<size_t>(n), 0.f);
  this->Joints.assign(4 * static_cast<size_t>(n), 0);
  this->Weights.assign(4 * static_cast<size_t>(n), 0.f);
  this->Low.assign(3, HUGE_VAL);
  this->High.assign(3, -HUGE_VAL);
  std::vector<float>& positions = this->Positions;
  std::vector<float>& weights = this->Weights;
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    for (int c = 0; c < 3; ++c)
    {
      positions[3 * v + c] = static_cast<float>(p[c]);
      this->Low[c] = std::min(this->Low[c], static_cast<double>(positions[3 * v + c]));
      this->High[c] = std::max(this->High[c], static_cast<double>(positions[3 * v + c]));
    }
    float sum = 0.f;
    for (int i = 0; i < 4; ++i)
    {
      const double bone = this->JointIndices->GetComponent(v, i);
      const double w = this->JointWeights->GetComponent(v, i);
      if (!(w >= 0.0) || !std::isfinite(w) || !(bone >= -1.0 && bone < this->NumberOfBones))
      {
        return this->Where + "point " + std::to_string(v) + " has the influence (bone " +
          std::to_string(bone) + ", weight " + std::to_string(w) + ")";
      }
      if (bone >= 0.0 && w > 0.0)
      {
        this->Joints[4 * v + i] = static_cast<std::uint16_t>(bone);
        weights[4 * v + i] = static_cast<float>(w);
        sum += weights[4 * v + i];
      }
    }
    if (!(sum > 0.f))
    {
      return this->Where + "point " + std::to_string(v) + " has no positive weight";
    }
    for (int i = 0; i < 4; ++i)
    {
      weights[4 * v + i] /= sum;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void RigData::ComputeNormals()
{
  // Area-weighted vertex normals of the float positions.
  const std::vector<std::uint32_t>& indices = this->Indices;
  std::vector<float>& positions = this->Positions;
  std::vector<float>& normals = this->Normals;
  normals.assign(3 * static_cast<size_t>(this->NumberOfPoints), 0.f);
  for (size_t t = 0; t < indices.size(); t += 3)
  {
    Eigen::Vector3f a(&positions[3 * indices[t]]), b(&positions[3 * indices[t + 1]]),
      c(&positions[3 * indices[t + 2]]);
    const Eigen::Vector3f areaNormal = (b - a).cross(c - a); // area-weighted
    for (int j = 0; j < 3; ++j)
    {
      for (int d = 0; d < 3; ++d)
      {
        normals[3 * indices[t + j] + d] += areaNormal[d];
      }
    }
  }
  for (vtkIdType v = 0; v < this->NumberOfPoints; ++v)
  {
    Eigen::Map<Eigen::Vector3f> normal(&normals[3 * v]);
    const float length = normal.norm();
    normal = length > 0.f ? Eigen::Vector3f(normal / length) : Eigen::Vector3f(0.f, 0.f, 1.f);
  }
}

/// The glTF model of a rig: the mesh, the joint nodes and skin, the animation, in the order
/// (of accessors, nodes, ...) the file has always had.
class ModelBuilder
{
public:
  ModelBuilder(const RigData& rig, tinygltf::Model& model)
    : Rig(rig)
    , Model(model)
    , Buffer(model)
  {
  }

  void Build()
  {
    this->Model.asset.version = "2.0";
    this->Model.asset.generator =
      AnimSegOutput::GeneratorName() + " vtkAnimSegGLTFRigWriter"; // the mark
    this->AddMesh();
    this->AddSkeleton();
    this->AddAnimation();
    this->Model.buffers[0].name = "rig";
  }

private:
  void AddMesh()
  {
    const RigData& rig = this->Rig;
    const size_t n = static_cast<size_t>(rig.NumberOfPoints);
    BufferBuilder& buffer = this->Buffer;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = buffer.AddAccessor(rig.Positions,
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, TINYGLTF_TARGET_ARRAY_BUFFER, rig.Low,
      rig.High);
    primitive.attributes["NORMAL"] = buffer.AddAccessor(rig.Normals,
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["JOINTS_0"] = buffer.AddAccessor(rig.Joints,
      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["WEIGHTS_0"] = buffer.AddAccessor(rig.Weights,
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.indices = buffer.AddAccessor(rig.Indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
      TINYGLTF_TYPE_SCALAR, rig.Indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "rest";
    gltfMesh.primitives.push_back(primitive);
    this->Model.meshes.push_back(gltfMesh);
  }

  /// Nodes 0..B-1: the joints; node B: the skinned mesh.
  void AddSkeleton()
  {
    const RigData& rig = this->Rig;
    const int numberOfBones = rig.NumberOfBones;
    tinygltf::Skin skin;
    skin.name = "rig";
    std::vector<float> inverseBind;
    tinygltf::Scene scene;
    for (int b = 0; b < numberOfBones; ++b)
    {
      const Eigen::Vector3d& joint = rig.Joint[b];
      tinygltf::Node node;
      node.name = "bone_" + std::to_string(b);
      const int parent = rig.Parent[b];
      const Eigen::Vector3d local = parent >= 0 ? Eigen::Vector3d(joint - rig.Joint[parent]) : joint;
      node.translation = { local.x(), local.y(), local.z() };
      for (int c = 0; c < numberOfBones; ++c)
      {
        if (rig.Parent[c] == b)
        {
          node.children.push_back(c);
        }
      }
      this->Model.nodes.push_back(node);
      skin.joints.push_back(b);
      if (parent < 0)
      {
        scene.nodes.push_back(b);
      }
      const float ibm[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, static_cast<float>(-joint.x()),
        static_cast<float>(-joint.y()), static_cast<float>(-joint.z()), 1 };
      inverseBind.insert(inverseBind.end(), ibm, ibm + 16);
    }
    skin.skeleton = scene.nodes.size() == 1 ? scene.nodes[0] : -1;
    skin.inverseBindMatrices = this->Buffer.AddAccessor(inverseBind,
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, static_cast<size_t>(numberOfBones), 0);
    this->Model.skins.push_back(skin);
    tinygltf::Node meshNode;
    meshNode.name = "mesh";
    meshNode.mesh = 0;
    meshNode.skin = 0;
    this->Model.nodes.push_back(meshNode);
    scene.nodes.push_back(numberOfBones);
    this->Model.scenes.push_back(scene);
    this->Model.defaultScene = 0;
  }

  /// One LINEAR rotation and translation channel per bone.
  void AddAnimation()
  {
    const RigData& rig = this->Rig;
    const int k = rig.NumberOfFrames;
    BufferBuilder& buffer = this->Buffer;
    tinygltf::Animation animation;
    animation.name = "animation";
    const int input = buffer.AddAccessor(rig.Times, TINYGLTF_COMPONENT_TYPE_FLOAT,
      TINYGLTF_TYPE_SCALAR, rig.Times.size(), 0, { rig.Times.front() }, { rig.Times.back() });
    for (int b = 0; b < rig.NumberOfBones; ++b)
    {
      for (const bool rotation : { true, false })
      {
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = rotation
          ? buffer.AddAccessor(rig.Rotations[b], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, k, 0)
          : buffer.AddAccessor(
              rig.Translations[b], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, k, 0);
        sampler.interpolation = "LINEAR";
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
        channel.target_node = b;
        channel.target_path = rotation ? "rotation" : "translation";
        animation.channels.push_back(channel);
      }
    }
    this->Model.animations.push_back(animation);
  }

  const RigData& Rig;
  tinygltf::Model& Model;
  BufferBuilder Buffer;
};

/// Writes the model to the staged file and commits it (AnimSegStagedFile.h).
std::string WriteModel(tinygltf::Model& model, AnimSegStagedFile& output, const std::string& where)
{
  const std::string notStaged = output.Create();
  if (!notStaged.empty())
  {
    return notStaged;
  }
  {
    std::ofstream out(output.GetStagedFile(), std::ios::binary | std::ios::trunc);
    if (!out)
    {
      return where + "cannot create a file beside it: " + std::strerror(errno);
    }
    tinygltf::TinyGLTF gltf;
    const bool written = gltf.WriteGltfSceneToStream(&model, out, false, true);
    out.flush();
    if (!written || !out)
    {
      return where + "writing the file failed (disk full?)";
    }
  }
  return output.Commit();
}
} // namespace

//------------------------------------------------------------------------------
vtkAnimSegGLTFRigWriter::vtkAnimSegGLTFRigWriter()
{
  this->SetNumberOfInputPorts(3);
}

vtkAnimSegGLTFRigWriter::~vtkAnimSegGLTFRigWriter() = default;

void vtkAnimSegGLTFRigWriter::SetRigConnection(vtkAlgorithm* rig)
{
  for (int port = 0; port < 3; ++port)
  {
    this->SetInputConnection(port, rig ? rig->GetOutputPort(port) : nullptr);
  }
}

int vtkAnimSegGLTFRigWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegGLTFRigWriter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* bones = vtkTable::GetData(inputVector[1], 0);
  vtkTable* transforms = vtkTable::GetData(inputVector[2], 0);
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  const std::string error = this->WriteRig(mesh, bones, transforms);
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    if (this->GetErrorCode() == vtkErrorCode::NoError)
    {
      this->SetErrorCode(vtkErrorCode::UserError);
    }
    return 0;
  }
  this->WriteTime.Modified();
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegGLTFRigWriter::WriteRig(
  vtkPolyData* mesh, vtkTable* bones, vtkTable* transforms)
{
  if (this->FileName.empty())
  {
    return "no FileName given";
  }
  RigData rig;
  rig.Where = "cannot write rig " + Quote(this->FileName) + ": ";
  if (!mesh || !bones || !transforms)
  {
    return rig.Where + "the rest mesh (port 0), bones (port 1) and transforms (port 2) are required";
  }
  // Checked before the work: the file may not replace a foreign file or the rest pose's.
  AnimSegStagedFile output("rig");
  AnimSegOutput::InputPaths inputs;
  inputs.AddFile(vtkAnimSegPoseSeries::GetPoseFileName(mesh));
  const std::string refused = output.CheckTarget(this->FileName, inputs);
  if (!refused.empty())
  {
    return refused;
  }

  std::string error = rig.ReadMesh(mesh);
  error = error.empty() ? rig.ReadBones(bones) : error;
  error = error.empty() ? rig.ReadTransformColumns(transforms) : error;
  if (error.empty())
  {
    rig.ReadTimes(this->FramesPerSecond);
    error = rig.ReadBoneMotion();
  }
  error = error.empty() ? rig.ReadVertices(mesh) : error;
  if (!error.empty())
  {
    return error;
  }
  rig.ComputeNormals();

  tinygltf::Model model;
  ModelBuilder(rig, model).Build();
  return WriteModel(model, output, rig.Where);
}

//------------------------------------------------------------------------------
void vtkAnimSegGLTFRigWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
}
