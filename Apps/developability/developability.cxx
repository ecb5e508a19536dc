// developability — the command-line program of the Developability filters; one source file per
// command (FlowCommand.cxx, SubdivideCommand.cxx, CutCommand.cxx, FlattenCommand.cxx,
// PipelineCommand.cxx, MetricsCommand.cxx), what they share in CommandLine.h.
//
//   developability flow INPUT [-o OUTPUT] [--energy-type NAME] [--maximum-iterations N]
//                             [--gradient-tolerance T] [--[no-]merge-coincident-points] [--quiet]
//   developability subdivide INPUT [-o OUTPUT] [--number-of-subdivisions N] ...
//   developability cut INPUT [-o OUT.vtp] [--energy-threshold E] [--angle-defect-threshold A]
//                            [--energy-type NAME]
//                            [--length-weight W] [--ruling-weight W] ...   (seams: OUT.seams.vtp)
//   developability flatten INPUT [-o OUT.vtp] [--piece-margin M] [--[no-]resolve-overlaps]
//                                [--svg FILE] [--units U] [--glue-tabs] [--tab-width W]
//                                [--score-lines] [-q]              (layout: OUT.layout.vtp)
//   developability pipeline INPUT --output-dir DIR [flow options] [-q]
//                                flow -> cut -> flatten, DIR/flow.vtp ... pattern.svg, metrics.json
//   developability metrics INPUT [REFERENCE] [--metrics-json FILE] [-q]     (quality metrics)
//
// Reads .obj .ply .stl .vtp .vtk, writes .vtp .obj .ply. Errors go to stderr with exit code 1
// (2 for usage errors).

#include "CommandLine.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <climits>
#include <malloc.h>
#include <unistd.h>

using namespace developability::cli;

namespace
{
/// OpenMP's worker threads wait passively (sleep) between parallel regions unless the user chose
/// a policy: GCC's OpenMP spins for a while after every region by default, and on a machine
/// shared with other work the spinning threads take the core that the thread which has not
/// finished its share needs — measured on 2 cores with one other busy process, the bunny's flow at
/// SubdivisionLevels 1 took 4.5 s on 2 threads against 2.6 s on 1; waiting passively, 2.6 s on
/// both, and unloaded the same speed with less CPU time. The runtime reads its environment when
/// it is loaded, before main() (a variable set from main() comes too late, and one set earlier
/// is lost when the C library takes over the environment): so the program starts itself once
/// more with OMP_WAIT_POLICY=PASSIVE, which costs one more start of the process (a few
/// milliseconds). Should that fail, it goes on with the runtime's default.
void waitPassivelyUnlessChosen(char* argv[])
{
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT"))
  {
    return;
  }
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 0) == 0)
  {
    execv("/proc/self/exe", argv); // returns only on failure
  }
}

/// Freed memory stays with the process for the next allocation. By default the C library maps
/// every block of 128 KiB or more afresh (raising that bound only as blocks are freed) and returns
/// free memory at the heap's top: the flow and Flatten allocate and free arrays and factorizations
/// of that size at every step, and each new mapping is zeroed page by page by the kernel (a fifth
/// of a 66k-vertex Flatten's time). Measured with blocks up to 32 MiB kept in the heap: Flatten of
/// a 66k-vertex boat 5.1 → 4.55 s, the bunny's flow at SubdivisionLevels 1 2.06 → 1.69 s (medians
/// of 3), peak memory within 5 %.
void keepFreedMemoryForReuse()
{
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
}
} // namespace

int main(int argc, char* argv[])
{
  waitPassivelyUnlessChosen(argv);
  keepFreedMemoryForReuse();
  std::vector<std::string> arguments(argv + 1, argv + argc);
  try
  {
    if (arguments.empty() || arguments[0] == "-h" || arguments[0] == "--help" ||
      arguments[0] == "help")
    {
      std::cout << usageText();
      return arguments.empty() ? 2 : 0;
    }
    const std::string command = arguments[0];
    arguments.erase(arguments.begin());
    if (command == "flow")
    {
      return runFlow(arguments);
    }
    if (command == "subdivide")
    {
      return runSubdivide(arguments);
    }
    if (command == "cut")
    {
      return runCut(arguments);
    }
    if (command == "flatten")
    {
      return runFlatten(arguments);
    }
    if (command == "pipeline")
    {
      return runPipeline(arguments);
    }
    if (command == "metrics")
    {
      return runMetrics(arguments);
    }
    throw UsageError{ "unknown command '" + command +
      "' (available: flow, subdivide, cut, flatten, pipeline, metrics)" };
  }
  catch (const UsageError& error)
  {
    std::cerr << "developability: " << error.message << "\n(see developability --help)\n";
    return 2;
  }
  catch (const RunError& error)
  {
    std::cerr << "developability: error: " << error.message << "\n";
    return 1;
  }
  catch (const std::exception& error)
  {
    std::cerr << "developability: error: " << error.what() << "\n";
    return 1;
  }
}
