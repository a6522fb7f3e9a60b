#include "core/common/json_view.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace cogddn::core {

namespace {
const char* type_name(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}
}  // namespace

JsonView JsonView::operator[](const char* key) const {
  if (!j_->is_object())
    fail(std::string("expected an object with \"") + key + "\", got " + type_name(*j_));
  auto it = j_->find(key);
  if (it == j_->end()) fail(std::string("missing \"") + key + "\"");
  return JsonView(*it, path_.empty() ? key : path_ + "." + key);
}

std::optional<JsonView> JsonView::get(const char* key) const {
  if (!j_->is_object()) fail(std::string("expected an object, got ") + type_name(*j_));
  auto it = j_->find(key);
  if (it == j_->end() || it->is_null()) return std::nullopt;
  return JsonView(*it, path_.empty() ? key : path_ + "." + key);
}

JsonView JsonView::at(size_t i) const {
  if (!j_->is_array()) fail(std::string("expected an array, got ") + type_name(*j_));
  if (i >= j_->size()) fail("index " + std::to_string(i) + " out of range");
  return JsonView((*j_)[i], path_ + "[" + std::to_string(i) + "]");
}

size_t JsonView::size() const {
  if (!j_->is_array()) fail(std::string("expected an array, got ") + type_name(*j_));
  return j_->size();
}

double JsonView::number() const {
  if (!j_->is_number()) fail(std::string("expected a number, got ") + type_name(*j_));
  const double v = j_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonView::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "value " << v << " outside [" << lo << ", " << hi << "]";
    fail(os.str());
  }
  return v;
}

long JsonView::integer() const {
  if (!j_->is_number()) fail(std::string("expected an integer, got ") + type_name(*j_));
  const double v = j_->get<double>();
  if (v != std::floor(v) || std::abs(v) > 9.0e15) fail("expected an integer");
  return long(v);
}

bool JsonView::boolean() const {
  if (!j_->is_boolean()) fail(std::string("expected true or false, got ") + type_name(*j_));
  return j_->get<bool>();
}

std::string JsonView::str() const {
  if (!j_->is_string()) fail(std::string("expected a string, got ") + type_name(*j_));
  return j_->get<std::string>();
}

Result<Json> parse_json_text(std::string_view text, const std::string& source) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    return Error{source,
                 std::string("invalid JSON at byte ") + std::to_string(e.byte) + ": " + e.what()};
  } catch (const Json::exception& e) {
    // A number beyond double's range ("1E624") is out_of_range, not a parse_error.
    return Error{source, std::string("invalid JSON: ") + e.what()};
  }
}

Result<std::string> read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open file"};
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Error{path, "read error"};
  return ss.str();
}

Result<Json> read_json_file(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  return parse_json_text(*text, path);
}

}  // namespace cogddn::core
