#include "AnimSegFileChecks.h"

#include "AnimSegIOUtilities.h"

#include "vtkCommand.h"
#include "vtkDataCompressor.h"
#include "vtkLZ4DataCompressor.h"
#include "vtkLZMADataCompressor.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkZLibDataCompressor.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <utility>
#include <vector>

// The checks of VTK XML PolyData files (AnimSegFileChecks::CheckVTPBeforeReading). VTK 9.1's XML
// reader trusts what it reads: a corrupted data header makes its parser divide by zero or read
// through a null pointer, a corrupted base64 character or padding makes its decoder write out of
// bounds, a string array holding more strings than it declares is written past its end, and
// decreasing cell offsets make it walk the connectivity out of bounds. So, before it reads:
// the counts of the markup fit the file's size, every array's binary data header is sane and its
// base64 well formed, string arrays hold no more strings than they declare, and cell offsets
// never decrease.

namespace
{
using AnimSegIOUtilities::ParseCount;
using AnimSegIOUtilities::Quote;

/// One start or end tag of an XML file's markup.
struct Tag
{
  std::string Name;
  bool IsEnd = false;
  std::vector<std::pair<std::string, std::string>> Attributes;

  const std::string* Find(const char* name) const
  {
    for (const auto& attribute : this->Attributes)
    {
      if (attribute.first == name)
      {
        return &attribute.second;
      }
    }
    return nullptr;
  }
};

bool IsNameCharacter(char c)
{
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' ||
    c == '.';
}

/// Parses the tag whose name starts at `p` (after its '<'); `after` receives the position past
/// its '>'. False on markup it cannot read.
bool ParseTag(const std::string& text, size_t p, size_t end, size_t& after, Tag& tag)
{
  tag = Tag();
  auto skipSpace = [&]() {
    while (p < end && std::isspace(static_cast<unsigned char>(text[p])))
    {
      ++p;
    }
  };
  auto readName = [&]() {
    const size_t start = p;
    while (p < end && IsNameCharacter(text[p]))
    {
      ++p;
    }
    return text.substr(start, p - start);
  };
  if (p < end && text[p] == '/')
  {
    tag.IsEnd = true;
    ++p;
  }
  tag.Name = readName();
  for (skipSpace(); p < end && text[p] != '>'; skipSpace())
  {
    if (text[p] == '/')
    {
      ++p;
      continue;
    }
    std::string name = readName();
    skipSpace();
    if (name.empty() || p >= end || text[p] != '=')
    {
      return false;
    }
    ++p;
    skipSpace();
    if (p >= end || (text[p] != '"' && text[p] != '\''))
    {
      return false;
    }
    const size_t close = text.find(text[p], p + 1);
    if (close == std::string::npos || close >= end)
    {
      return false;
    }
    tag.Attributes.emplace_back(std::move(name), text.substr(p + 1, close - p - 1));
    p = close + 1;
  }
  after = p + 1;
  return p < end && !tag.Name.empty();
}

/// The next tag in [position, end), comments, declarations and processing instructions skipped;
/// false at the end or at markup it cannot read (VTK's parser then reports the file).
bool NextTag(const std::string& text, size_t& position, size_t end, Tag& tag)
{
  while (true)
  {
    const size_t open = text.find('<', position);
    if (open == std::string::npos || open + 1 >= end)
    {
      return false;
    }
    const bool comment = text.compare(open, 4, "<!--") == 0;
    if (comment || text[open + 1] == '!' || text[open + 1] == '?')
    {
      const size_t close = comment ? text.find("-->", open + 4) : text.find('>', open);
      if (close == std::string::npos || close >= end)
      {
        return false;
      }
      position = close + 1;
      continue;
    }
    return ParseTag(text, open + 1, end, position, tag);
  }
}

/// The most bytes one byte of data can stand for with VTK's compressor `name` ("" for none).
double MaximumExpansion(const std::string& compressor)
{
  if (compressor.empty())
  {
    return 1.0;
  }
  if (compressor == "vtkZLibDataCompressor")
  {
    return 1032.0; // deflate's limit
  }
  if (compressor == "vtkLZ4DataCompressor")
  {
    return 256.0; // LZ4's limit is about 255
  }
  return 50000.0; // LZMA reaches about 7000 on constant data; a wide margin for it and others
}

/// What the checks of a VTP file's tags need to know.
struct VTPScan
{
  double MaximumValues = 0;  ///< the most values (of at least one byte each) the file can hold
  double Expansion = 1;      ///< the compressor's highest ratio (1: no compressor)
  double Points = 0;         ///< of the current piece
  double Cells = 0;          ///< of the current piece, all kinds
  double CellsOfKind[4] = {}; ///< of the current piece: Verts, Lines, Strips, Polys
  std::string Section;       ///< Points, PointData, CellData, Polys...
  std::string SizeNote;      ///< how MaximumValues was found, for messages
  int WordSize = 4;          ///< of the binary data headers (header_type UInt32 or UInt64)
  bool BigEndian = false;
  bool Compressed = false;
  std::string Compressor;    ///< its class name
  size_t AppendedData = std::string::npos; ///< the first byte after the '_' of <AppendedData>
  bool AppendedBase64 = false;
  std::string AppendedFault; ///< what is wrong with the start of the appended data
};

/// "" when the attribute `name` of `tag` is absent or a count of at most `maximum` values (in
/// `scan`), else the fault; `value` receives the count (`fallback` when absent).
std::string CheckCountAttribute(const Tag& tag, const char* name, double factor,
  const VTPScan& scan, double fallback, double& value)
{
  value = fallback;
  const std::string* text = tag.Find(name);
  if (!text)
  {
    return std::string();
  }
  uint64_t count = 0;
  if (!ParseCount(*text, count))
  {
    return tag.Name + " " + name + "=\"" + text->substr(0, 40) + "\" is not a count";
  }
  value = static_cast<double>(count);
  if (value * factor > scan.MaximumValues)
  {
    std::ostringstream msg;
    msg << tag.Name << " " << name << "=\"" << *text << "\" declares more than the file can hold ("
        << scan.SizeNote << ")";
    return msg.str();
  }
  return std::string();
}

const char* const kCellSections[4] = { "Verts", "Lines", "Strips", "Polys" };

std::string CheckPiece(const Tag& tag, VTPScan& scan)
{
  std::string fault = CheckCountAttribute(tag, "NumberOfPoints", 1.0, scan, 0.0, scan.Points);
  scan.Cells = 0;
  for (int k = 0; k < 4; ++k)
  {
    const std::string attribute = std::string("NumberOf") + kCellSections[k];
    double& count = scan.CellsOfKind[k];
    count = 0;
    if (fault.empty())
    {
      fault = CheckCountAttribute(tag, attribute.c_str(), 1.0, scan, 0.0, count);
    }
    scan.Cells += count;
  }
  return fault;
}

const char* const kVTPTypes[] = { "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32",
  "Int64", "UInt64", "Float32", "Float64", "String", "Bit" };

/// A DataArray's attributes: a known type, 3 components for the points, and its values
/// (components times the piece's points or cells, or its own NumberOfTuples) must fit.
std::string CheckDataArrayAttributes(const Tag& tag, const VTPScan& scan)
{
  const std::string* name = tag.Find("Name");
  const std::string label = tag.Name + " '" + (name ? *name : std::string()) + "' of " + scan.Section;
  const std::string* type = tag.Find("type");
  if (!type || std::find(std::begin(kVTPTypes), std::end(kVTPTypes), *type) == std::end(kVTPTypes))
  {
    return label + " has no valid type ('" + (type ? type->substr(0, 20) : std::string()) + "')";
  }
  double components = 1;
  std::string fault = CheckCountAttribute(tag, "NumberOfComponents", 1.0, scan, 1.0, components);
  if (fault.empty() && scan.Section == "Points" && components != 3)
  {
    return label + " has " + std::to_string(static_cast<long long>(components)) +
      " components (points have 3)";
  }
  const bool perPoint = scan.Section == "Points" || scan.Section == "PointData";
  const double tuples = perPoint ? scan.Points : (scan.Section == "CellData" ? scan.Cells : 0.0);
  double ownTuples = 0;
  if (fault.empty())
  {
    fault = CheckCountAttribute(tag, "NumberOfTuples", components, scan, 0.0, ownTuples);
  }
  if (fault.empty() && components * tuples > scan.MaximumValues)
  {
    std::ostringstream msg;
    msg << label << " declares " << components << " components per tuple, more than the file "
        << "can hold (" << scan.SizeNote << ")";
    fault = msg.str();
  }
  return fault;
}

/// The bytes of binary data at a position of a VTP file, raw or base64-encoded.
class BinaryData
{
public:
  BinaryData(const std::string& text, size_t position, bool base64)
    : Text(text)
    , Position(position)
    , Base64(base64)
  {
  }

