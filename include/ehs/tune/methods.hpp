#pragma once
/// \file
/// The method registry: every method `--method` accepts (NLopt's and Ceres'), what it is, and
/// what may run concurrently (after pagmo's `thread_safety()`). The batch and the multi-start
/// ask this, not the adapters.

#include <string>
#include <vector>

namespace ehs {

/// What may run at the same time (pagmo's thread_safety levels).
enum class ThreadSafety {
  none,     ///< one run at a time in the process (shared global state, e.g. NLopt's RNG)
  basic,    ///< several runs at once, each on its own problem copy, deterministically
  constant  ///< concurrent calls on one shared instance (no ehstune method needs it)
};
const char* name_of(ThreadSafety t);

enum class MethodLibrary { nlopt, ceres };

struct MethodInfo {
  std::string name, summary;
  MethodLibrary library = MethodLibrary::nlopt;
  bool native_constraints = false;  ///< takes inequality constraints itself (else: augmented Lagrangian or none)
  ThreadSafety thread_safety = ThreadSafety::none;
};

/// Every method, NLopt's first, in the order `ehstune methods` lists them.
const std::vector<MethodInfo>& all_methods();
/// The method called `name`, or null.
const MethodInfo* find_method(const std::string& name);
bool is_method(const std::string& name);
/// `name`'s thread safety; none for an unknown name (the answer that is always safe).
ThreadSafety method_thread_safety(const std::string& name);

/// THE unknown-method error, in the form of every other bad value: `is "x" (expected a method of
/// `ehstune methods`); did you mean "y"?` (the hint only when a name is close), after `where`
/// (an option, or a file and JSON path) and ": " when `where` is not empty.
std::string unknown_method_message(const std::string& name, const std::string& where = "--method");

}  // namespace ehs
