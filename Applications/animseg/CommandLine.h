/**
 * A small command-line parser for the animseg subcommands: declared options with help text,
 * positional arguments, `--help`, and one clear message for every usage error.
 */
#ifndef animseg_CommandLine_h
#define animseg_CommandLine_h

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace animseg_cli
{
/// A usage error or bad input: main() prints the message on stderr and exits with 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class CommandLine
{
public:
  /// The options of `animseg <command>`: help and messages name it so.
  CommandLine(std::string command, std::string summary);
  /// The options of the program `program` itself (another executable than animseg): the help
  /// names it; usage errors do not start with a name (the program's main prints its own).
  static CommandLine ForProgram(std::string program, std::string summary);

  /// Declares `--name VALUE` (or a flag without value when `valueName` is empty).
  /// Options may be given several times only when `repeatable` (values accumulate, and a repeatable
  /// option also takes every following non-option word: `--segments 10 18 40`).
  void AddOption(const std::string& name, const std::string& valueName, const std::string& help,
    const std::string& defaultValue = std::string(), bool repeatable = false);
  /// Declares a positional argument (required unless `optional`).
  void AddPositional(const std::string& name, const std::string& help, bool optional = false);

  /// Parses the arguments after the subcommand name. @return false when --help was given (the
  /// help has been printed on stdout). Throws UsageError on a usage error.
  bool Parse(const std::vector<std::string>& arguments);

  bool Has(const std::string& name) const;
  std::string Get(const std::string& name) const;
  std::vector<std::string> GetAll(const std::string& name) const;
  /// An int option; a value that is not an integer or out of the int range is a UsageError.
  int GetInt(const std::string& name) const;
  double GetDouble(const std::string& name) const;
  std::vector<int> GetInts(const std::string& name) const;
  /// The value of `name` among `choices` (word -> value); another word is a UsageError listing
  /// the allowed ones.
  int GetChoice(const std::string& name, const std::map<std::string, int>& choices) const;
  std::string Positional(const std::string& name) const;

  std::string Help() const;

private:
  struct Option
  {
    std::string ValueName;
    std::string HelpText;
    std::string Default;
    bool Repeatable = false;
  };
  struct PositionalArgument
  {
    std::string Name;
    std::string HelpText;
    bool Optional = false;
  };
  std::string Name;   ///< "animseg <command>" or the program's name
  std::string Prefix; ///< of usage errors: "animseg <command>: ", or "" for a program
  std::string Summary;
  std::vector<std::string> OptionOrder;
  std::map<std::string, Option> Options;
  std::vector<PositionalArgument> Positionals;
  std::map<std::string, std::vector<std::string>> Values;
  std::map<std::string, std::string> PositionalValues;
};
} // namespace animseg_cli

#endif
