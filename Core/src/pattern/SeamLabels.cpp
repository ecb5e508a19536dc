#include "pattern/SeamLabels.h"

#include <algorithm>
#include <cmath>

namespace developability
{
namespace pattern
{

std::vector<int> labelSeamRuns(const std::vector<BoundaryEdge>& edges,
  const std::vector<std::vector<int>>& runs, CuttingPatternSummary& summary)
{
  // A run and its partner run share a seam label a<n>.
  std::vector<int> labelOfRun(runs.size(), -1);
  for (size_t r = 0; r < runs.size(); ++r)
  {
    if (labelOfRun[r] < 0)
    {
      const int partnerRun = edges[edges[runs[r].front()].partner].run;
      labelOfRun[r] = ++summary.seamLabelPairs;
      if (partnerRun >= 0 && labelOfRun[partnerRun] < 0)
      {
        labelOfRun[partnerRun] = labelOfRun[r];
      }
    }
  }
  return labelOfRun;
}

} // namespace pattern
} // namespace developability
