#include "yaml_field.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace afmpc::io::detail {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* kind_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Null:
      return "an empty value";
    default:
      return "nothing";
  }
}

}  // namespace

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string suggestion(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& candidate : allowed) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

void fail_file(const Source& source, const std::string& problem) {
  throw ConfigError(source.file + ": " + problem);
}

const Field::Layer* Field::winning() const {
  for (const Layer& layer : layers_) {
    if (layer.node.IsDefined()) return &layer;
  }
  return nullptr;
}

Field Field::over(const Field& top, const Field& bottom) {
  std::vector<Layer> layers;
  for (const Field* f : {&top, &bottom}) {
    for (const Layer& layer : f->layers_) {
      if (layer.node.IsDefined()) layers.push_back(layer);
    }
  }
  if (layers.empty()) layers.push_back(top.layers_.front());
  return Field(*top.source_, std::move(layers));
}

bool Field::defined() const { return winning() != nullptr; }

const std::string& Field::path() const {
  const Layer* w = winning();
  return w ? w->path : layers_.front().path;
}

std::string Field::location() const {
  const std::string& p = path();
  for (const std::string& key : source_->overridden_keys) {
    if (p == key || p.rfind(key + ".", 0) == 0 || p.rfind(key + "[", 0) == 0) return "--set " + key;
  }
  const Layer* w = winning();
  if (w != nullptr) {
    const YAML::Mark mark = w->node.Mark();
    if (mark.line >= 0) {
      return source_->file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    }
    // No place in the file: a map that a --set made on its way to a deeper key (`mpc` of
    // `--set controllers[0].mpc.horizon.initial=3`, or a scalar entry `- pid` made a map).
    for (const std::string& key : source_->overridden_keys) {
      if (key.rfind(p + ".", 0) == 0 || key.rfind(p + "[", 0) == 0) return "--set " + key;
    }
  }
  return source_->file;
}

void Field::fail(const std::string& problem) const {
  throw ConfigError(location() + ": " + path() + ": " + problem);
}

Field Field::child(const std::string& key) const {
  std::vector<Layer> found;
  for (const Layer& layer : layers_) {
    const YAML::Node& node = layer.node;  // const access never inserts the key
    if (node.IsMap() && node[key]) found.push_back({node[key], child_path(layer.path, key)});
  }
  // Keep one undefined layer when nothing defines the key, for the path of error messages.
  if (found.empty())
    found.push_back({YAML::Node(YAML::NodeType::Undefined), child_path(layers_.front().path, key)});
  return Field(*source_, std::move(found));
}

Field Field::required(const std::string& key, const std::string& expected) const {
  Field c = child(key);
  if (!c.defined())
    c.fail(expected.empty() ? "missing required key" : "missing required key (" + expected + ")");
  return c;
}

void Field::require_keys(std::initializer_list<const char*> keys) const {
  for (const char* key : keys) (void)required(key);
}

Field Field::element(std::size_t i) const {
  const Layer* w = winning();
  return Field(*source_, w->node[i], w->path + "[" + std::to_string(i) + "]");
}

bool Field::is_map() const {
  const Layer* w = winning();
  return w && w->node.IsMap();
}
bool Field::is_sequence() const {
  const Layer* w = winning();
  return w && w->node.IsSequence();
}
bool Field::is_scalar() const {
  const Layer* w = winning();
  return w && w->node.IsScalar();
}

std::size_t Field::sequence_size() const {
  if (!is_sequence()) fail("expected a list, got " + std::string(kind_name(winning()->node)));
  return winning()->node.size();
}

std::vector<std::string> Field::keys() const {
  std::vector<std::string> out;
  const Layer* w = winning();
  if (w && w->node.IsMap()) {
    for (const auto& kv : w->node) out.push_back(kv.first.as<std::string>());
  }
  return out;
}

void Field::expect_map(std::initializer_list<const char*> allowed) const {
  expect_map(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Field::expect_map(const std::vector<std::string>& allowed) const {
  for (const Layer& layer : layers_) {
    if (!layer.node.IsDefined()) continue;
    Field one(*source_, layer.node, layer.path);
    if (!layer.node.IsMap()) one.fail("expected a map, got " + std::string(kind_name(layer.node)));
    for (const auto& kv : layer.node) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        Field bad(*source_, kv.first, child_path(layer.path, key));
        bad.fail("unknown key '" + key + "' (allowed: " + join(allowed) + ")" + suggestion(key, allowed));
      }
    }
  }
}

std::string Field::scalar_text() const {
  const Layer* w = winning();
  if (w == nullptr) fail("missing required key");
  if (!w->node.IsScalar()) fail("expected a scalar, got " + std::string(kind_name(w->node)));
  return w->node.Scalar();
}

double Field::as_number() const {
  const std::string text = scalar_text();
  if (winning()->node.Tag() == "!") fail("expected a number, got the quoted string '" + text + "'");
  static const std::set<std::string> special = {
      ".nan",  ".NaN",  ".NAN",  "nan",   "NaN",   "NAN", ".inf", ".Inf", ".INF",     "+.inf",
      "+.Inf", "+.INF", "-.inf", "-.Inf", "-.INF", "inf", "-inf", "+inf", "infinity", "-infinity"};
  if (special.count(text) != 0) fail("expected a finite number, got " + text);
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) fail("number out of the range of a double: " + text);
  if (ec != std::errc() || ptr != end || text.empty()) fail("expected a number, got '" + text + "'");
  if (!std::isfinite(value)) fail("expected a finite number, got " + text);
  return value;
}

int Field::as_int(int min, int max) const {
  const double value = as_number();
  if (value != std::floor(value)) fail("expected an integer, got " + scalar_text());
  if (value < min || value > max) {
    fail("out of range: got " + scalar_text() + " (allowed: " + std::to_string(min) + " .. " +
         std::to_string(max) + ")");
  }
  return static_cast<int>(value);
}

std::uint64_t Field::as_uint64() const {
  const std::string text = scalar_text();
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
    fail("expected a non-negative integer (0 .. 18446744073709551615), got '" + text + "'");
  }
  return value;
}

bool Field::as_bool() const {
  const std::string text = scalar_text();
  if (text == "true") return true;
  if (text == "false") return false;
  fail("expected true or false, got '" + text + "'");
}

std::string Field::as_string() const { return scalar_text(); }

std::string Field::as_yaml_text() const {
  const Layer* w = winning();
  if (w == nullptr || w->node.IsNull()) fail("missing required key");
  YAML::Emitter out;
  out << YAML::Flow << w->node;
  return out.c_str();
}

std::string Field::as_choice(std::initializer_list<const char*> choices) const {
  return as_choice(std::vector<std::string>(choices.begin(), choices.end()));
}

std::string Field::as_choice(const std::vector<std::string>& choices) const {
  std::string text = scalar_text();
  if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
  fail("unknown value '" + text + "' (allowed: " + join(choices) + ")" + suggestion(text, choices));
}

void Field::read_number(const char* key, double& target) const {
  const Field c = child(key);
  if (c.defined()) target = c.as_number();
}

void Field::read_int(const char* key, int& target, int min, int max) const {
  const Field c = child(key);
  if (c.defined()) target = c.as_int(min, max);
}

void Field::read_bool(const char* key, bool& target) const {
  const Field c = child(key);
  if (c.defined()) target = c.as_bool();
}

}  // namespace afmpc::io::detail
