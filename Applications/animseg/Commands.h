/**
 * The animseg subcommands. Each takes the arguments after its name and returns the exit code
 * (0 success); usage errors and bad input are thrown as UsageError (exit code 2).
 */
#ifndef animseg_Commands_h
#define animseg_Commands_h

#include <string>
#include <vector>

namespace animseg_cli
{
using Arguments = std::vector<std::string>;

int RunInfo(const Arguments& arguments);
int RunSegment(const Arguments& arguments);
int RunDemo(const Arguments& arguments);
} // namespace animseg_cli

#endif
