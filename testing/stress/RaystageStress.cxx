// raystage-stress: the hostile-input suite, one case per process.
//   raystage-stress --list            the cases, one a line: name<TAB>group<TAB>quick|slow
//   raystage-stress --case NAME       runs one case; last line: RESULT<TAB>kind<TAB>message
// Exit status 0 for OK and ERROR (a clear message), 1 for BLACK, NAN and WRONG,
// 2 for usage errors. The driver (run_stress.py) adds CRASH and HANG.
#include "StressHarness.h"

#include <cstdio>
#include <cstring>
#include <string>

namespace
{
int List()
{
  for (const stress::Case& c : stress::Registry())
  {
    std::printf("%s\t%s\t%s\n", c.Name.c_str(), c.Group.c_str(), c.Slow ? "slow" : "quick");
  }
  return 0;
}

std::string OneLine(std::string text)
{
  for (char& c : text)
  {
    c = (c == '\n' || c == '\t' || c == '|') ? ' ' : c;
  }
  return text;
}

int RunCase(const std::string& name)
{
  for (const stress::Case& c : stress::Registry())
  {
    if (c.Name == name)
    {
      stress::InstallMessageRecorder();
      const stress::Outcome outcome = c.Run();
      std::printf("RESULT\t%s\t%s\n", outcome.Kind.c_str(), OneLine(outcome.Message).c_str());
      std::fflush(stdout);
      return outcome.Kind == "OK" || outcome.Kind == "ERROR" ? 0 : 1;
    }
  }
  std::fprintf(stderr, "raystage-stress: no case named %s (see --list)\n", name.c_str());
  return 2;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0)
  {
    return List();
  }
  if (argc == 3 && std::strcmp(argv[1], "--case") == 0)
  {
    return RunCase(argv[2]);
  }
  std::fprintf(stderr, "usage: raystage-stress --list | --case NAME\n");
  return 2;
}
