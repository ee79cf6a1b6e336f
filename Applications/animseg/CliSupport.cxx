#include "CliSupport.h"

#include "AnimSegOutputMarks.h"
#include "AnimSegStagedFile.h"

#include "vtkAlgorithm.h"
#include "vtkExecutive.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWriter.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace animseg_cli
{
namespace
{
bool QuietMode = false;

/// "ERROR: In file.cxx, line 12\nvtkClass (0x1234): the message\n\n" -> "the message".
std::string CleanVTKText(const std::string& text)
{
  std::string message = text;
  const size_t marker = message.find("): ");
  if (marker != std::string::npos)
  {
    message = message.substr(marker + 3);
  }
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

class CliOutputWindow : public vtkOutputWindow
{
public:
  static CliOutputWindow* New();
  vtkTypeMacro(CliOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override
  {
    if (!QuietMode)
    {
      std::cerr << text;
    }
  }
  void DisplayErrorText(const char* text) override
  {
    const std::string message = CleanVTKText(text);
    // The executive's "returned failure for request" follows the algorithm's own error.
    if (message.find("returned failure for request") == std::string::npos)
    {
      this->Errors.push_back(message);
    }
  }
  void DisplayWarningText(const char* text) override
  {
    Warning(CleanVTKText(text));
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
};
vtkStandardNewMacro(CliOutputWindow);

CliOutputWindow* TheWindow = nullptr;
} // namespace

void InstallOutputWindow(bool quiet)
{
  QuietMode = quiet;
  // VTK 9.1 also logs every error through vtkLogger on stderr; the CLI prints its own message.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (!TheWindow)
  {
    TheWindow = CliOutputWindow::New();
    vtkOutputWindow::SetInstance(TheWindow);
  }
}

void AddCommonOptions(CommandLine& commandLine)
{
  commandLine.AddOption("threads", "T", "number of threads (0: all cores)", "0");
  commandLine.AddOption("quiet", "", "print no progress on stderr");
}

void ApplyCommonOptions(const CommandLine& commandLine)
{
  const int threads = commandLine.GetInt("threads");
  if (threads < 0)
  {
    throw UsageError("--threads must be 0 (all cores) or positive, got " + std::to_string(threads));
  }
  InstallOutputWindow(commandLine.Has("quiet"));
  if (threads > animseg::MaximumThreadCount)
  {
    Warning("--threads " + std::to_string(threads) + " is more than the most AnimSeg runs; using " +
      std::to_string(animseg::MaximumThreadCount));
  }
  animseg::SetNumberOfThreads(std::min(threads, animseg::MaximumThreadCount));
}

void SetQuiet(bool quiet)
{
  QuietMode = quiet;
}

bool IsQuiet()
{
  return QuietMode;
}

void Progress(const std::string& text)
{
  if (!QuietMode)
  {
    std::cerr << "animseg: " << text << "\n";
  }
}

void Warning(const std::string& text)
{
  if (!QuietMode)
  {
    std::cerr << "animseg: warning: " << text << "\n";
  }
}

std::string CollectedError()
{
  return TheWindow && !TheWindow->Errors.empty() ? TheWindow->Errors.front() : std::string();
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double RunStage(vtkAlgorithm* algorithm, const std::string& stage, int port)
{
  if (TheWindow)
  {
    TheWindow->Errors.clear();
  }
  const auto start = std::chrono::steady_clock::now();
  // A writer writes on Write(); any other algorithm produces on Update().
  auto* writer = vtkWriter::SafeDownCast(algorithm);
  const int ok = writer ? writer->Write() : algorithm->GetExecutive()->Update(port);
  const double seconds = SecondsSince(start);
  const bool failed = !ok || (TheWindow && !TheWindow->Errors.empty());
  if (failed)
  {
    std::string message = TheWindow && !TheWindow->Errors.empty() ? TheWindow->Errors.front()
                                                                   : std::string("failed");
    throw UsageError(stage + ": " + message);
  }
  std::ostringstream line;
  line << std::left << std::setw(21) << stage << " " << std::fixed << std::setprecision(3) << seconds
       << " s";
  Progress(line.str());
  return seconds;
}

namespace
{
std::string Quote(const std::string& text)
{
  std::ostringstream out;
  out << '"';
  for (char c : text)
  {
    switch (c)
    {
      case '"':
        out << "\\\"";
        break;
      case '\\':
        out << "\\\\";
        break;
      case '\n':
        out << "\\n";
        break;
      case '\t':
        out << "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
              << std::dec << std::setfill(' ');
        }
        else
        {
          out << c;
        }
    }
  }
  out << '"';
  return out.str();
}

std::string Number(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

std::string Indent(const std::string& text, int indent)
{
  // Re-indent a nested object's lines.
  std::string result;
  for (char c : text)
  {
    result += c;
    if (c == '\n')
    {
      result += std::string(static_cast<size_t>(indent), ' ');
    }
  }
  return result;
}
} // namespace

void JsonObject::Set(const std::string& key, const std::string& value)
{
  this->Members.emplace_back(key, Quote(value));
}

void JsonObject::Set(const std::string& key, double value)
{
  this->Members.emplace_back(key, Number(value));
}

void JsonObject::Set(const std::string& key, const JsonObject& value)
{
  this->Members.emplace_back(key, value.Text());
}

void JsonObject::Set(const std::string& key, const std::vector<double>& values)
{
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i)
  {
    text += (i ? ", " : "") + Number(values[i]);
  }
  this->Members.emplace_back(key, text + "]");
}

void JsonObject::Set(const std::string& key, const std::vector<JsonObject>& values)
{
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i)
  {
    text += (i ? ",\n  " : "\n  ") + Indent(values[i].Text(), 2);
  }
  this->Members.emplace_back(key, text + (values.empty() ? "]" : "\n]"));
}

std::string JsonObject::Text(int indent) const
{
  std::string text = "{";
  for (size_t i = 0; i < this->Members.size(); ++i)
  {
    text += (i ? ",\n  " : "\n  ") + Quote(this->Members[i].first) + ": " +
      Indent(this->Members[i].second, 2);
  }
  text += this->Members.empty() ? "}" : "\n}";
  return Indent(text, indent);
}

void JsonObject::Write(const std::string& path) const
{
  // The generator member first: the mark by which AnimSeg knows the file as its own.
  JsonObject marked;
  marked.Set("generator", AnimSegOutput::GeneratorName());
  marked.Members.insert(marked.Members.end(), this->Members.begin(), this->Members.end());
  const std::string text = marked.Text() + "\n";
  const std::string error = AnimSegOutput::WriteFileAtomically(
    "report", path, [&text](const std::string& staged) {
      std::ofstream out(staged, std::ios::binary | std::ios::trunc);
      out << text;
      out.close();
      return out ? std::string() : std::string("the write failed (disk full?)");
    });
  if (!error.empty())
  {
    throw UsageError(error);
  }
}
} // namespace animseg_cli
