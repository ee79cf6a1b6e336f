// The command-line module AnimSegCliRendering (CliModules.h): the commands that draw. Its C
// entry points run a command on its arguments; the CLI's own helpers (CommandLine, CliSupport,
// CliInput, CliOutputs) are the executable's, exported to its modules.
#include "Commands.h"

extern "C"
{
  int AnimSegCliRunRender(const animseg_cli::Arguments* arguments)
  {
    return animseg_cli::RunRender(*arguments);
  }

  int AnimSegCliRunView(const animseg_cli::Arguments* arguments)
  {
    return animseg_cli::RunView(*arguments);
  }
}
