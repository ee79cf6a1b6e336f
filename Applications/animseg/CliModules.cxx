#include "CliModules.h"
#include "CliProcess.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace animseg_cli
{
namespace
{
/// The module folder: ANIMSEG_CLI_MODULE_DIR relative to the running executable's folder.
std::filesystem::path ModuleFolder()
{
  return std::filesystem::path(ExecutableFolder()) / ANIMSEG_CLI_MODULE_DIR;
}
} // namespace

void* CliModuleSymbol(const std::string& module, const char* symbol, bool global)
{
  static std::mutex mutex;
  static std::map<std::string, void*> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  void*& handle = loaded[module];
  const std::string file = (ModuleFolder() / ("lib" + module + ".so")).lexically_normal().string();
  if (!handle)
  {
    handle = dlopen(file.c_str(), RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL));
    if (!handle)
    {
      const char* reason = dlerror();
      throw std::runtime_error("the command-line module lib" + module +
        ".so of this installation is missing or broken: " + (reason ? reason : file));
    }
  }
  void* address = dlsym(handle, symbol);
  if (!address)
  {
    throw std::runtime_error("the command-line module " + file + " has no " + symbol);
  }
  return address;
}
} // namespace animseg_cli
