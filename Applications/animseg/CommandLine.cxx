#include "CommandLine.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace animseg_cli
{
namespace
{
bool IsOptionWord(const std::string& word)
{
  return word.size() > 2 && word[0] == '-' && word[1] == '-';
}

/// `text` as an int; false when it is not a whole integer in the int range.
bool ParseInt(const std::string& text, int& value)
{
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || parsed < INT_MIN || parsed > INT_MAX)
  {
    return false;
  }
  value = static_cast<int>(parsed);
  return true;
}
} // namespace

CommandLine::CommandLine(std::string command, std::string summary)
  : Name("animseg " + command)
  , Prefix(Name + ": ")
  , Summary(std::move(summary))
{
}

CommandLine CommandLine::ForProgram(std::string program, std::string summary)
{
  CommandLine commandLine("", std::move(summary));
  commandLine.Name = std::move(program);
  commandLine.Prefix.clear();
  return commandLine;
}

void CommandLine::AddOption(const std::string& name, const std::string& valueName,
  const std::string& help, const std::string& defaultValue, bool repeatable)
{
  this->OptionOrder.push_back(name);
  this->Options[name] = Option{ valueName, help, defaultValue, repeatable };
}

void CommandLine::AddPositional(const std::string& name, const std::string& help, bool optional)
{
  this->Positionals.push_back(PositionalArgument{ name, help, optional });
}

bool CommandLine::Parse(const std::vector<std::string>& arguments)
{
  size_t nextPositional = 0;
  for (size_t i = 0; i < arguments.size(); ++i)
  {
    const std::string& word = arguments[i];
    if (word == "--help" || word == "-h")
    {
      std::cout << this->Help();
      return false;
    }
    if (!IsOptionWord(word))
    {
      if (nextPositional >= this->Positionals.size())
      {
        throw UsageError(this->Prefix + "unexpected argument '" + word +
          "' (see " + this->Name + " --help)");
      }
      this->PositionalValues[this->Positionals[nextPositional++].Name] = word;
      continue;
    }
    std::string name = word.substr(2);
    std::string inlineValue;
    bool hasInlineValue = false;
    const size_t equals = name.find('=');
    if (equals != std::string::npos)
    {
      inlineValue = name.substr(equals + 1);
      name = name.substr(0, equals);
      hasInlineValue = true;
    }
    auto found = this->Options.find(name);
    if (found == this->Options.end())
    {
      throw UsageError(this->Prefix + "unknown option --" + name +
        " (see " + this->Name + " --help)");
    }
    const Option& option = found->second;
    std::vector<std::string>& values = this->Values[name];
    if (!values.empty() && !option.Repeatable)
    {
      throw UsageError(this->Prefix + "--" + name + " given twice");
    }
    if (option.ValueName.empty())
    {
      if (hasInlineValue)
      {
        throw UsageError(this->Prefix + "--" + name + " takes no value");
      }
      values.push_back("1");
      continue;
    }
    if (hasInlineValue)
    {
      values.push_back(inlineValue);
    }
    else if (i + 1 < arguments.size() && !IsOptionWord(arguments[i + 1]))
    {
      values.push_back(arguments[++i]);
    }
    else
    {
      throw UsageError(
        this->Prefix + "--" + name + " needs a value " + option.ValueName);
    }
    while (option.Repeatable && i + 1 < arguments.size() && !IsOptionWord(arguments[i + 1]) &&
      nextPositional >= this->Positionals.size())
    {
      values.push_back(arguments[++i]);
    }
  }
  for (size_t p = nextPositional; p < this->Positionals.size(); ++p)
  {
    if (!this->Positionals[p].Optional)
    {
      throw UsageError(this->Prefix + "missing " + this->Positionals[p].Name +
        " (see " + this->Name + " --help)");
    }
  }
  return true;
}

bool CommandLine::Has(const std::string& name) const
{
  auto found = this->Values.find(name);
  return found != this->Values.end() && !found->second.empty();
}

std::string CommandLine::Get(const std::string& name) const
{
  auto found = this->Values.find(name);
  if (found != this->Values.end() && !found->second.empty())
  {
    return found->second.back();
  }
  auto option = this->Options.find(name);
  return option == this->Options.end() ? std::string() : option->second.Default;
}

std::vector<std::string> CommandLine::GetAll(const std::string& name) const
{
  auto found = this->Values.find(name);
  if (found != this->Values.end() && !found->second.empty())
  {
    return found->second;
  }
  std::vector<std::string> defaults;
  std::istringstream words(this->Get(name));
  for (std::string word; words >> word;)
  {
    defaults.push_back(word);
  }
  return defaults;
}

int CommandLine::GetInt(const std::string& name) const
{
  const std::string text = this->Get(name);
  int value = 0;
  if (!ParseInt(text, value))
  {
    throw UsageError(
      this->Prefix + "--" + name + " needs an integer, got '" + text + "'");
  }
  return value;
}

double CommandLine::GetDouble(const std::string& name) const
{
  const std::string text = this->Get(name);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
  {
    throw UsageError(
      this->Prefix + "--" + name + " needs a number, got '" + text + "'");
  }
  return value;
}

std::vector<int> CommandLine::GetInts(const std::string& name) const
{
  std::vector<int> values;
  for (const std::string& text : this->GetAll(name))
  {
    int value = 0;
    if (!ParseInt(text, value))
    {
      throw UsageError(
        this->Prefix + "--" + name + " needs integers, got '" + text + "'");
    }
    values.push_back(value);
  }
  return values;
}

int CommandLine::GetChoice(const std::string& name, const std::map<std::string, int>& choices) const
{
  const std::string value = this->Get(name);
  auto found = choices.find(value);
  if (found == choices.end())
  {
    std::string allowed;
    for (const auto& choice : choices)
    {
      allowed += (allowed.empty() ? "" : ", ") + choice.first;
    }
    throw UsageError("--" + name + " must be one of " + allowed + ", got '" + value + "'");
  }
  return found->second;
}

std::string CommandLine::Positional(const std::string& name) const
{
  auto found = this->PositionalValues.find(name);
  return found == this->PositionalValues.end() ? std::string() : found->second;
}

std::string CommandLine::Help() const
{
  std::ostringstream help;
  help << "usage: " << this->Name;
  for (const PositionalArgument& p : this->Positionals)
  {
    help << (p.Optional ? " [" : " ") << p.Name << (p.Optional ? "]" : "");
  }
  help << " [options]\n\n" << this->Summary << "\n";
  if (!this->Positionals.empty())
  {
    help << "\narguments:\n";
    for (const PositionalArgument& p : this->Positionals)
    {
      help << "  " << p.Name << "\n      " << p.HelpText << "\n";
    }
  }
  help << "\noptions:\n";
  for (const std::string& name : this->OptionOrder)
  {
    const Option& option = this->Options.at(name);
    help << "  --" << name << (option.ValueName.empty() ? "" : " " + option.ValueName) << "\n      "
         << option.HelpText;
    if (!option.Default.empty())
    {
      help << " (default: " << option.Default << ")";
    }
    help << "\n";
  }
  help << "  --help\n      show this help and exit\n";
  return help.str();
}
} // namespace animseg_cli
