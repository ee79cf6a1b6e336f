#include "AnimSegOutputMarks.h"

#include <cstdint>
#include <cstring>
#include <fstream>

namespace AnimSegOutput
{
namespace
{
const char* const Prefix = "AnimSeg";
/// Larger JSON texts are not ours (a rig's JSON chunk is a few hundred kB).
const std::uint32_t MaximumJSONBytes = 64u << 20;

std::uint32_t BigEndian32(const unsigned char* b)
{
  return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) |
    std::uint32_t(b[3]);
}

std::uint32_t LittleEndian32(const unsigned char* b)
{
  return std::uint32_t(b[0]) | (std::uint32_t(b[1]) << 8) | (std::uint32_t(b[2]) << 16) |
    (std::uint32_t(b[3]) << 24);
}

/// Whether JSON `text` has a member "generator" whose string value starts with "AnimSeg".
bool HasGeneratorMember(const std::string& text)
{
  const std::string key = "\"generator\"";
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1))
  {
    size_t i = at + key.size();
    auto skipSpace = [&]() {
      while (i < text.size() && std::strchr(" \t\r\n", text[i]))
      {
        ++i;
      }
    };
    skipSpace();
    if (i >= text.size() || text[i] != ':')
    {
      continue;
    }
    ++i;
    skipSpace();
    if (text.compare(i, 1 + std::strlen(Prefix), std::string("\"") + Prefix) == 0)
    {
      return true;
    }
  }
  return false;
}

/// PNG: a tEXt chunk "Software" -> "AnimSeg ..." before the image data.
bool PNGCarriesMark(std::ifstream& in)
{
  unsigned char header[8];
  while (in.read(reinterpret_cast<char*>(header), 8))
  {
    const std::uint32_t length = BigEndian32(header);
    const std::string type(reinterpret_cast<char*>(header) + 4, 4);
    if (type == "IDAT" || type == "IEND" || length > (1u << 24))
    {
      return false;
    }
    std::string data(length, '\0');
    if (!in.read(&data[0], length) || !in.seekg(4, std::ios::cur)) // the CRC
    {
      return false;
    }
    const std::string key = std::string(PNGGeneratorKey()) + '\0' + Prefix;
    if (type == "tEXt" && data.compare(0, key.size(), key) == 0)
    {
      return true;
    }
  }
  return false;
}

/// glTF binary: the first chunk is the JSON, whose asset.generator names the writer.
bool GLBCarriesMark(std::ifstream& in)
{
  unsigned char chunk[8];
  if (!in.read(reinterpret_cast<char*>(chunk), 8))
  {
    return false;
  }
  const std::uint32_t length = LittleEndian32(chunk);
  if (std::memcmp(chunk + 4, "JSON", 4) != 0 || length > MaximumJSONBytes)
  {
    return false;
  }
  std::string json(length, '\0');
  return in.read(&json[0], length) && HasGeneratorMember(json);
}
} // namespace

std::string GeneratorName()
{
  return std::string(Prefix) + " " + ANIMSEG_VERSION;
}

const char* PNGGeneratorKey()
{
  return "Software";
}

bool CarriesGeneratorMark(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  char magic[12] = {};
  if (!in.read(magic, sizeof(magic)))
  {
    return false;
  }
  if (std::memcmp(magic, "\x89PNG\r\n\x1a\n", 8) == 0)
  {
    in.seekg(8);
    return PNGCarriesMark(in);
  }
  if (std::memcmp(magic, "glTF", 4) == 0)
  {
    return GLBCarriesMark(in);
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0 || size > static_cast<std::streamoff>(MaximumJSONBytes))
  {
    return false;
  }
  std::string text(static_cast<size_t>(size), '\0');
  in.seekg(0);
  in.read(&text[0], size);
  const size_t first = text.find_first_not_of(" \t\r\n");
  return in && first != std::string::npos && text[first] == '{' && HasGeneratorMember(text);
}
} // namespace AnimSegOutput
