#include "AnimSegPLYReader.h"

#include "AnimSegIOUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
using AnimSegIOUtilities::Quote;

enum class Format
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

/// A PLY scalar type.
struct ScalarType
{
  const char* Name = "";
  int Size = 0; ///< bytes in binary files
  bool IsInteger = false;
  bool IsSigned = false;
};

bool ParseScalarType(const std::string& word, ScalarType& type)
{
  static const struct
  {
    const char* OtherName;
    ScalarType Type;
  } types[] = { { "int8", { "char", 1, true, true } }, { "uint8", { "uchar", 1, true, false } },
    { "int16", { "short", 2, true, true } }, { "uint16", { "ushort", 2, true, false } },
    { "int32", { "int", 4, true, true } }, { "uint32", { "uint", 4, true, false } },
    { "float32", { "float", 4, false, true } }, { "float64", { "double", 8, false, true } } };
  for (const auto& t : types)
  {
    if (word == t.Type.Name || word == t.OtherName)
    {
      type = t.Type;
      return true;
    }
  }
  return false;
}

struct Property
{
  std::string Name;
  bool IsList = false;
  ScalarType Count; ///< the type of a list's length
  ScalarType Value; ///< the type of the value, or of a list's items
};

struct Element
{
  std::string Name;
  uint64_t Count = 0;
  std::vector<Property> Properties;

  /// The index of the property `name`, or -1.
  int Find(const std::string& name) const
  {
    for (size_t p = 0; p < this->Properties.size(); ++p)
    {
      if (this->Properties[p].Name == name)
      {
        return static_cast<int>(p);
      }
    }
    return -1;
  }

  /// The fewest bytes one instance can take: binary, its scalars and list lengths (a list may
  /// be empty); ascii, one character per value.
  uint64_t MinimumBytes(Format format) const
  {
    uint64_t bytes = 0;
    for (const Property& p : this->Properties)
    {
      bytes += format == Format::Ascii ? 1 : (p.IsList ? p.Count.Size : p.Value.Size);
    }
    return bytes;
  }
};

struct Header
{
  Format DataFormat = Format::Ascii;
  bool HasFormat = false;
  std::vector<Element> Elements;
  size_t DataStart = 0; ///< the first byte after the end_header line
};

bool ParseCount(const std::string& word, uint64_t& value)
{
  const char* end = word.data() + word.size();
  const auto result = std::from_chars(word.data(), end, value);
  return !word.empty() && result.ec == std::errc() && result.ptr == end;
}

std::string ParseFormatLine(std::istringstream& words, Header& header)
{
  std::string format, version;
  words >> format >> version;
  if (format == "ascii")
  {
    header.DataFormat = Format::Ascii;
  }
  else if (format == "binary_little_endian")
  {
    header.DataFormat = Format::BinaryLittleEndian;
  }
  else if (format == "binary_big_endian")
  {
    header.DataFormat = Format::BinaryBigEndian;
  }
  else
  {
    return "unknown format '" + format + "'";
  }
  header.HasFormat = true;
  return std::string();
}

std::string ParseElementLine(std::istringstream& words, Header& header)
{
  Element element;
  std::string count;
  words >> element.Name >> count;
  if (element.Name.empty() || !ParseCount(count, element.Count))
  {
    return "element '" + element.Name + "' has no valid count ('" + count + "')";
  }
  header.Elements.push_back(element);
  return std::string();
}

std::string ParsePropertyLine(std::istringstream& words, Header& header)
{
  if (header.Elements.empty())
  {
    return "a property before the first element";
  }
  Property property;
  std::string type;
  words >> type;
  if (type == "list")
  {
    std::string countType, itemType;
    words >> countType >> itemType;
    property.IsList = true;
    if (!ParseScalarType(countType, property.Count) || !property.Count.IsInteger)
    {
      return "a list length of type '" + countType + "' (it must be an integer type)";
    }
    type = itemType;
  }
  if (!ParseScalarType(type, property.Value))
  {
    return "unknown property type '" + type + "'";
  }
  words >> property.Name;
  if (property.Name.empty())
  {
    return "a property without a name";
  }
  header.Elements.back().Properties.push_back(property);
  return std::string();
}

