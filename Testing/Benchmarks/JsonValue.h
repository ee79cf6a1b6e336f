/**
 * A small ordered JSON value for report.json: objects keep their insertion order, numbers are
 * written with 10 significant digits (NaN and infinities as null), arrays of plain values on
 * one line.
 */
#ifndef AnimSegBenchmark_JsonValue_h
#define AnimSegBenchmark_JsonValue_h

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace animseg_benchmark
{
class Json
{
public:
  static Json Object();
  static Json Array();
  static Json Number(double v);
  static Json String(const std::string& s);
  static Json Bool(bool b);

  /// Adds the member `key` to an object.
  Json& Set(const std::string& key, const Json& value);
  Json& Set(const std::string& key, double value) { return this->Set(key, Number(value)); }
  Json& Set(const std::string& key, int value) { return this->Set(key, Number(value)); }
  Json& Set(const std::string& key, bool value) { return this->Set(key, Bool(value)); }
  Json& Set(const std::string& key, const std::string& value)
  {
    return this->Set(key, String(value));
  }
  Json& Set(const std::string& key, const char* value) { return this->Set(key, String(value)); }
  /// Appends `value` to an array.
  Json& Push(const Json& value);

  /// Writes the value, nested lines indented by `indent` + 2 spaces.
  void Write(std::ostream& out, int indent = 0) const;

private:
  bool IsPlain() const { return this->Kind == 'n' || this->Kind == 's' || this->Kind == 'b'; }
  void WriteNumber(std::ostream& out) const;
  void WriteString(std::ostream& out) const;
  void WriteArray(std::ostream& out, int indent) const;
  void WriteObject(std::ostream& out, int indent) const;

  char Kind = 'o'; ///< 'o' object, 'a' array, 'n' number, 's' string, 'b' boolean
  double Value = 0.0;
  std::string Text;
  std::vector<std::pair<std::string, Json>> Members;
  std::vector<Json> Items;
};
} // namespace animseg_benchmark

#endif