  /// The first `count` bytes from the position (decoded from base64 when it is), false when the
  /// file ends before them.
  bool Read(uint64_t count, std::string& bytes) const
  {
    const uint64_t available = this->Text.size() - std::min(this->Position, this->Text.size());
    if (count > available)
    {
      return false;
    }
    if (!this->Base64)
    {
      bytes = this->Text.substr(this->Position, static_cast<size_t>(count));
      return true;
    }
    const uint64_t characters = (count + 2) / 3 * 4;
    if (characters > available)
    {
      return false;
    }
    // '=' ends a unit: none may come before the last group read, nor among the characters the
    // bytes read need (VTK's decoder runs past it otherwise).
    const uint64_t needed = characters - (count % 3 == 0 ? 0 : 3 - count % 3);
    if (std::memchr(this->Text.data() + this->Position, '=', static_cast<size_t>(needed)))
    {
      return false;
    }
    bytes.clear();
    uint32_t group = 0;
    for (uint64_t i = 0; i < characters; ++i)
    {
      group = (group << 6) | Sextet(this->Text[static_cast<size_t>(this->Position + i)]);
      if (i % 4 == 3)
      {
        const char decoded[3] = { static_cast<char>(group >> 16), static_cast<char>(group >> 8),
          static_cast<char>(group) };
        bytes.append(decoded, 3);
        group = 0;
      }
    }
    bytes.resize(static_cast<size_t>(count));
    return true;
  }

