#include "JsonValue.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace animseg_benchmark
{
Json Json::Object()
{
  Json j;
  j.Kind = 'o';
  return j;
}

Json Json::Array()
{
  Json j;
  j.Kind = 'a';
  return j;
}

Json Json::Number(double v)
{
  Json j;
  j.Kind = 'n';
  j.Value = v;
  return j;
}

Json Json::String(const std::string& s)
{
  Json j;
  j.Kind = 's';
  j.Text = s;
  return j;
}

Json Json::Bool(bool b)
{
  Json j;
  j.Kind = 'b';
  j.Value = b ? 1 : 0;
  return j;
}

Json& Json::Set(const std::string& key, const Json& value)
{
  this->Members.emplace_back(key, value);
  return *this;
}

Json& Json::Push(const Json& value)
{
  this->Items.push_back(value);
  return *this;
}

void Json::Write(std::ostream& out, int indent) const
{
  switch (this->Kind)
  {
    case 'n':
      this->WriteNumber(out);
      break;
    case 'b':
      out << (this->Value != 0 ? "true" : "false");
      break;
    case 's':
      this->WriteString(out);
      break;
    case 'a':
      this->WriteArray(out, indent);
      break;
    default:
      this->WriteObject(out, indent);
  }
}

void Json::WriteNumber(std::ostream& out) const
{
  if (std::isfinite(this->Value))
  {
    std::ostringstream s;
    s << std::setprecision(10) << this->Value;
    out << s.str();
  }
  else
  {
    out << "null";
  }
}

void Json::WriteString(std::ostream& out) const
{
  out << '"';
  for (char c : this->Text)
  {
    if (c == '"' || c == '\\')
    {
      out << '\\' << c;
    }
    else if (c == '\n')
    {
      out << "\\n";
    }
    else
    {
      out << c;
    }
  }
  out << '"';
}

void Json::WriteArray(std::ostream& out, int indent) const
{
  const std::string pad(static_cast<size_t>(indent + 2), ' ');
  const bool plain =
    std::all_of(this->Items.begin(), this->Items.end(), [](const Json& j) { return j.IsPlain(); });
  out << "[";
  for (size_t i = 0; i < this->Items.size(); ++i)
  {
    out << (i ? "," : "");
    if (!plain)
    {
      out << "\n" << pad;
    }
    else if (i)
    {
      out << " ";
    }
    this->Items[i].Write(out, indent + 2);
  }
  if (!plain && !this->Items.empty())
  {
    out << "\n" << std::string(static_cast<size_t>(indent), ' ');
  }
  out << "]";
}

void Json::WriteObject(std::ostream& out, int indent) const
{
  const std::string pad(static_cast<size_t>(indent + 2), ' ');
  out << "{";
  for (size_t i = 0; i < this->Members.size(); ++i)
  {
    out << (i ? "," : "") << "\n" << pad << '"' << this->Members[i].first << "\": ";
    this->Members[i].second.Write(out, indent + 2);
  }
  if (!this->Members.empty())
  {
    out << "\n" << std::string(static_cast<size_t>(indent), ' ');
  }
  out << "}";
}
} // namespace animseg_benchmark
