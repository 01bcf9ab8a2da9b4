/**
 * @file RaystageChecks.h
 * @brief What the tests print and count for a check (header only, plain C++,
 * for the core tests too): "<what>: ok" or "<what>: FAILED", with the figures
 * where there are some, and checks run one after the other.
 */
#ifndef RaystageChecks_h
#define RaystageChecks_h

#include <cstdio>
#include <initializer_list>
#include <string>

namespace raystage_checks
{
/// Prints "<what>: ok" or "<what>: FAILED"; 1 for a failure, else 0.
inline int Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", what.c_str(), ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

/// Prints "FAILED: <what>"; 1 (one failure).
inline int Fail(const std::string& what)
{
  std::printf("FAILED: %s\n", what.c_str());
  return 1;
}

/// As above, with " (got <got>, expected <expected>)" (9 significant digits).
inline int Check(bool ok, const char* what, double got, double expected)
{
  std::printf("%s: %s (got %.9g, expected %.9g)\n", what, ok ? "ok" : "FAILED", got, expected);
  return ok ? 0 : 1;
}

/// Runs the checks in the order given; the sum of the failures they return.
inline int RunChecks(std::initializer_list<int (*)()> checks)
{
  int failures = 0;
  for (int (*check)() : checks)
  {
    failures += check();
  }
  return failures;
}

/**
 * A test's main of checks: runs them in order, prints `passed` or "FAILED" on
 * the last line; the exit code, 0 when no check failed, else 1.
 */
inline int RunTest(std::initializer_list<int (*)()> checks, const char* passed)
{
  const int failures = RunChecks(checks);
  std::printf("%s\n", failures ? "FAILED" : passed);
  return failures ? 1 : 0;
}
} // namespace raystage_checks

#endif
