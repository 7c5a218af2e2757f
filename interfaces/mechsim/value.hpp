#pragma once
// Typed access by VariableInfo: one Value read or written through the get/set pair of its type, and
// a Value as text and back (scenario files, `--set`, `mechsim describe`, modelDescription.xml start
// values). Header-only so that the host, the FMI code and the conformance kit share one reading.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "mechsim/component.hpp"

namespace mechsim {

inline const EnumerationItem* findItem(const VariableInfo& v, std::int64_t value) noexcept {
  for (const auto& item : v.items)
    if (item.value == value) return &item;
  return nullptr;
}

inline const EnumerationItem* findItem(const VariableInfo& v, const std::string& name) noexcept {
  for (const auto& item : v.items)
    if (item.name == name) return &item;
  return nullptr;
}

// The item names, comma-separated, for messages.
inline std::string itemNames(const VariableInfo& v) {
  std::string list;
  for (const auto& item : v.items) list += (list.empty() ? "" : ", ") + item.name;
  return list;
}

// Float64 with 17 significant digits (round-trips), Int64 in decimal, Boolean as true/false, String as
// is, Enumeration as its item's name (or the number if it names none).
inline std::string valueText(const VariableInfo& v, const Value& value) {
  if (const double* x = std::get_if<double>(&value)) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, *x, std::chars_format::general, 17).ptr);
  }
  if (const std::int64_t* n = std::get_if<std::int64_t>(&value)) {
    if (v.type == VariableType::enumeration)
      if (const EnumerationItem* item = findItem(v, *n)) return item->name;
    return std::to_string(*n);
  }
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

// Reads `text` as a value of v's type: a finite number (Float64), a whole number (Int64), true/false
// (Boolean), an item name (Enumeration) or any text (String). On failure returns false and `why`
// names the variable, its type and the text given.
inline bool parseValue(const VariableInfo& v, const std::string& text, Value& value, std::string& why) {
  const std::string head = "'" + v.name + "' is " + toString(v.type);
  switch (v.type) {
    case VariableType::float64: {
      errno = 0;
      char* end = nullptr;
      const double x = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
      if (text.empty() || errno != 0 || end != text.c_str() + text.size() || !std::isfinite(x)) {
        why = head + ", but '" + text + "' is not a finite number";
        return false;
      }
      value = x;
      return true;
    }
    case VariableType::int64: {
      std::int64_t n = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
      if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
        why = head + ", but '" + text + "' is not a whole number in [-2^63, 2^63)";
        return false;
      }
      value = n;
      return true;
    }
    case VariableType::boolean:
      if (text != "true" && text != "false") {
        why = head + ", but '" + text + "' is neither true nor false";
        return false;
      }
      value = text == "true";
      return true;
    case VariableType::enumeration:
      if (const EnumerationItem* item = findItem(v, text)) {
        value = item->value;
        return true;
      }
      why = head + ", but '" + text + "' is none of its items (" + itemNames(v) + ")";
      return false;
    case VariableType::string:
      value = text;
      return true;
  }
  why = head + ": unknown type";
  return false;
}

// The alternative of Value a variable of type `t` uses, as its index in Value.
inline std::size_t valueIndex(VariableType t) noexcept {
  switch (t) {
    case VariableType::float64: return 0;
    case VariableType::int64:
    case VariableType::enumeration: return 1;
    case VariableType::boolean: return 2;
    case VariableType::string: return 3;
  }
  return 0;
}

// One variable through the set call of its type. A Value in the wrong alternative is refused here
// (Status::error) without calling the component.
inline Status setValue(Component& c, const VariableInfo& v, const Value& value) noexcept {
  if (value.index() != valueIndex(v.type)) return Status::error;
  switch (v.type) {
    case VariableType::float64: return c.setReal(&v.valueRef, 1, &std::get<double>(value));
    case VariableType::int64:
    case VariableType::enumeration: return c.setInt64(&v.valueRef, 1, &std::get<std::int64_t>(value));
    case VariableType::boolean: return c.setBoolean(&v.valueRef, 1, &std::get<bool>(value));
    case VariableType::string: {
      const char* text = std::get<std::string>(value).c_str();
      return c.setString(&v.valueRef, 1, &text);
    }
  }
  return Status::error;
}

inline Status getValue(Component& c, const VariableInfo& v, Value& value) noexcept {
  Status s = Status::error;
  switch (v.type) {
    case VariableType::float64: {
      double x = 0.0;
      s = c.getReal(&v.valueRef, 1, &x);
      value = x;
      break;
    }
    case VariableType::int64:
    case VariableType::enumeration: {
      std::int64_t n = 0;
      s = c.getInt64(&v.valueRef, 1, &n);
      value = n;
      break;
    }
    case VariableType::boolean: {
      bool b = false;
      s = c.getBoolean(&v.valueRef, 1, &b);
      value = b;
      break;
    }
    case VariableType::string: {
      const char* text = nullptr;
      s = c.getString(&v.valueRef, 1, &text);
      try {
        value = std::string(text != nullptr ? text : "");
      } catch (...) {
        return Status::fatal;
      }
      break;
    }
  }
  return s;
}

// A number as a Value of v's type (Int64 and Enumeration: truncated to a whole number, Boolean: x != 0;
// String: its decimal text), and a Value as a number (String: NaN), for code that drives components
// by numbers, such as tests.
inline Value fromNumber(const VariableInfo& v, double x) {
  switch (v.type) {
    case VariableType::float64: return x;
    case VariableType::int64:
    case VariableType::enumeration: return static_cast<std::int64_t>(x);
    case VariableType::boolean: return x != 0.0;
    case VariableType::string: return std::to_string(x);
  }
  return x;
}

inline double toNumber(const Value& value) noexcept {
  if (const double* x = std::get_if<double>(&value)) return *x;
  if (const std::int64_t* n = std::get_if<std::int64_t>(&value)) return static_cast<double>(*n);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
  return std::nan("");
}

}  // namespace mechsim