  /// The data after the first `headerBytes` bytes, for a header VTK encodes apart from the data
  /// (that of compressed data).
  BinaryData After(uint64_t headerBytes) const
  {
    const uint64_t skip = this->Base64 ? (headerBytes + 2) / 3 * 4 : headerBytes;
    return BinaryData(this->Text,
      static_cast<size_t>(std::min<uint64_t>(this->Position + skip, this->Text.size())), this->Base64);
  }

  /// The bytes left after the position (decoded size for base64).
  uint64_t Available() const
  {
    const uint64_t left = this->Text.size() - std::min(this->Position, this->Text.size());
    return this->Base64 ? left / 4 * 3 : left;
  }

private:
  static uint32_t Sextet(char c)
  {
    if (c >= 'A' && c <= 'Z')
    {
      return static_cast<uint32_t>(c - 'A');
    }
    if (c >= 'a' && c <= 'z')
    {
      return static_cast<uint32_t>(c - 'a' + 26);
    }
    if (c >= '0' && c <= '9')
    {
      return static_cast<uint32_t>(c - '0' + 52);
    }
    return c == '+' ? 62 : (c == '/' ? 63 : 0);
  }

  const std::string& Text;
  size_t Position;
  bool Base64;
};

/// Word `index` of a binary data header.
uint64_t HeaderWord(const std::string& bytes, size_t index, const VTPScan& scan)
{
  uint64_t value = 0;
  for (int b = 0; b < scan.WordSize; ++b)
  {
    const int k = scan.BigEndian ? b : scan.WordSize - 1 - b;
    value = (value << 8) | static_cast<unsigned char>(bytes[index * scan.WordSize + k]);
  }
  return value;
}

/// The header of compressed binary data: [blocks, block size, last block size, compressed size
/// of each block]. Every value VTK's parser divides by, allocates or reads by must be sane.
std::string CheckCompressionHeader(const BinaryData& data, const VTPScan& scan)
{
  std::string bytes;
  if (!data.Read(3 * scan.WordSize, bytes))
  {
    return "its compression header is cut short (truncated)";
  }
  const uint64_t blocks = HeaderWord(bytes, 0, scan);
  const uint64_t blockSize = HeaderWord(bytes, 1, scan);
  const uint64_t lastBlockSize = HeaderWord(bytes, 2, scan);
  if (blocks > data.Available() / scan.WordSize || !data.Read((3 + blocks) * scan.WordSize, bytes))
  {
    return "its compression header declares " + std::to_string(blocks) +
      " blocks, more than the file holds";
  }
  // VTK's parser reads a partial last block of 0 blocks, and divides by the block size.
  if ((blocks == 0 && lastBlockSize != 0) || (blocks > 0 && (blockSize == 0 || lastBlockSize > blockSize)))
  {
    return "its compression header declares blocks of " + std::to_string(blockSize) +
      " bytes, the last of " + std::to_string(lastBlockSize);
  }
  uint64_t compressed = 0;
  for (uint64_t b = 0; b < blocks; ++b)
  {
    const uint64_t size = HeaderWord(bytes, static_cast<size_t>(3 + b), scan);
    const uint64_t expanded = (b + 1 == blocks && lastBlockSize > 0) ? lastBlockSize : blockSize;
    // 64 bytes of slack: a compressor's output for a tiny block is larger than the block.
    if (size > data.Available() || static_cast<double>(expanded) > scan.Expansion * size + 64)
    {
      return "block " + std::to_string(b) + " of its compressed data (" + std::to_string(size) +
        " bytes for " + std::to_string(expanded) + ") does not fit the file or the compressor";
    }
    compressed += size;
  }
  if (compressed > data.Available())
  {
    return "its compressed data (" + std::to_string(compressed) + " bytes) is cut short (truncated)";
  }
  return std::string();
}

bool IsBase64Character(char c)
{
  return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
}

/// "" when [begin, end) of `text` (trailing white space aside; `end` npos: the file's end) is
/// well-formed base64: groups of four characters of its alphabet, '=' only as the padding at the
/// end of a group. VTK 9.1's decoder writes out of bounds on anything else.
std::string CheckBase64(const std::string& text, size_t begin, size_t end)
{
  end = std::min(end, text.size()); // npos: to the end of the file
  begin = std::min(begin, end);
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1])))
  {
    --end;
  }
  if ((end - begin) % 4 != 0)
  {
    return "its base64 data is not made of groups of 4 characters (truncated?)";
  }
  for (size_t group = begin; group < end; group += 4)
  {
    for (size_t k = 0; k < 4; ++k)
    {
      const char c = text[group + k];
      const bool padding = c == '=' && (k == 3 || (k == 2 && text[group + 3] == '='));
      if (!padding && !IsBase64Character(c))
      {
        return "its base64 data has an invalid character at byte " + std::to_string(group + k);
      }
    }
  }
  return std::string();
}

