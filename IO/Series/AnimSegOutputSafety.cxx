#include "AnimSegOutputSafety.h"

#include "AnimSegIOUtilities.h"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace AnimSegOutput
{
namespace
{
using AnimSegIOUtilities::Quote;

/// Whether `inner` is `outer` or lies below it (component-wise, both comparable paths).
bool IsWithin(const fs::path& inner, const fs::path& outer)
{
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
  {
    if (i == inner.end() || *i != *o)
    {
      return false;
    }
  }
  return true;
}
} // namespace

std::string ComparablePath(const std::string& path)
{
  std::error_code ec;
  fs::path absolute = fs::absolute(fs::path(path), ec);
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  if (ec)
  {
    canonical = absolute.lexically_normal();
  }
  std::string text = canonical.string();
  while (text.size() > 1 && text.back() == '/')
  {
    text.pop_back();
  }
  return text;
}

bool PathIsWithin(const std::string& inner, const std::string& outer)
{
  return IsWithin(ComparablePath(inner), ComparablePath(outer));
}

void InputPaths::AddFile(const std::string& file)
{
  if (!file.empty())
  {
    this->Files.push_back(file);
  }
}

void InputPaths::AddFolder(const std::string& folder)
{
  if (!folder.empty() &&
    std::find(this->Folders.begin(), this->Folders.end(), folder) == this->Folders.end())
  {
    this->Folders.push_back(folder);
  }
}

void InputPaths::AddFileAndFolder(const std::string& file)
{
  if (file.empty())
  {
    return;
  }
  this->AddFile(file);
  const fs::path parent = fs::path(file).parent_path();
  this->AddFolder(parent.empty() ? std::string(".") : parent.string());
}

std::string CheckOutputAvoidsInputs(const std::string& output, const InputPaths& inputs)
{
  // The most telling reason first: the very input, then its folder, then containment.
  const fs::path out = ComparablePath(output);
  std::vector<fs::path> files, folders;
  for (const std::string& file : inputs.Files)
  {
    files.push_back(ComparablePath(file));
    if (files.back() == out)
    {
      return "it is the input file " + Quote(file);
    }
  }
  for (const std::string& folder : inputs.Folders)
  {
    folders.push_back(ComparablePath(folder));
    if (folders.back() == out)
    {
      return "it is the input folder " + Quote(folder);
    }
    if (IsWithin(out, folders.back()))
    {
      return "it lies inside the input folder " + Quote(folder);
    }
  }
  for (size_t i = 0; i < folders.size(); ++i)
  {
    if (IsWithin(folders[i], out))
    {
      return "it contains the input folder " + Quote(inputs.Folders[i]);
    }
  }
  for (size_t i = 0; i < files.size(); ++i)
  {
    if (IsWithin(files[i], out))
    {
      return "it contains the input " + Quote(inputs.Files[i]);
    }
  }
  return std::string();
}
} // namespace AnimSegOutput
