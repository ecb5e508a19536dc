/**
 * @file vtkDevelopabilityCheckedSetter.h
 * The setters of the filters' numeric properties: like vtkSetClampMacro they keep the value in
 * its range, but a value outside it (or NaN) is reported as a warning naming the property, the
 * value given and the value used, so that pvpython and C++ callers learn of it. Private to the
 * filters' sources (not wrapped).
 */
#ifndef vtkDevelopabilityCheckedSetter_h
#define vtkDevelopabilityCheckedSetter_h

#include "vtkObject.h"
#include "vtkSetGet.h"

#include <cmath>
#include <sstream>
#include <type_traits>

namespace vtkDevelopabilityCheckedSetter
{

/// Sets @p member of @p self (property @p name) to @p value clamped to [@p minimum, @p maximum];
/// NaN keeps the current value. Warns when the value used is not the value given; calls
/// Modified() when the member changes.
template <class T>
void set(vtkObject* self, const char* name, T value, T minimum, T maximum, T& member)
{
  T used = value;
  bool notANumber = false;
  if constexpr (std::is_floating_point_v<T>)
  {
    notANumber = std::isnan(value);
  }
  if (notANumber)
  {
    used = member;
  }
  else if (value < minimum)
  {
    used = minimum;
  }
  else if (value > maximum)
  {
    used = maximum;
  }
  if (notANumber || used != value)
  {
    std::ostringstream message;
    message.precision(17);
    message << name << " " << value;
    if (notANumber)
    {
      message << " is not a number: keeping " << used << ".";
    }
    else
    {
      message << " is outside its range [" << minimum << ", " << maximum << "]: using " << used
              << ".";
    }
    vtkWarningWithObjectMacro(self, << message.str());
  }
  if (member != used)
  {
    member = used;
    self->Modified();
  }
}

} // namespace vtkDevelopabilityCheckedSetter

/// Defines Class::Set<name>(type) with vtkDevelopabilityCheckedSetter::set over [minimum, maximum].
#define vtkDevelopabilityCheckedSetterMacro(Class, name, type, minimum, maximum)                   \
  void Class::Set##name(type value)                                                                \
  {                                                                                                \
    vtkDevelopabilityCheckedSetter::set<type>(this, #name, value, minimum, maximum, this->name);   \
  }                                                                                                \
  static_assert(true, "a ';' follows the macro")

#endif