/// Where the binary data of a DataArray starts (format "appended" or "binary"; `binary` false
/// for ascii), and whether it is base64; "" or the fault.
std::string LocateBinaryData(const Tag& tag, size_t tagEnd, const std::string& contents,
  const VTPScan& scan, size_t& position, bool& base64, bool& binary)
{
  const std::string* format = tag.Find("format");
  binary = format && (*format == "appended" || *format == "binary");
  base64 = true;
  if (format && *format == "appended")
  {
    uint64_t offset = 0;
    const std::string* offsetText = tag.Find("offset");
    if (scan.AppendedData == std::string::npos || !offsetText || !ParseCount(*offsetText, offset))
    {
      return "its appended data has no valid offset (or the file no <AppendedData>)";
    }
    position = static_cast<size_t>(std::min<uint64_t>(scan.AppendedData + offset, contents.size()));
    base64 = scan.AppendedBase64;
    // Every base64 unit is whole groups of 4 characters.
    return base64 && offset % 4 != 0 ? "its offset " + std::to_string(offset) +
        " is not at the start of base64 data" : std::string();
  }
  position = tagEnd;
  while (position < contents.size() && std::isspace(static_cast<unsigned char>(contents[position])))
  {
    ++position;
  }
  return binary ? CheckBase64(contents, position, contents.find('<', position)) : std::string();
}

/// The headers of the binary data of a DataArray, whose markup ends at `tagEnd`.
std::string CheckBinaryData(const Tag& tag, size_t tagEnd, const std::string& contents,
  const VTPScan& scan)
{
  size_t position = 0;
  bool base64 = true, binary = false;
  const std::string fault =
    LocateBinaryData(tag, tagEnd, contents, scan, position, base64, binary);
  if (!fault.empty() || !binary)
  {
    return fault;
  }
  const BinaryData data(contents, position, base64);
  if (scan.Compressed)
  {
    return CheckCompressionHeader(data, scan);
  }
  // The size, then that many bytes.
  std::string bytes;
  if (!data.Read(static_cast<uint64_t>(scan.WordSize), bytes))
  {
    return "its data header is cut short (truncated)";
  }
  const uint64_t size = HeaderWord(bytes, 0, scan);
  return data.Read(scan.WordSize + size, bytes)
    ? std::string()
    : "its data header declares " + std::to_string(size) + " bytes, which its data does not hold";
}

