#include "ehs/tune/methods.hpp"

#include "ehs/config/json_reader.hpp"
#include "ehs/optimizers/nlopt_adapter.hpp"
#include "ehs/tune/ceres_search.hpp"

namespace ehs {

namespace {

std::vector<MethodInfo> build() {
  std::vector<MethodInfo> v;
  // NLopt: a method that is not re-entrant (global RNG, qsort_r fallback) runs alone.
  for (const auto& m : nlopt_methods())
    v.push_back({m.name, std::string("NLopt ") + m.summary, MethodLibrary::nlopt, m.constraints,
                 m.reentrant ? ThreadSafety::basic : ThreadSafety::none});
  // Ceres keeps all its state in the solve.
  for (const auto& m : ceres_methods()) v.push_back({m.name, m.summary, MethodLibrary::ceres, false, ThreadSafety::basic});
  return v;
}

}  // namespace

const char* name_of(ThreadSafety t) {
  switch (t) {
    case ThreadSafety::none: return "none";
    case ThreadSafety::basic: return "basic";
    case ThreadSafety::constant: return "constant";
  }
  return "?";
}

const std::vector<MethodInfo>& all_methods() {
  static const std::vector<MethodInfo> v = build();
  return v;
}

const MethodInfo* find_method(const std::string& name) {
  for (const auto& m : all_methods())
    if (m.name == name) return &m;
  return nullptr;
}

bool is_method(const std::string& name) { return find_method(name) != nullptr; }

ThreadSafety method_thread_safety(const std::string& name) {
  const MethodInfo* m = find_method(name);
  return m ? m->thread_safety : ThreadSafety::none;
}

std::string unknown_method_message(const std::string& name, const std::string& where) {
  std::vector<std::string> names;
  for (const auto& m : all_methods()) names.push_back(m.name);
  const std::string near = closest_name(name, names);
  return (where.empty() ? "" : where + ": ") + "is \"" + name + "\" (expected a method of `ehstune methods`)" +
         (near.empty() ? "" : "; did you mean \"" + near + "\"?");
}

}  // namespace ehs