/// Parses the header at the start of `text`; "" or the fault.
std::string ParseHeader(const std::string& text, Header& header)
{
  size_t position = 0;
  for (bool first = true;; first = false)
  {
    const size_t lineEnd = text.find('\n', position);
    if (lineEnd == std::string::npos)
    {
      return first ? "not a PLY file (no 'ply' line)"
                   : "the header has no 'end_header' line (truncated?)";
    }
    std::string line = text.substr(position, lineEnd - position);
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    position = lineEnd + 1;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (first)
    {
      if (keyword != "ply")
      {
        return "not a PLY file (the first line is not 'ply')";
      }
      continue;
    }
    if (keyword == "end_header")
    {
      break;
    }
    std::string fault;
    if (keyword == "format")
    {
      fault = ParseFormatLine(words, header);
    }
    else if (keyword == "element")
    {
      fault = ParseElementLine(words, header);
    }
    else if (keyword == "property")
    {
      fault = ParsePropertyLine(words, header);
    }
    else if (!keyword.empty() && keyword != "comment" && keyword != "obj_info")
    {
      fault = "unknown header line '" + line.substr(0, 80) + "'";
    }
    if (!fault.empty())
    {
      return "header: " + fault;
    }
  }
  if (!header.HasFormat)
  {
    return "header: no 'format' line";
  }
  header.DataStart = position;
  return std::string();
}

/// "" when the data after the header can hold every element the header declares (at their
/// fewest bytes each), else the fault: a count corrupted or a file cut short, caught before
/// anything is allocated for it.
std::string CheckCountsAgainstSize(const Header& header, uint64_t dataBytes)
{
  uint64_t needed = 0;
  for (const Element& element : header.Elements)
  {
    const uint64_t each = element.MinimumBytes(header.DataFormat);
    if (each == 0)
    {
      continue;
    }
    const uint64_t available = dataBytes - std::min(needed, dataBytes);
    if (element.Count > available / each)
    {
      const uint64_t atLeast = element.Count > std::numeric_limits<uint64_t>::max() / each
        ? std::numeric_limits<uint64_t>::max()
        : element.Count * each;
      std::ostringstream msg;
      msg << "the header declares " << element.Count << " '" << element.Name
          << "' elements, which take at least " << atLeast << " bytes, but only " << available
          << " bytes of data remain for them (truncated, or a wrong count)";
      return msg.str();
    }
    needed += element.Count * each;
  }
  return std::string();
}

/// Reads the values of the data section in order, every read checked against its end.
class ValueReader
{
public:
  ValueReader(const char* begin, const char* end, Format format)
    : Position(begin)
    , End(end)
    , DataFormat(format)
  {
    const uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    const bool hostLittleEndian = first == 1;
    this->SwapBytes = format == (hostLittleEndian ? Format::BinaryBigEndian : Format::BinaryLittleEndian);
  }

  /// The next value, of type `type`, as a double (exact for every PLY type). False at the end of
  /// the data or on an ascii token that is no number of that type (Problem() tells which).
  bool Read(const ScalarType& type, double& value)
  {
    return this->DataFormat == Format::Ascii ? this->ReadToken(type, value)
                                             : this->ReadBinary(type, value);
  }

  const std::string& Problem() const { return this->LastProblem; }

private:
  bool ReadBinary(const ScalarType& type, double& value)
  {
    if (this->End - this->Position < type.Size)
    {
      this->LastProblem = "the file ends here (truncated)";
      return false;
    }
    unsigned char bytes[8];
    std::memcpy(bytes, this->Position, static_cast<size_t>(type.Size));
    this->Position += type.Size;
    if (this->SwapBytes)
    {
      std::reverse(bytes, bytes + type.Size);
    }
    value = Decode(bytes, type);
    return true;
  }

  static double Decode(const unsigned char* bytes, const ScalarType& type)
  {
    auto as = [bytes](auto v) {
      std::memcpy(&v, bytes, sizeof(v));
      return static_cast<double>(v);
    };
    if (!type.IsInteger)
    {
      return type.Size == 4 ? as(float()) : as(double());
    }
    switch (type.Size)
    {
      case 1:
        return type.IsSigned ? as(int8_t()) : as(uint8_t());
      case 2:
        return type.IsSigned ? as(int16_t()) : as(uint16_t());
      default:
        return type.IsSigned ? as(int32_t()) : as(uint32_t());
    }
  }

