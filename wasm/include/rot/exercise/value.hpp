// The values a kind hands to the engine and reads back: what a statement shows, what the student
// answers, what the kind keeps hidden to judge. A small JSON-shaped tree (null, bool, integer,
// floating-point number, string, array, object) with no JSON library behind it, so that a kind
// compiles in about a second: only the engine (engine.cpp) converts it to and from JSON text.
//
// Built like nlohmann::json, on purpose, so the kinds read the same: a braced list whose items are
// all [string, value] pairs is an object, any other braced list an array:
//   Value{{"type", "matrix"}, {"value", {1.0, 0.0, 0.0}}}   → {"type": "matrix", "value": [1, 0, 0]}
// C++ integers stay integers and doubles stay doubles (30 and 30.0 print differently), which keeps
// the engine's output byte for byte what it was when the kinds built nlohmann::json themselves.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rot::exercise {

class Value {
 public:
  enum class Type { Null, Bool, Integer, Number, String, Array, Object };

  Value() = default;
  // Out of line (value.cpp): copies of a tree, inlined into every kind, would double the module.
  Value(const Value&);
  Value(Value&&) noexcept;
  Value& operator=(const Value&);
  Value& operator=(Value&&) noexcept;
  ~Value();
  Value(std::nullptr_t) {}
  Value(bool b) : type_(Type::Bool), bool_(b) {}
  /// Any C++ integer is an integer (not a bool: that has its own constructor).
  template <typename T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  Value(T i) : type_(Type::Integer), integer_(static_cast<int64_t>(i)) {}
  Value(double x) : type_(Type::Number), number_(x) {}
  Value(const char* s) : type_(Type::String), string_(s) {}
  Value(std::string s) : type_(Type::String), string_(std::move(s)) {}
  Value(const std::vector<double>& xs);
  Value(const std::vector<std::string>& xs);
  /// An object if every item is a [string, value] pair, else an array (as nlohmann::json decides).
  Value(std::initializer_list<Value> items);

  static Value array();
  static Value object();

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::Null; }
  bool isString() const { return type_ == Type::String; }
  bool isArray() const { return type_ == Type::Array; }
  bool isObject() const { return type_ == Type::Object; }
  bool isNumeric() const { return type_ == Type::Integer || type_ == Type::Number; }

  /// Items of an array, members of an object (0 otherwise).
  size_t size() const { return items_.size(); }
  /// The i-th item of an array. Throws InvalidInput past the end.
  const Value& operator[](size_t i) const;
  const Value& operator[](int i) const { return (*this)[static_cast<size_t>(i)]; }
  /// The member `key` of an object. Throws InvalidInput if there is none.
  const Value& operator[](const std::string& key) const;
  /// The member `key`, added (null) if missing; a null value becomes an object first.
  Value& operator[](const std::string& key);
  bool contains(const std::string& key) const;
  /// Appends to an array (a null value becomes an array first).
  void push_back(Value v);

  /// The value as T: bool, int, double, std::string (numbers convert between integer and double;
  /// anything else of the wrong type throws InvalidInput).
  template <typename T>
  T get() const;
  /// Shorthand for get<std::string>().
  std::string str() const;

  /// An object's member names, in insertion order (items() gives the values in the same order).
  const std::vector<std::string>& keys() const { return keys_; }
  const std::vector<Value>& items() const { return items_; }

 private:
  Type type_ = Type::Null;
  bool bool_ = false;
  int64_t integer_ = 0;
  double number_ = 0;
  std::string string_;
  std::vector<std::string> keys_;  // objects: the member names, parallel to items_
  std::vector<Value> items_;       // arrays: the items; objects: the members' values
};

template <>
bool Value::get<bool>() const;
template <>
int Value::get<int>() const;
template <>
int64_t Value::get<int64_t>() const;
template <>
double Value::get<double>() const;
template <>
std::string Value::get<std::string>() const;

inline std::string Value::str() const { return get<std::string>(); }

}  // namespace rot::exercise