/// VTK's decompressor `name`, or null.
vtkSmartPointer<vtkDataCompressor> MakeCompressor(const std::string& name)
{
  if (name == "vtkZLibDataCompressor")
  {
    return vtkSmartPointer<vtkZLibDataCompressor>::New();
  }
  if (name == "vtkLZ4DataCompressor")
  {
    return vtkSmartPointer<vtkLZ4DataCompressor>::New();
  }
  if (name == "vtkLZMADataCompressor")
  {
    return vtkSmartPointer<vtkLZMADataCompressor>::New();
  }
  return nullptr;
}

/// The uncompressed bytes of binary data whose header passed CheckCompressionHeader (or the
/// uncompressed one's); false when they cannot be had (VTK's reader then fails on them too).
bool UncompressedBytes(const BinaryData& data, const VTPScan& scan, std::string& bytes)
{
  std::string header;
  const uint64_t word = static_cast<uint64_t>(scan.WordSize);
  if (!scan.Compressed)
  {
    // One unit: the size, then the data.
    if (!data.Read(word, header) || !data.Read(word + HeaderWord(header, 0, scan), bytes))
    {
      return false;
    }
    bytes.erase(0, static_cast<size_t>(word));
    return true;
  }
  vtkSmartPointer<vtkDataCompressor> compressor = MakeCompressor(scan.Compressor);
  if (!compressor || !data.Read(3 * word, header))
  {
    return false;
  }
  // Its complaints about corrupted data would be shown, without the file's name.
  vtkNew<AnimSegIOUtilities::ErrorCollector> silence;
  compressor->AddObserver(vtkCommand::ErrorEvent, silence);
  const uint64_t blocks = HeaderWord(header, 0, scan);
  std::string compressed;
  uint64_t total = 0;
  if (!data.Read((3 + blocks) * word, header))
  {
    return false;
  }
  for (uint64_t b = 0; b < blocks; ++b)
  {
    total += HeaderWord(header, static_cast<size_t>(3 + b), scan);
  }
  if (!data.After((3 + blocks) * word).Read(total, compressed))
  {
    return false;
  }
  bytes.clear();
  for (uint64_t b = 0, start = 0; b < blocks; ++b)
  {
    const uint64_t size = HeaderWord(header, static_cast<size_t>(3 + b), scan);
    const uint64_t last = HeaderWord(header, 2, scan);
    std::string block(static_cast<size_t>(b + 1 == blocks && last > 0 ? last : HeaderWord(header, 1, scan)), '\0');
    const auto* source = reinterpret_cast<const unsigned char*>(compressed.data() + start);
    if (compressor->Uncompress(source, static_cast<size_t>(size),
          reinterpret_cast<unsigned char*>(&block[0]), block.size()) != block.size())
    {
      return false;
    }
    bytes += block;
    start += size;
  }
  return true;
}

/// A string array's data holds its strings, each ended by a 0; VTK 9.1's reader stores every
/// string it finds, past the end of the array when the data holds more than it declares.
std::string CheckStringCount(const Tag& tag, size_t tagEnd, const std::string& contents,
  const VTPScan& scan)
{
  double components = 1, tuples = 0;
  CheckCountAttribute(tag, "NumberOfComponents", 1.0, scan, 1.0, components);
  const bool perPoint = scan.Section == "Points" || scan.Section == "PointData";
  CheckCountAttribute(tag, "NumberOfTuples", 1.0, scan,
    perPoint ? scan.Points : (scan.Section == "CellData" ? scan.Cells : 0.0), tuples);
  size_t position = 0;
  bool base64 = true, binary = false;
  std::string bytes;
  if (components * tuples == 0 ||
    !LocateBinaryData(tag, tagEnd, contents, scan, position, base64, binary).empty())
  {
    return std::string(); // nothing is read, or CheckBinaryData reported the fault
  }
  double strings = 0;
  if (!binary)
  {
    // ascii: the characters' codes, 0 ending each string
    std::istringstream values(contents.substr(position, contents.find('<', position) - position));
    for (std::string value; values >> value;)
    {
      strings += value == "0" ? 1 : 0;
    }
  }
  else if (UncompressedBytes(BinaryData(contents, position, base64), scan, bytes))
  {
    strings = static_cast<double>(std::count(bytes.begin(), bytes.end(), '\0'));
  }
  if (strings > components * tuples)
  {
    std::ostringstream msg;
    msg << "its data holds " << strings << " strings, more than the " << components * tuples
        << " it declares";
    return msg.str();
  }
  return std::string();
}