  bool ReadToken(const ScalarType& type, double& value)
  {
    while (this->Position < this->End && std::isspace(static_cast<unsigned char>(*this->Position)))
    {
      ++this->Position;
    }
    const char* start = this->Position;
    while (this->Position < this->End && !std::isspace(static_cast<unsigned char>(*this->Position)))
    {
      ++this->Position;
    }
    if (start == this->Position)
    {
      this->LastProblem = "the file ends here (truncated)";
      return false;
    }
    const char* digits = (*start == '+' && start + 1 < this->Position) ? start + 1 : start;
    bool ok = false;
    if (type.IsInteger)
    {
      long long integer = 0;
      const auto result = std::from_chars(digits, this->Position, integer);
      const long long lowest = type.IsSigned ? -(1LL << (8 * type.Size - 1)) : 0;
      const long long highest = (1LL << (8 * type.Size - (type.IsSigned ? 1 : 0))) - 1;
      ok = result.ec == std::errc() && result.ptr == this->Position && integer >= lowest &&
        integer <= highest;
      value = static_cast<double>(integer);
    }
    else
    {
      const auto result = std::from_chars(digits, this->Position, value);
      ok = result.ec == std::errc() && result.ptr == this->Position;
    }
    if (!ok)
    {
      this->LastProblem = "'" + std::string(start, std::min<size_t>(this->Position - start, 40)) +
        "' is not a " + type.Name + " value";
    }
    return ok;
  }

  const char* Position;
  const char* End;
  Format DataFormat;
  bool SwapBytes = false;
  std::string LastProblem;
};

/// What the vertex and face elements give.
struct Mesh
{
  std::vector<double> Coordinates;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
};

/// The index of the face element's corner list (vertex_indices or vertex_index), or -1.
int FindCornerList(const Element& face)
{
  const int index = face.Find("vertex_indices");
  return index >= 0 ? index : face.Find("vertex_index");
}

/// Reads the `count` corners of face `face` of `faces` (a list property of `type`) into `mesh`.
std::string ReadCorners(ValueReader& reader, const ScalarType& type, double count,
  uint64_t face, uint64_t faces, uint64_t numberOfVertices, Mesh& mesh)
{
  std::ostringstream msg;
  msg << "face " << face << " of " << faces;
  if (count < 3)
  {
    msg << " has " << count << " corners (a face needs at least three)";
    return msg.str();
  }
  for (double k = 0; k < count; ++k)
  {
    double id = 0;
    if (!reader.Read(type, id))
    {
      msg << ": " << reader.Problem();
      return msg.str();
    }
    if (id < 0 || id >= static_cast<double>(numberOfVertices))
    {
      msg << " refers to vertex " << id << ", but the file has " << numberOfVertices
          << " vertices";
      return msg.str();
    }
    mesh.Connectivity.push_back(static_cast<vtkIdType>(id));
  }
  mesh.Offsets.push_back(static_cast<vtkIdType>(mesh.Connectivity.size()));
  return std::string();
}

/// Reads every instance of `element`: the x, y, z of vertices and the corners of faces go into
/// `mesh`, everything else is read past.
std::string ReadElement(
  ValueReader& reader, const Element& element, uint64_t numberOfVertices, Mesh& mesh)
{
  const bool isVertex = element.Name == "vertex";
  const int coordinates[3] = { isVertex ? element.Find("x") : -1, isVertex ? element.Find("y") : -1,
    isVertex ? element.Find("z") : -1 };
  const int corners = element.Name == "face" ? FindCornerList(element) : -1;
  const int properties = static_cast<int>(element.Properties.size());
  for (uint64_t i = 0; i < element.Count && properties > 0; ++i)
  {
    double xyz[3] = { 0, 0, 0 };
    for (int p = 0; p < properties; ++p)
    {
      const Property& property = element.Properties[static_cast<size_t>(p)];
      auto where = [&]() {
        std::ostringstream msg;
        msg << "element '" << element.Name << "' " << i << " of " << element.Count
            << ", property '" << property.Name << "': ";
        return msg.str();
      };
      double value = 0;
      if (!reader.Read(property.IsList ? property.Count : property.Value, value))
      {
        return where() + reader.Problem();
      }
      if (!property.IsList)
      {
        for (int c = 0; c < 3; ++c)
        {
          xyz[c] = p == coordinates[c] ? value : xyz[c];
        }
        continue;
      }
      if (value < 0)
      {
        return where() + "a list of negative length";
      }
      if (p == corners)
      {
        const std::string fault =
          ReadCorners(reader, property.Value, value, i, element.Count, numberOfVertices, mesh);
        if (!fault.empty())
        {
          return fault;
        }
        continue;
      }
      for (double k = 0, item = 0; k < value; ++k)
      {
        if (!reader.Read(property.Value, item))
        {
          return where() + reader.Problem();
        }
      }
    }
    if (isVertex)
    {
      mesh.Coordinates.insert(mesh.Coordinates.end(), xyz, xyz + 3);
    }
  }
  return std::string();
}

