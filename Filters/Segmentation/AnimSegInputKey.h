/**
 * Private helper of the segmentation filters (not wrapped, not installed): the identity of what
 * a cached result was computed from, so that a filter can tell whether its cache is still valid.
 *
 * A filter describes its current input as an InputKey (the VTK objects it read, each with its
 * modification time, in a fixed order, and the parameters that shaped the result) and compares
 * it with the key stored beside its cached result: equal keys mean the cached result is what a
 * new computation would give. The objects are held, so that a freed object's address cannot be
 * taken by a new object and mistaken for the old one.
 */
#ifndef AnimSegInputKey_h
#define AnimSegInputKey_h

#include "vtkDataArray.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace AnimSegCache
{
/// Identity of one VTK object's content: the object (held) and its modification time.
template <class T>
struct ObjectKey
{
  vtkSmartPointer<T> Object;
  vtkMTimeType Time = 0;

  /// Whether `object` is the keyed object, unmodified since Set.
  bool Matches(T* object) const
  {
    return object && object == this->Object && object->GetMTime() == this->Time;
  }
  void Set(T* object)
  {
    this->Object = object;
    this->Time = object ? object->GetMTime() : 0;
  }
  bool operator==(const ObjectKey& other) const
  {
    return this->Object == other.Object && this->Time == other.Time;
  }
};

/// Identity of an array's content for caches: the array and its modification time.
using ArrayKey = ObjectKey<vtkDataArray>;

/// Identity of a filter's input: objects with their modification times, and parameters.
class InputKey
{
public:
  /// Adds an object (nullptr is a valid entry: "no object here").
  InputKey& Add(vtkObject* object)
  {
    this->Objects.emplace_back();
    this->Objects.back().Set(object);
    return *this;
  }

  /// Adds a numeric parameter; its text (doubles in full precision) becomes part of the key.
  template <class T>
  InputKey& AddParameter(T value)
  {
    static_assert(std::is_arithmetic<T>::value, "AddParameterText takes the strings");
    std::ostringstream text;
    text << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
    return this->AddParameterText(text.str());
  }
  /// A string parameter (nullptr is kept apart from ""), separated from the next one.
  InputKey& AddParameterText(const char* value)
  {
    return this->AddParameterText(value ? '"' + std::string(value) + '"' : std::string("null"));
  }
  InputKey& AddParameterText(const std::string& value)
  {
    this->Parameters += value;
    this->Parameters += '\n';
    return *this;
  }

  bool operator==(const InputKey& other) const
  {
    return this->Parameters == other.Parameters && this->Objects == other.Objects;
  }
  bool operator!=(const InputKey& other) const { return !(*this == other); }

  /// Forgets everything: an empty key matches only another empty key.
  void Clear()
  {
    this->Objects.clear();
    this->Parameters.clear();
  }

private:
  std::vector<ObjectKey<vtkObject>> Objects;
  std::string Parameters;
};
} // namespace AnimSegCache

#endif