/// What the VTKFile and AppendedData tags tell: the compressor, the header words, the byte order,
/// where the appended data starts and how it is encoded.
void ReadFileAttributes(const Tag& file, const std::string& contents, VTPScan& scan)
{
  const std::string* compressor = file.Find("compressor");
  const std::string* headerType = file.Find("header_type");
  const std::string* byteOrder = file.Find("byte_order");
  scan.Compressed = compressor && !compressor->empty();
  scan.Compressor = scan.Compressed ? *compressor : std::string();
  scan.Expansion = MaximumExpansion(scan.Compressed ? *compressor : std::string());
  scan.MaximumValues = static_cast<double>(contents.size()) * scan.Expansion;
  scan.WordSize = headerType && *headerType == "UInt64" ? 8 : 4;
  scan.BigEndian = byteOrder && *byteOrder == "BigEndian";
  std::ostringstream note;
  note << contents.size() << " bytes";
  if (scan.Compressed)
  {
    note << ", compressed by " << *compressor << " at most " << scan.Expansion << " to 1";
  }
  scan.SizeNote = note.str();
  const size_t appended = contents.find("<AppendedData");
  size_t position = appended;
  Tag tag;
  if (appended != std::string::npos && NextTag(contents, position, contents.size(), tag))
  {
    const std::string* encoding = tag.Find("encoding");
    scan.AppendedBase64 = !encoding || *encoding == "base64";
    // VTK's parser takes the first character after white space for the '_' that starts the data.
    while (position < contents.size() && std::isspace(static_cast<unsigned char>(contents[position])))
    {
      ++position;
    }
    scan.AppendedData = position + 1;
    if (position >= contents.size() || contents[position] != '_')
    {
      scan.AppendedFault = "its <AppendedData> does not start with '_'";
    }
  }
}

/// The values of the integer DataArray `tag` (binary by its type and the file's byte order, or
/// ascii); false when they cannot be had or it is not of an integer type.
bool IntegerValues(const Tag& tag, size_t tagEnd, const std::string& contents,
  const VTPScan& scan, std::vector<int64_t>& values)
{
  const std::string& type = *tag.Find("type");
  const bool isSigned = type[0] == 'I';
  int size = 0;
  std::from_chars(type.data() + (isSigned ? 3 : 4), type.data() + type.size(), size);
  size /= 8;
  size_t position = 0;
  bool base64 = true, binary = false;
  std::string bytes;
  if ((type.compare(0, 3, "Int") != 0 && type.compare(0, 4, "UInt") != 0) ||
    !LocateBinaryData(tag, tagEnd, contents, scan, position, base64, binary).empty())
  {
    return false;
  }
  values.clear();
  if (!binary)
  {
    std::istringstream text(contents.substr(position, contents.find('<', position) - position));
    for (long long value = 0; text >> value;)
    {
      values.push_back(value);
    }
    return true;
  }
  if (!UncompressedBytes(BinaryData(contents, position, base64), scan, bytes))
  {
    return false;
  }
  for (size_t v = 0; v + static_cast<size_t>(size) <= bytes.size(); v += static_cast<size_t>(size))
  {
    uint64_t raw = 0;
    for (int b = 0; b < size; ++b)
    {
      const int k = scan.BigEndian ? b : size - 1 - b;
      raw = (raw << 8) | static_cast<unsigned char>(bytes[v + static_cast<size_t>(k)]);
    }
    // Sign-extend the signed types.
    const int shift = 64 - 8 * size;
    values.push_back(isSigned && shift > 0 ? static_cast<int64_t>(raw << shift) >> shift
                                           : static_cast<int64_t>(raw));
  }
  return true;
}

