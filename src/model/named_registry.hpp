#pragma once
// Internal to the core: what the registries of named extensions share (the horizon rules of
// horizon_registry.cpp, the observer laws of observer_registry.cpp): a thread-safe list of
// definitions and the checks of their declared settings. Every definition type D has the members
// `name` and `parameters` (std::vector<ParameterSpec>).
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/named_parameters.hpp"

#if !defined(__GLIBCXX__) || defined(_GLIBCXX_HAS_GTHREADS)
#include <mutex>
#define AFMPC_REGISTRY_THREADS 1
#endif

namespace afmpc::detail {

#ifdef AFMPC_REGISTRY_THREADS
using RegistryMutex = std::mutex;
using RegistryLock = std::lock_guard<std::mutex>;
#else
/// A target without threads (bare-metal newlib: no std::mutex): nothing to lock.
struct RegistryMutex {};
struct RegistryLock {
  explicit RegistryLock(RegistryMutex& /*unused*/) noexcept {}
};
#endif

/// Not empty, and only letters, digits, '_' and the characters of `extra`.
bool is_word(const std::string& text, const char* extra = "");

/// "a, b, c".
std::string joined(const std::vector<std::string>& names);

/// Checks a definition's name and declared settings; `owner` is e.g. "horizon rule 'hysteresis'".
/// Throws std::invalid_argument for a name not of letters, digits, '_' and '-', a key not of
/// letters, digits and '_' or among `shared_keys`, an empty or non-finite range, or a default
/// outside it.
void check_declaration(const std::string& name, const std::vector<ParameterSpec>& declared,
                       const std::string& owner, std::span<const char* const> shared_keys);

/// Each given setting is declared and within its range; `owner` is e.g. "rule 'hysteresis'".
/// Throws ParameterError("<key>", "a setting of <owner> (its own: ..)", "<owner> has no setting
/// '<key>'") or ParameterError("<key>", "[an integer ]in [lo, hi] (description)", "got v").
void check_given(const std::vector<NamedValue>& given, const std::vector<ParameterSpec>& declared,
                 const std::string& owner);

/// The given value of a declared setting, else its default. Throws std::logic_error naming
/// `reader` for a key not declared (a bug in the factory).
double declared_value(const std::vector<NamedValue>& given, const std::vector<ParameterSpec>& declared,
                      std::string_view key, const char* reader);

/// The definitions of one kind, in registration order, the built-in ones first. `kind` names
/// them in messages, e.g. "horizon rule"; D also has a factory `make`. An owner keeps its
/// registry on the heap for the program's life (NamedRegistry<D>& r = *new NamedRegistry<D>(..)
/// in a function-local static): one pointer of static RAM on the firmware instead of the object.
template <class D>
class NamedRegistry {
 public:
  /// `shared_keys`: the keys of the block no definition may declare (static storage).
  NamedRegistry(const char* kind, std::span<const char* const> shared_keys, std::vector<D> builtins)
      : kind_(kind), shared_keys_(shared_keys) {
    for (D& d : builtins) add(std::move(d));
  }
  /// Throws std::invalid_argument as check_declaration(), for a missing factory, or for a name
  /// already registered.
  void add(D definition) {
    const std::string owner = std::string(kind_) + " '" + definition.name + "'";
    check_declaration(definition.name, definition.parameters, owner, shared_keys_);
    if (!definition.make) AFMPC_RAISE(std::invalid_argument(owner + ": no factory"));
    const RegistryLock lock(mutex_);
    for (const auto& d : definitions_) {
      if (d->name == definition.name) AFMPC_RAISE(std::invalid_argument(owner + " is already registered"));
    }
    definitions_.push_back(std::make_shared<const D>(std::move(definition)));
  }
  std::shared_ptr<const D> find(std::string_view name) const {
    const RegistryLock lock(mutex_);
    for (const auto& d : definitions_) {
      if (d->name == name) return d;
    }
    return nullptr;
  }
  std::vector<std::shared_ptr<const D>> all() const {
    const RegistryLock lock(mutex_);
    return definitions_;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& d : all()) out.push_back(d->name);
    return out;
  }
  /// Every declared key, each once, in registration order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& d : all()) {
      for (const ParameterSpec& p : d->parameters) {
        bool seen = false;
        for (const std::string& k : out) seen = seen || k == p.key;
        if (!seen) out.push_back(p.key);
      }
    }
    return out;
  }

 private:
  const char* kind_;  // static storage
  std::span<const char* const> shared_keys_;
  mutable RegistryMutex mutex_;
  std::vector<std::shared_ptr<const D>> definitions_;
};

}  // namespace afmpc::detail
