// Driver of the core tests (no VTK, no GL): runs the test named on the command line.
#include <cstdio>
#include <cstring>

int TestConvexProxy(int argc, char* argv[]);
int TestReferenceAnalytic(int argc, char* argv[]);
int TestReferenceConvergence(int argc, char* argv[]);
int TestReferenceOpacityCrossing(int argc, char* argv[]);
int TestExrRoundTrip(int argc, char* argv[]);
int TestImageMetrics(int argc, char* argv[]);
int TestBlockGrid(int argc, char* argv[]);
int TestPreIntegration(int argc, char* argv[]);
int TestBrickLayout(int argc, char* argv[]);
int TestReferenceRayTrace(int argc, char* argv[]);
int TestReferenceComponents(int argc, char* argv[]);
int TestStageView(int argc, char* argv[]);
int TestScreenRectangle(int argc, char* argv[]);
int TestErrorTargetSteps(int argc, char* argv[]);
int TestProxyTriangles(int argc, char* argv[]);
int CheckStageExports(int argc, char* argv[]);

int main(int argc, char* argv[])
{
  struct Entry
  {
    const char* Name;
    int (*Run)(int, char*[]);
  };
  const Entry tests[] = { { "TestConvexProxy", TestConvexProxy },
    { "TestReferenceAnalytic", TestReferenceAnalytic },
    { "TestReferenceConvergence", TestReferenceConvergence },
    { "TestReferenceOpacityCrossing", TestReferenceOpacityCrossing },
    { "TestExrRoundTrip", TestExrRoundTrip }, { "TestImageMetrics", TestImageMetrics },
    { "TestBlockGrid", TestBlockGrid }, { "TestPreIntegration", TestPreIntegration },
    { "TestBrickLayout", TestBrickLayout },
    { "TestReferenceRayTrace", TestReferenceRayTrace },
    { "TestReferenceComponents", TestReferenceComponents },
    { "TestStageView", TestStageView },
    { "TestScreenRectangle", TestScreenRectangle },
    { "TestErrorTargetSteps", TestErrorTargetSteps },
    { "TestProxyTriangles", TestProxyTriangles },
    { "CheckStageExports", CheckStageExports } };
  for (const Entry& test : tests)
  {
    if (argc > 1 && std::strcmp(argv[1], test.Name) == 0)
    {
      return test.Run(argc - 1, argv + 1);
    }
  }
  std::fprintf(stderr, "usage: RaystageCoreTests <test>; tests:");
  for (const Entry& test : tests)
  {
    std::fprintf(stderr, " %s", test.Name);
  }
  std::fprintf(stderr, "\n");
  return 2;
}
