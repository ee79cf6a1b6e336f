#include "AnimSegFileChecks.h"

#include "AnimSegIOUtilities.h"

#include "vtkCellArray.h"
#include "vtkPolyData.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <utility>
#include <vector>

namespace
{
using AnimSegIOUtilities::ParseCount;
using AnimSegIOUtilities::Quote;

std::string ToLower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string ToUpper(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

//------------------------------------------------------------------------------
// Legacy VTK

/// The bytes of one binary value of legacy type `type`, 0 when unknown or not fixed.
int LegacyBinarySize(const std::string& type)
{
  static const std::pair<const char*, int> sizes[] = { { "char", 1 }, { "signed_char", 1 },
    { "unsigned_char", 1 },
    { "short", 2 }, { "unsigned_short", 2 }, { "int", 4 }, { "unsigned_int", 4 }, { "float", 4 },
    { "double", 8 }, { "vtktypeint32", 4 }, { "vtktypeuint32", 4 }, { "vtktypeint64", 8 },
    { "vtktypeuint64", 8 } };
  for (const auto& size : sizes)
  {
    if (type == size.first)
    {
      return size.second;
    }
  }
  return 0;
}

/// True for the types vtkDataReader reads whose binary size this walk does not know; any other
/// type unknown to LegacyBinarySize is one VTK 9.1's reader fails on by reading through null.
bool IsUnsizedLegacyType(const std::string& type)
{
  for (const char* unsized : { "bit", "vtkidtype", "long", "unsigned_long", "variant" })
  {
    if (type == unsized)
    {
      return true;
    }
  }
  return false;
}

/// Walks the sections of a legacy VTK file as vtkPolyDataReader reads them: the header, FIELD
/// arrays, POINTS, VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, METADATA, POINT_DATA and
/// CELL_DATA; it stops at the first other attribute (SCALARS, VECTORS...) or at an array whose
/// size it cannot tell (bits, ids), which VTK's reader is left to read.
class LegacyVTKWalk
{
public:
  explicit LegacyVTKWalk(const std::string& text)
    : Text(text)
  {
  }

  std::string Run(AnimSegFileChecks::DeclaredCounts& declared);

private:
  bool NextLine(std::string& line);
  bool NextWord(std::string& word);
  bool ReadInteger(long long& value);
  uint64_t Remaining() const;
  std::string StartBinaryValues(const std::string& section, uint64_t count, int binarySize);
  std::string SkipValues(const std::string& section, uint64_t count, int binarySize,
    bool integers, uint64_t before = 0, uint64_t total = 0);
  std::string CheckLegacyCellList(const std::string& section, uint64_t cells, uint64_t size);
  std::string SkipOffsetsAndConnectivity(const std::string& section, uint64_t offsets,
    uint64_t connectivity);
  void SkipMetadata();
  std::string SkipStrings(const std::string& section, uint64_t count);
  std::string SkipField(bool& done);
  std::string ReadSection(const std::string& keyword, AnimSegFileChecks::DeclaredCounts& declared,
    bool& done);

  const std::string& Text;
  size_t Position = 0;
  bool Binary = false;
  int MajorVersion = 0;
};

bool LegacyVTKWalk::NextLine(std::string& line)
{
  if (this->Position >= this->Text.size())
  {
    return false;
  }
  size_t end = this->Text.find('\n', this->Position);
  end = end == std::string::npos ? this->Text.size() : end;
  line = this->Text.substr(this->Position, end - this->Position);
  this->Position = std::min(end + 1, this->Text.size());
  return true;
}

bool LegacyVTKWalk::NextWord(std::string& word)
{
  const size_t size = this->Text.size();
  while (this->Position < size && std::isspace(static_cast<unsigned char>(this->Text[this->Position])))
  {
    ++this->Position;
  }
  const size_t start = this->Position;
  while (this->Position < size && !std::isspace(static_cast<unsigned char>(this->Text[this->Position])))
  {
    ++this->Position;
  }
  word = this->Text.substr(start, this->Position - start);
  return !word.empty();
}

/// True when `word` is one whole ascii value, as VTK's reader must read it: an integer, or for
/// reals any decimal number. A value glued to other characters ("0`") makes VTK 9.1's reader
/// fail in a way that reads through a closed stream.
bool IsAsciiValue(const std::string& word, bool integer)
{
  const char* begin = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
  const char* end = word.data() + word.size();
  if (integer)
  {
    long long value = 0;
    const auto result = std::from_chars(begin, end, value);
    return result.ec == std::errc() && result.ptr == end;
  }
  double value = 0;
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/// Whether the ascii values of a legacy type are integers.
bool IsIntegerType(const std::string& type)
{
  const std::string lower = ToLower(type);
  return lower != "float" && lower != "double";
}

/// "truncated: <section> declares <count> values, <what remains>".
std::string Truncated(const std::string& section, uint64_t count, const std::string& remains)
{
  std::ostringstream msg;
  msg << "truncated: " << section << " declares " << count << " values, " << remains;
  return msg.str();
}

/// The bytes left after the current position.
uint64_t LegacyVTKWalk::Remaining() const
{
  return this->Text.size() - std::min(this->Position, this->Text.size());
}

/// Moves past the rest of the section's line and checks that `count` binary values of
/// `binarySize` bytes follow; "" or "truncated: ...".
std::string LegacyVTKWalk::StartBinaryValues(
  const std::string& section, uint64_t count, int binarySize)
{
  std::string rest;
  this->NextLine(rest);
  const uint64_t remaining = this->Remaining();
  if (count > remaining / static_cast<uint64_t>(binarySize))
  {
    return Truncated(section, count,
      "which take " + std::to_string(count * binarySize) + " bytes, but " +
        std::to_string(remaining) + " remain");
  }
  return std::string();
}

/// Moves past `count` values of a section (binary: of `binarySize` bytes each, after the rest of
/// the section's line; ascii: each a whole number, an integer when `integers`); "" or the fault.
/// `before` of the section's `total` values (0: `count`) were read already.
std::string LegacyVTKWalk::SkipValues(const std::string& section, uint64_t count,
  int binarySize, bool integers, uint64_t before, uint64_t total)
{
  if (this->Binary)
  {
    std::string fault = this->StartBinaryValues(section, count, binarySize);
    this->Position += fault.empty() ? static_cast<size_t>(count * binarySize) : 0;
    return fault;
  }
  std::string word;
  for (uint64_t read = 0; read < count; ++read)
  {
    if (!this->NextWord(word))
    {
      return Truncated(section, total ? total : count,
        "the file ends after " + std::to_string(before + read));
    }
    if (!IsAsciiValue(word, integers))
    {
      return section + ": value " + std::to_string(before + read) + " ('" + word.substr(0, 20) +
        "') is not a" + (integers ? "n integer" : " number") + " (a keyword: truncated?)";
    }
  }
  return std::string();
}

/// A version < 5 cell list: `size` values, for each of the `cells` cells its point count n then
/// n point ids. VTK walks it by the counts without bounds, so they must add up exactly.
std::string LegacyVTKWalk::CheckLegacyCellList(
  const std::string& section, uint64_t cells, uint64_t size)
{
  if (this->Binary)
  {
    const std::string fault = this->StartBinaryValues(section, size, 4);
    if (!fault.empty())
    {
      return fault;
    }
  }
  uint64_t used = 0, cell = 0;
  for (; used < size; ++cell)
  {
    long long n = -1;
    if (!this->ReadInteger(n))
    {
      return this->Remaining() == 0
        ? Truncated(section, size, "the file ends after " + std::to_string(used))
        : section + ": cell " + std::to_string(cell) + " has no point count";
    }
    ++used;
    if (n < 0 || static_cast<uint64_t>(n) > size - used)
    {
      std::ostringstream msg;
      msg << section << ": cell " << cell << " declares " << n << " points, but "
          << size - used << " of the section's " << size << " values remain";
      return msg.str();
    }
    if (this->Binary)
    {
      this->Position += static_cast<size_t>(4 * n);
    }
    else
    {
      const std::string fault =
        this->SkipValues(section, static_cast<uint64_t>(n), 4, true, used, size);
      if (!fault.empty())
      {
        return fault;
      }
    }
    used += static_cast<uint64_t>(n);
  }
  if (cell != cells)
  {
    std::ostringstream msg;
    msg << section << " declares " << cells << " cells, its values hold " << cell;
    return msg.str();
  }
  return std::string();
}

/// The next integer of a cell list: a word (ascii) or a big-endian int32 (binary, in bounds:
/// see StartBinaryValues).
bool LegacyVTKWalk::ReadInteger(long long& value)
{
  if (this->Binary)
  {
    const auto* b = reinterpret_cast<const unsigned char*>(this->Text.data() + this->Position);
    value = static_cast<int32_t>((uint32_t(b[0]) << 24) | (uint32_t(b[1]) << 16) |
      (uint32_t(b[2]) << 8) | uint32_t(b[3]));
    this->Position += 4;
    return true;
  }
  std::string word;
  const char* end = nullptr;
  if (this->NextWord(word))
  {
    end = word.data() + word.size();
  }
  return end && std::from_chars(word.data(), end, value).ptr == end;
}

/// A version 5 cell section: OFFSETS and CONNECTIVITY arrays (their contents are checked after
/// reading, see CheckReadMesh).
std::string LegacyVTKWalk::SkipOffsetsAndConnectivity(
  const std::string& section, uint64_t offsets, uint64_t connectivity)
{
  for (const auto& part : { std::make_pair("offsets", offsets),
         std::make_pair("connectivity", connectivity) })
  {
    std::string keyword, type;
    if (!this->NextWord(keyword) || ToLower(keyword) != part.first || !this->NextWord(type))
    {
      return this->Remaining() == 0
        ? Truncated(section, part.second, std::string("the file ends before its ") +
            ToUpper(part.first) + " values")
        : section + ": no " + ToUpper(part.first) + " array";
    }
    const int size = LegacyBinarySize(ToLower(type));
    if (size == 0)
    {
      return section + ": unknown " + ToUpper(part.first) + " type '" + type.substr(0, 20) + "'";
    }
    std::string fault = this->SkipValues(
      section + " " + ToUpper(part.first), part.second, size, IsIntegerType(type));
    if (!fault.empty())
    {
      return fault;
    }
  }
  return std::string();
}
} // namespace

namespace
{
const char* const kCellSections[4] = { "vertices", "lines", "polygons", "triangle_strips" };

/// The section keyword `word` stands for: vtkPolyDataReader matches keywords by their first
/// letters, case-insensitively ("POINTSX" is "points").
std::string KeywordOf(const std::string& word)
{
  const std::string lower = ToLower(word);
  for (const char* keyword : { "dataset", "metadata", "field", "points", "vertices", "lines",
         "polygons", "triangle_strips", "point_data", "cell_data" })
  {
    if (lower.compare(0, std::strlen(keyword), keyword) == 0)
    {
      return keyword;
    }
  }
  return lower;
}

/// Moves past a METADATA block (after its keyword): its lines up to an empty one.
void LegacyVTKWalk::SkipMetadata()
{
  std::string line;
  this->NextLine(line);
  while (this->NextLine(line) && !(line.empty() || line == "\r"))
  {
  }
}

/// Moves past a FIELD section (after its keyword) of numeric and string arrays; `done` when it
/// holds an array this walk cannot size (bits, ids), which VTK's reader is then left to read.
/// Moves past `count` strings of a string array (after its line): ascii, one line each; binary,
/// each after its length, in 1, 2, 4 or 8 big-endian bytes whose top two bits tell which.
std::string LegacyVTKWalk::SkipStrings(const std::string& section, uint64_t count)
{
  std::string line;
  this->NextLine(line);
  for (uint64_t i = 0; i < count; ++i)
  {
    const uint64_t remaining = this->Remaining();
    bool complete = remaining > 0;
    if (complete && !this->Binary)
    {
      this->NextLine(line);
      continue;
    }
    const auto* bytes = reinterpret_cast<const unsigned char*>(this->Text.data() + this->Position);
    const int header = complete ? 1 << (3 - (bytes[0] >> 6)) : 0;
    uint64_t length = 0;
    complete = complete && static_cast<uint64_t>(header) <= remaining;
    for (int b = 0; complete && b < header; ++b)
    {
      length = (length << 8) | (b == 0 ? bytes[0] & 0x3f : bytes[b]);
    }
    complete = complete && length <= remaining - header;
    if (!complete)
    {
      return Truncated(section, count, "string " + std::to_string(i) + " is cut short");
    }
    this->Position += static_cast<size_t>(header + length);
  }
  return std::string();
}

std::string LegacyVTKWalk::SkipField(bool& done)
{
  std::string name, word;
  uint64_t arrays = 0;
  if (!this->NextWord(name) || !this->NextWord(word))
  {
    return "truncated: the file ends in a FIELD header";
  }
  if (!ParseCount(word, arrays))
  {
    return "FIELD " + name + ": '" + word.substr(0, 20) + "' is not a count";
  }
  for (uint64_t a = 0; a < arrays; ++a)
  {
    std::string array, components, tuples, type;
    if (this->NextWord(array) && ToLower(array) == "null_array")
    {
      continue;
    }
    const std::string section = "FIELD " + name + " array " + array;
    if (!this->NextWord(components) || !this->NextWord(tuples) || !this->NextWord(type))
    {
      return "truncated: the file ends in the header of " + section;
    }
    uint64_t c = 0, t = 0;
    if (!ParseCount(components, c) || !ParseCount(tuples, t))
    {
      return section + ": no valid component and tuple counts";
    }
    const int size = LegacyBinarySize(ToLower(type));
    const bool strings = ToLower(type) == "string" || ToLower(type) == "utf8_string";
    if (size == 0 && !strings && !IsUnsizedLegacyType(ToLower(type)))
    {
      return section + ": unknown type '" + type.substr(0, 20) + "'";
    }
    done = size == 0 && !strings; // a type this walk cannot size: VTK's reader is left to it
    if (done)
    {
      break;
    }
    if (c > this->Text.size() || t > this->Text.size())
    {
      return Truncated(section, std::max(c, t), "more than the file's size");
    }
    const std::string fault = strings ? this->SkipStrings(section, c * t)
                                      : this->SkipValues(section, c * t, size, IsIntegerType(type));
    if (!fault.empty())
    {
      return fault;
    }
    const size_t next = this->Position;
    if (!this->NextWord(word) || KeywordOf(word) != "metadata")
    {
      this->Position = next;
      continue;
    }
    this->SkipMetadata();
  }
  return std::string();
}

std::string LegacyVTKWalk::Run(AnimSegFileChecks::DeclaredCounts& declared)
{
  // "# vtk DataFile Version x.y", a title, ASCII or BINARY (vtkPolyDataReader::IsFilePolyData
  // checked that the file holds POLYDATA). The version is read as vtkDataReader reads it, which
  // takes an unreadable one for version 0 (cell lists in the format of versions < 5).
  std::string line;
  const std::string signature = "# vtk DataFile Version";
  if (!this->NextLine(line) || line.compare(0, signature.size(), signature) != 0)
  {
    return std::string();
  }
  int minorVersion = 0;
  if (std::sscanf(line.c_str() + signature.size(), "%d.%d", &this->MajorVersion, &minorVersion) != 2)
  {
    this->MajorVersion = 0;
  }
  this->NextLine(line);
  std::string word;
  if (!this->NextWord(word))
  {
    return std::string();
  }
  // vtkDataReader compares keywords by their first letters.
  this->Binary = ToLower(word).compare(0, 6, "binary") == 0;
  bool done = false;
  while (!done && this->NextWord(word))
  {
    const std::string fault = this->ReadSection(KeywordOf(word), declared, done);
    if (!fault.empty())
    {
      return fault;
    }
  }
  // A file that ends before its points (VTK 9.1's reader dereferences what it did not read).
  return done || declared.Points >= 0 ? std::string() : "truncated: the file ends before POINTS";
}

/// One section of the walk, starting at its keyword; `done` when the walk stops here.
std::string LegacyVTKWalk::ReadSection(
  const std::string& keyword, AnimSegFileChecks::DeclaredCounts& declared, bool& done)
{
  std::string first, second;
  if (keyword == "dataset")
  {
    this->NextWord(first);
    return std::string();
  }
  if (keyword == "metadata")
  {
    this->SkipMetadata();
    return std::string();
  }
  if (keyword == "field")
  {
    return this->SkipField(done);
  }
  this->NextWord(first);
  uint64_t a = 0, b = 0;
  if (!ParseCount(first, a))
  {
    done = true;
    return keyword == "points" || keyword == "point_data" || keyword == "cell_data"
      ? ToUpper(keyword) + ": '" + first.substr(0, 20) + "' is not a count"
      : std::string();
  }
  if (keyword == "points")
  {
    this->NextWord(second);
    const int size = LegacyBinarySize(ToLower(second));
    if (size == 0 && !IsUnsizedLegacyType(ToLower(second)))
    {
      return "POINTS: unknown type '" + second.substr(0, 20) + "'";
    }
    done = this->Binary && size == 0; // a type this walk cannot size: VTK's reader is left to it
    declared.Points = static_cast<vtkIdType>(std::min<uint64_t>(a, this->Text.size()));
    const std::string section = "POINTS " + first;
    return done ? std::string()
                : a > this->Text.size() ? Truncated(section, a, "more than the file's size")
                                        : this->SkipValues(section, 3 * a, size, IsIntegerType(second));
  }
  for (int k = 0; k < 4; ++k)
  {
    if (keyword == kCellSections[k])
    {
      this->NextWord(second);
      if (!ParseCount(second, b))
      {
        return ToUpper(keyword) + ": '" + second.substr(0, 20) + "' is not a count";
      }
      const std::string section = ToUpper(keyword) + " " + first + " " + second;
      if (this->MajorVersion < 5)
      {
        declared.Cells[k] = static_cast<vtkIdType>(std::min<uint64_t>(a, this->Text.size()));
        return this->CheckLegacyCellList(section, a, b);
      }
      declared.Cells[k] = static_cast<vtkIdType>(std::min<uint64_t>(a, this->Text.size())) - 1;
      declared.Cells[k] = std::max<vtkIdType>(declared.Cells[k], 0);
      return this->SkipOffsetsAndConnectivity(section, a, b);
    }
  }
  // The attributes: their FIELD arrays are walked on (VTK 9.1's reader reads a corrupted one
  // from uninitialised memory); SCALARS, VECTORS and the other kinds stop the walk. VTK's
  // reader checks the attributes' counts against the geometry's.
  done = keyword != "point_data" && keyword != "cell_data";
  return std::string();
}

std::string DescribeCellKind(int kind)
{
  static const char* const names[4] = { "vertex cell", "line", "polygon", "triangle strip" };
  return names[kind];
}

/// "" when `cells` is a well-formed cell array (offsets from 0, never decreasing, ending at the
/// connectivity's size) whose point ids are all in [0, points); else the fault.
std::string CheckCellArray(vtkCellArray* cells, vtkIdType points, int kind)
{
  const vtkIdType count = cells->GetNumberOfCells();
  const vtkIdType ids = cells->GetNumberOfConnectivityIds();
  std::ostringstream msg;
  if (cells->GetOffsetsArray()->GetNumberOfValues() == 0)
  {
    // No offsets at all (not even the leading 0): no cells, so there must be no ids either.
    if (ids != 0)
    {
      msg << "the " << DescribeCellKind(kind) << " cells have " << ids
          << " point ids but no offsets";
    }
    return msg.str();
  }
  auto check = [&](const auto* offsets, const auto* connectivity) {
    if (count < 0 || offsets[0] != 0 || offsets[count] != ids)
    {
      msg << "the " << DescribeCellKind(kind) << " offsets do not match the " << ids
          << " point ids";
      return;
    }
    for (vtkIdType c = 0; c < count; ++c)
    {
      if (offsets[c + 1] < offsets[c] || offsets[c + 1] > ids)
      {
        msg << "the " << DescribeCellKind(kind) << " offsets decrease or pass the " << ids
            << " point ids at " << DescribeCellKind(kind) << " " << c;
        return;
      }
      for (auto k = offsets[c]; k < offsets[c + 1]; ++k)
      {
        if (connectivity[k] < 0 || connectivity[k] >= points)
        {
          msg << DescribeCellKind(kind) << " " << c << " refers to point " << connectivity[k]
              << ", but the file has " << points << " points";
          return;
        }
      }
    }
  };
  if (cells->IsStorage64Bit())
  {
    check(cells->GetOffsetsArray64()->GetPointer(0), cells->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    check(cells->GetOffsetsArray32()->GetPointer(0), cells->GetConnectivityArray32()->GetPointer(0));
  }
  return msg.str();
}
} // namespace

//------------------------------------------------------------------------------
std::string AnimSegFileChecks::CheckLegacyVTKBeforeReading(
  const std::string& fileName, const std::string& contents, DeclaredCounts& declared)
{
  declared = DeclaredCounts();
  const std::string fault = LegacyVTKWalk(contents).Run(declared);
  return fault.empty() ? fault : "malformed VTK file " + Quote(fileName) + ": " + fault;
}

//------------------------------------------------------------------------------
std::string AnimSegFileChecks::CheckSTLBeforeReading(
  const std::string& fileName, const std::string& contents)
{
  // vtkSTLReader tells ASCII from binary this way.
  if (vtksys::SystemTools::DetectFileType(fileName.c_str()) == vtksys::SystemTools::FileTypeText)
  {
    return std::string();
  }
  const std::string malformed = "malformed STL file " + Quote(fileName) + ": ";
  const uint64_t size = contents.size();
  if (size < 84)
  {
    return malformed + "a binary STL file has at least 84 bytes (header and triangle count), " +
      "this one " + std::to_string(size);
  }
  const auto* b = reinterpret_cast<const unsigned char*>(contents.data() + 80);
  const uint64_t triangles = uint64_t(b[0]) | (uint64_t(b[1]) << 8) | (uint64_t(b[2]) << 16) |
    (uint64_t(b[3]) << 24);
  // vtkSTLReader reads to the end of the file whatever the count says, and allocates by it.
  const uint64_t expected = 84 + 50 * triangles;
  if (expected != size)
  {
    return malformed + "its header declares " + std::to_string(triangles) + " triangles (" +
      std::to_string(expected) + " bytes), the file has " + std::to_string(size) + " bytes" +
      (size < expected ? " (truncated)" : "");
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string AnimSegFileChecks::CheckReadMesh(const std::string& fileName,
  const std::string& format, vtkPolyData* mesh, const DeclaredCounts& declared)
{
  const std::string malformed = "malformed " + format + " file " + Quote(fileName) + ": ";
  const vtkIdType points = mesh->GetNumberOfPoints();
  if (declared.Points >= 0 && points != declared.Points)
  {
    return malformed + "truncated: the header declares " + std::to_string(declared.Points) +
      " points, " + std::to_string(points) + " were read";
  }
  vtkCellArray* cells[4] = { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(),
    mesh->GetStrips() };
  for (int k = 0; k < 4; ++k)
  {
    const vtkIdType read = cells[k] ? cells[k]->GetNumberOfCells() : 0;
    if (declared.Cells[k] >= 0 && read != declared.Cells[k])
    {
      return malformed + "truncated: the header declares " + std::to_string(declared.Cells[k]) +
        " " + ToUpper(kCellSections[k]) + ", " + std::to_string(read) + " were read";
    }
    const std::string fault = cells[k] ? CheckCellArray(cells[k], points, k) : std::string();
    if (!fault.empty())
    {
      return malformed + fault;
    }
  }
  return std::string();
}
