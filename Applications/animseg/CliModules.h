/**
 * Loadable parts of the command line. The commands that draw (render, view) need VTK's OpenGL
 * and X libraries, and a run under mpirun needs MPI: many more shared libraries, whose dynamic
 * linking would double the start of every command. They are modules in the folder
 * ANIMSEG_CLI_MODULE_DIR relative to the executable (lib/animseg beside bin/, in the build tree
 * and installed), opened by the commands that use them.
 */
#ifndef animseg_CliModules_h
#define animseg_CliModules_h

#include <string>

namespace animseg_cli
{
/// The address of the C symbol `symbol` of the command-line module `module` (the library
/// lib<module>.so in the module folder), which is loaded on first use and stays loaded.
/// `global`: its symbols serve the libraries it loads later (MPI's own plugins need that).
/// Throws std::runtime_error naming the file and the loader's message when it cannot.
void* CliModuleSymbol(const std::string& module, const char* symbol, bool global = false);
} // namespace animseg_cli

#endif
