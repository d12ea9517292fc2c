#pragma once
/// @file
/// Error reporting for jawsim. Two kinds, as in Drake:
///  - `InputError`: the user's input is wrong (a file, a parameter). The message names the
///    source (file and line, element or node) and what to do about it. Thrown by
///    `JAWSIM_THROW_UNLESS` style checks at API boundaries; never a crash.
///  - `std::logic_error` from `JAWSIM_ASSERT`: an internal invariant failed (a bug).

#include <sstream>
#include <stdexcept>
#include <string>

namespace jawsim::fem {

/// A problem with user input. `what()` reads "<where>: <problem>. Fix: <fix>".
class InputError : public std::runtime_error {
 public:
  /// @param where  the file (and line, element, node) the problem is in, or the parameter name.
  /// @param problem what is wrong, with the offending value.
  /// @param fix     what the user should change; may be empty.
  InputError(const std::string& where, const std::string& problem, const std::string& fix = "")
      : std::runtime_error(compose(where, problem, fix)), where_(where), problem_(problem), fix_(fix) {}

  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }
  const std::string& fix() const { return fix_; }

 private:
  static std::string compose(const std::string& where, const std::string& problem,
                             const std::string& fix) {
    std::string s = where.empty() ? problem : where + ": " + problem;
    if (!fix.empty()) s += ". Fix: " + fix;
    return s;
  }
  std::string where_, problem_, fix_;
};

namespace internal {
[[noreturn]] inline void throwAssertion(const char* condition, const char* file, int line) {
  std::ostringstream os;
  os << "jawsim internal error: assertion '" << condition << "' failed at " << file << ":" << line
     << ". This is a bug; please report it with the input that triggered it.";
  throw std::logic_error(os.str());
}
}  // namespace internal

}  // namespace jawsim::fem

/// Internal invariant check, active in every build type (cheap checks only, not in inner loops).
#define JAWSIM_ASSERT(condition)                                                     \
  do {                                                                               \
    if (!(condition)) ::jawsim::fem::internal::throwAssertion(#condition, __FILE__, __LINE__); \
  } while (0)

/// Input check at an API boundary: throws `InputError(where, problem, fix)` unless `condition`.
#define JAWSIM_THROW_UNLESS(condition, where, problem, fix)                 \
  do {                                                                      \
    if (!(condition)) throw ::jawsim::fem::InputError((where), (problem), (fix)); \
  } while (0)