/// The vertex element of `header` (null when there is none) and, in `fault`, what is wrong with
/// its coordinates or with the face element's corner list.
const Element* CheckVertexAndFaceElements(const Header& header, std::string& fault)
{
  const Element* vertex = nullptr;
  for (const Element& element : header.Elements)
  {
    if (element.Name == "vertex" && vertex)
    {
      fault = "two 'vertex' elements";
      return nullptr;
    }
    if (element.Name == "vertex")
    {
      vertex = &element;
    }
    if (element.Name == "face" && element.Count > 0)
    {
      const int corners = FindCornerList(element);
      if (corners < 0 || !element.Properties[static_cast<size_t>(corners)].IsList ||
        !element.Properties[static_cast<size_t>(corners)].Value.IsInteger)
      {
        fault = "the face element has no integer list 'vertex_indices' (or 'vertex_index')";
        return nullptr;
      }
    }
  }
  if (!vertex || vertex->Count == 0)
  {
    fault = "no vertices (no 'vertex' element, or 0 of them)";
    return nullptr;
  }
  for (const char* name : { "x", "y", "z" })
  {
    const int p = vertex->Find(name);
    if (p < 0 || vertex->Properties[static_cast<size_t>(p)].IsList)
    {
      fault = std::string("the vertex element has no scalar property '") + name + "'";
      return nullptr;
    }
  }
  return vertex;
}

/// Float32 points when the three coordinates' types all fit in it exactly, else double.
bool SinglePrecision(const Element& vertex)
{
  for (const char* name : { "x", "y", "z" })
  {
    const ScalarType& type = vertex.Properties[static_cast<size_t>(vertex.Find(name))].Value;
    if (type.Size > (type.IsInteger ? 2 : 4))
    {
      return false;
    }
  }
  return true;
}

/// The coordinates in an array of `Array`'s type.
template <class Array>
vtkSmartPointer<vtkDataArray> MakeCoordinates(const std::vector<double>& values)
{
  auto array = vtkSmartPointer<Array>::New();
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / 3));
  using Value = typename Array::ValueType;
  std::transform(values.begin(), values.end(), array->GetPointer(0),
    [](double v) { return static_cast<Value>(v); });
  return array;
}

void MakePolyData(const Mesh& mesh, bool singlePrecision, vtkPolyData* output)
{
  const vtkSmartPointer<vtkDataArray> coordinates = singlePrecision
    ? MakeCoordinates<vtkFloatArray>(mesh.Coordinates)
    : MakeCoordinates<vtkDoubleArray>(mesh.Coordinates);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->Initialize();
  output->SetPoints(points);
  if (mesh.Offsets.size() < 2)
  {
    return;
  }
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.Offsets.size()));
  std::copy(mesh.Offsets.begin(), mesh.Offsets.end(), offsets->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(mesh.Connectivity.size()));
  std::copy(mesh.Connectivity.begin(), mesh.Connectivity.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
}
} // namespace

//------------------------------------------------------------------------------
std::string AnimSegPLYReader::ReadPLYFile(const std::string& fileName, vtkPolyData* output)
{
  std::string text;
  if (!AnimSegIOUtilities::ReadWholeFile(fileName, text))
  {
    return "cannot open file " + Quote(fileName);
  }
  const std::string malformed = "malformed PLY file " + Quote(fileName) + ": ";
  Header header;
  std::string fault = ParseHeader(text, header);
  if (fault.empty())
  {
    fault = CheckCountsAgainstSize(header, text.size() - header.DataStart);
  }
  const Element* vertex = fault.empty() ? CheckVertexAndFaceElements(header, fault) : nullptr;
  if (!vertex)
  {
    return malformed + fault;
  }
  Mesh mesh;
  // The counts fit in the file (CheckCountsAgainstSize), so these stay proportionate to it.
  mesh.Coordinates.reserve(static_cast<size_t>(3 * vertex->Count));
  ValueReader reader(text.data() + header.DataStart, text.data() + text.size(), header.DataFormat);
  for (const Element& element : header.Elements)
  {
    fault = ReadElement(reader, element, vertex->Count, mesh);
    if (!fault.empty())
    {
      return malformed + fault;
    }
  }
  MakePolyData(mesh, SinglePrecision(*vertex), output);
  return std::string();
}
