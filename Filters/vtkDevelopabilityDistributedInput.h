/**
 * @file vtkDevelopabilityDistributedInput.h
 * Private helpers for running the Developability filters under ParaView's distributed engine
 * (`mpiexec -n N pvserver`), where each rank's input is one piece of the surface. The flow, the
 * seam cut and the flattening are global (an energy's minimizer, a spanning tree of the seams, a
 * Cholesky factorization per piece): computing them piece by piece would put seams at the
 * partition boundaries. Strategy: every rank sends its piece to the first rank, which appends the
 * pieces in rank order (the order a serial reader of a partitioned file appends them), computes on
 * the whole surface and holds the whole result; the other ranks' outputs are empty. With one
 * process (builtin session, plain VTK, a pvserver without MPI) nothing is sent and the input is
 * used as it is.
 *
 * Every function here is collective when several processes run: each rank of the global
 * vtkMultiProcessController must call it, in the same order (ParaView executes a pipeline update
 * on every rank, so a filter's RequestData runs on each of them).
 */
#ifndef vtkDevelopabilityDistributedInput_h
#define vtkDevelopabilityDistributedInput_h

#include "vtkSmartPointer.h"

class vtkPolyData;

namespace vtkDevelopabilityDistributedInput
{

/// The whole surface a filter computes on.
struct WholeInput
{
  /// On the computing rank, the whole surface (the input itself when it is not distributed, a new
  /// vtkPolyData appended from the pieces otherwise); null on the other ranks.
  vtkSmartPointer<vtkPolyData> surface;
  /// Whether this rank computes (and holds the result): the first rank, or the only one.
  bool computesHere = true;
  /// Points of a piece at the position of a point of an earlier piece: the copies a partition
  /// makes of its boundary points (merged into that point when asked, else only counted).
  long long partitionCopies = 0;
  /// Whether those copies were merged.
  bool partitionCopiesMerged = false;
};

/// Gathers the pieces of @p piece (may be null or empty on any rank) onto the first rank.
/// Arrays present on every non-empty piece are kept (vtkAppendPolyData). When only one rank holds
/// points, the whole surface is that rank's piece unchanged, so a surface read on one rank gives
/// exactly the serial result. With several pieces, a point at the position of a point of an
/// earlier piece is a copy the partition made (RedistributeDataSet duplicates the points on the
/// partition boundary): with @p mergePartitionCopies it is merged into that point (its cells then
/// use it; coincident points within one piece stay apart), so that the partition boundary is no
/// seam; otherwise the copies are only counted. Throws std::runtime_error when the communication
/// fails.
WholeInput gatherOnFirstRank(vtkPolyData* piece, bool mergePartitionCopies);

/// Whether @p value holds on at least one rank (logical OR over all ranks; @p value when serial).
bool onAnyProcess(bool value);

} // namespace vtkDevelopabilityDistributedInput

#endif