/// The offsets of `cells` cells (each the end of its cell's point ids): VTK 9.1's reader walks
/// the connectivity by them without checking them, so they must never decrease, start at 0 or
/// more, and stay within what the file can hold.
std::string CheckOffsets(const Tag& tag, size_t tagEnd, const std::string& contents,
  const VTPScan& scan, double cells)
{
  std::vector<int64_t> offsets;
  if (cells == 0 || !IntegerValues(tag, tagEnd, contents, scan, offsets))
  {
    return std::string(); // none are read, or VTK's reader cannot read them either
  }
  const size_t used = static_cast<size_t>(std::min<double>(cells, static_cast<double>(offsets.size())));
  for (size_t c = 0; c < used; ++c)
  {
    const int64_t previous = c == 0 ? 0 : offsets[c - 1];
    if (offsets[c] < previous || static_cast<double>(offsets[c]) > scan.MaximumValues)
    {
      return "offset " + std::to_string(c) + " (" + std::to_string(offsets[c]) +
        ") is below the one before it or beyond the file's size";
    }
  }
  return std::string();
}

/// The check of one tag (and, for a DataArray, of its binary data); updates `scan`.
std::string CheckTag(const Tag& tag, size_t tagEnd, const std::string& contents, VTPScan& scan)
{
  if (tag.IsEnd)
  {
    scan.Section = tag.Name == scan.Section ? std::string() : scan.Section;
    return std::string();
  }
  if (tag.Name == "VTKFile")
  {
    ReadFileAttributes(tag, contents, scan);
    return std::string();
  }
  if (tag.Name == "Piece")
  {
    return CheckPiece(tag, scan);
  }
  // String arrays are <Array> elements.
  if (tag.Name != "DataArray" && tag.Name != "Array")
  {
    scan.Section = tag.Name;
    return std::string();
  }
  const std::string fault = CheckDataArrayAttributes(tag, scan);
  if (!fault.empty())
  {
    return fault;
  }
  std::string dataFault = CheckBinaryData(tag, tagEnd, contents, scan);
  const std::string* type = tag.Find("type");
  const std::string* name = tag.Find("Name");
  if (dataFault.empty() && *type == "String")
  {
    dataFault = CheckStringCount(tag, tagEnd, contents, scan);
  }
  // VTK's reader decompresses the field data while it reads the file's information, before its
  // decompressor can be observed (RunVTKReader): corrupted field data is reported here instead.
  size_t position = 0;
  bool base64 = true, binary = false;
  std::string bytes;
  if (dataFault.empty() && scan.Section == "FieldData" && scan.Compressed &&
    LocateBinaryData(tag, tagEnd, contents, scan, position, base64, binary).empty() && binary &&
    !UncompressedBytes(BinaryData(contents, position, base64), scan, bytes))
  {
    dataFault = "its compressed data is corrupted";
  }
  for (int k = 0; k < 4 && dataFault.empty(); ++k)
  {
    if (scan.Section == kCellSections[k] && name && *name == "offsets")
    {
      dataFault = CheckOffsets(tag, tagEnd, contents, scan, scan.CellsOfKind[k]);
    }
  }
  return dataFault.empty() ? dataFault
                           : tag.Name + " '" + (name ? *name : std::string()) + "' of " +
      scan.Section + ": " + dataFault;
}
} // namespace

//------------------------------------------------------------------------------
std::string AnimSegFileChecks::CheckVTPBeforeReading(
  const std::string& fileName, const std::string& contents)
{
  // The markup ends where the appended data begins.
  const size_t appended = contents.find("<AppendedData");
  const size_t end = appended == std::string::npos ? contents.size() : appended;
  VTPScan scan;
  scan.MaximumValues = static_cast<double>(contents.size());
  scan.SizeNote = std::to_string(contents.size()) + " bytes";
  size_t position = 0;
  Tag tag;
  std::string fault;
  while (fault.empty() && NextTag(contents, position, end, tag))
  {
    fault = CheckTag(tag, position, contents, scan);
    fault = fault.empty() ? scan.AppendedFault : fault;
  }
  if (fault.empty() && scan.AppendedData != std::string::npos && scan.AppendedBase64)
  {
    fault = CheckBase64(contents, scan.AppendedData, contents.rfind("</AppendedData>"));
    fault = fault.empty() ? fault : "AppendedData: " + fault;
  }
  return fault.empty() ? fault : "malformed VTP file " + Quote(fileName) + ": " + fault;
}
