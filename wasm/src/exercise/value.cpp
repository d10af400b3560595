#include "rot/exercise/value.hpp"

#include "rot/checks.hpp"

namespace rot::exercise {

namespace {
const char* typeName(Value::Type t) {
  switch (t) {
    case Value::Type::Null:
      return "null";
    case Value::Type::Bool:
      return "a boolean";
    case Value::Type::Integer:
    case Value::Type::Number:
      return "a number";
    case Value::Type::String:
      return "a string";
    case Value::Type::Array:
      return "an array";
    default:
      return "an object";
  }
}
}  // namespace

Value::Value(const Value&) = default;
Value::Value(Value&&) noexcept = default;
Value& Value::operator=(const Value&) = default;
Value& Value::operator=(Value&&) noexcept = default;
Value::~Value() = default;

Value::Value(const std::vector<double>& xs) : type_(Type::Array) {
  for (double x : xs) items_.emplace_back(x);
}
Value::Value(const std::vector<std::string>& xs) : type_(Type::Array) {
  for (const std::string& x : xs) items_.emplace_back(x);
}

Value::Value(std::initializer_list<Value> items) {
  bool pairs = true;
  for (const Value& v : items) pairs = pairs && v.isArray() && v.size() == 2 && v.items_[0].isString();
  if (pairs) {
    type_ = Type::Object;
    for (const Value& v : items) (*this)[v.items_[0].string_] = v.items_[1];
  } else {
    type_ = Type::Array;
    items_.assign(items.begin(), items.end());
  }
}

Value Value::array() {
  Value v;
  v.type_ = Type::Array;
  return v;
}
Value Value::object() {
  Value v;
  v.type_ = Type::Object;
  return v;
}

const Value& Value::operator[](size_t i) const {
  if (!isArray() || i >= items_.size())
    throw InvalidInput("no item " + std::to_string(i) + " in " + typeName(type_));
  return items_[i];
}

const Value& Value::operator[](const std::string& key) const {
  if (isObject())
    for (size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] == key) return items_[i];
  throw InvalidInput("no member \"" + key + "\" in " + typeName(type_));
}

Value& Value::operator[](const std::string& key) {
  if (isNull()) type_ = Type::Object;
  if (!isObject()) throw InvalidInput("cannot add member \"" + key + "\" to " + typeName(type_));
  for (size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) return items_[i];
  keys_.push_back(key);
  items_.emplace_back();
  return items_.back();
}

bool Value::contains(const std::string& key) const {
  if (!isObject()) return false;
  for (const std::string& k : keys_)
    if (k == key) return true;
  return false;
}

void Value::push_back(Value v) {
  if (isNull()) type_ = Type::Array;
  if (!isArray()) throw InvalidInput(std::string("cannot append to ") + typeName(type_));
  items_.push_back(std::move(v));
}

template <>
bool Value::get<bool>() const {
  if (type_ != Type::Bool) throw InvalidInput(std::string("expected a boolean, got ") + typeName(type_));
  return bool_;
}
template <>
double Value::get<double>() const {
  if (type_ == Type::Integer) return static_cast<double>(integer_);
  if (type_ == Type::Number) return number_;
  throw InvalidInput(std::string("expected a number, got ") + typeName(type_));
}
template <>
int64_t Value::get<int64_t>() const {
  if (type_ == Type::Integer) return integer_;
  if (type_ == Type::Number) return static_cast<int64_t>(number_);  // truncated, as nlohmann::json does
  throw InvalidInput(std::string("expected a number, got ") + typeName(type_));
}
template <>
int Value::get<int>() const {
  return static_cast<int>(get<int64_t>());
}
template <>
std::string Value::get<std::string>() const {
  if (type_ != Type::String) throw InvalidInput(std::string("expected a string, got ") + typeName(type_));
  return string_;
}

}  // namespace rot::exercise
