#include "vtkDevelopabilityDistributedInput.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkMultiProcessController.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace vtkDevelopabilityDistributedInput
{

namespace
{
vtkMultiProcessController* distributedController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

bool hasPoints(vtkPolyData* mesh)
{
  return mesh && mesh->GetNumberOfPoints() > 0;
}

/// For each point of @p whole (the pieces appended in order, piece k's points from
/// firstPoint[k]), the point it is a partition copy of (itself when none): the first point of an
/// earlier piece at the same position.
std::vector<vtkIdType> partitionCopyTargets(
  vtkPolyData* whole, const std::vector<vtkIdType>& firstPoint, long long& copies)
{
  const vtkIdType n = whole->GetNumberOfPoints();
  std::vector<vtkIdType> target(static_cast<size_t>(n));
  // Per position, its first point and that point's piece.
  std::map<std::array<double, 3>, std::pair<vtkIdType, size_t>> first;
  size_t piece = 0;
  copies = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    while (piece + 1 < firstPoint.size() && p >= firstPoint[piece + 1])
    {
      ++piece;
    }
    std::array<double, 3> x;
    whole->GetPoint(p, x.data());
    const auto found = first.emplace(x, std::make_pair(p, piece)).first->second;
    target[p] = found.second < piece ? found.first : p;
    copies += target[p] != p;
  }
  return target;
}

/// @p whole with each point replaced by its target (partitionCopyTargets()) in the cells; the
/// points that are copies are dropped (their data with them), the others keep their order.
vtkSmartPointer<vtkPolyData> mergedCopies(vtkPolyData* whole, const std::vector<vtkIdType>& target)
{
  const vtkIdType n = whole->GetNumberOfPoints();
  std::vector<vtkIdType> newId(static_cast<size_t>(n), -1);
  vtkIdType kept = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (target[p] == p)
    {
      newId[p] = kept++;
    }
  }
  auto merged = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(whole->GetPoints()->GetDataType());
  points->SetNumberOfPoints(kept);
  vtkPointData* inPD = whole->GetPointData();
  vtkPointData* outPD = merged->GetPointData();
  outPD->CopyAllocate(inPD, kept);
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (newId[p] >= 0)
    {
      points->SetPoint(newId[p], whole->GetPoint(p));
      outPD->CopyData(inPD, p, newId[p]);
    }
  }
  merged->SetPoints(points);
  auto remap = [&](vtkCellArray* cells)
  {
    vtkNew<vtkCellArray> result;
    result->AllocateExact(cells->GetNumberOfCells(), cells->GetNumberOfConnectivityIds());
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    std::vector<vtkIdType> mapped;
    for (cells->InitTraversal(); cells->GetNextCell(count, ids);)
    {
      mapped.assign(ids, ids + count);
      for (vtkIdType& id : mapped)
      {
        id = newId[target[id]];
      }
      result->InsertNextCell(count, mapped.data());
    }
    return result;
  };
  merged->SetVerts(remap(whole->GetVerts()));
  merged->SetLines(remap(whole->GetLines()));
  merged->SetPolys(remap(whole->GetPolys()));
  merged->SetStrips(remap(whole->GetStrips()));
  merged->GetCellData()->ShallowCopy(whole->GetCellData());
  merged->GetFieldData()->ShallowCopy(whole->GetFieldData());
  return merged;
}
} // namespace

WholeInput gatherOnFirstRank(vtkPolyData* piece, bool mergePartitionCopies)
{
  WholeInput whole;
  vtkMultiProcessController* controller = distributedController();
  if (!controller)
  {
    whole.surface = piece;
    return whole;
  }
  constexpr int firstRank = 0;
  // A shallow copy without pipeline information is sent, never the pipeline's own object.
  vtkSmartPointer<vtkPolyData> sent = vtkSmartPointer<vtkPolyData>::New();
  if (piece)
  {
    sent->ShallowCopy(piece);
  }
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  if (!controller->Gather(sent, received, firstRank))
  {
    throw std::runtime_error("gathering the surface's pieces onto the first rank failed");
  }
  whole.computesHere = controller->GetLocalProcessId() == firstRank;
  if (!whole.computesHere)
  {
    return whole;
  }

  std::vector<vtkPolyData*> pieces;
  for (const vtkSmartPointer<vtkDataObject>& object : received)
  {
    vtkPolyData* mesh = vtkPolyData::SafeDownCast(object);
    if (hasPoints(mesh))
    {
      pieces.push_back(mesh);
    }
  }
  if (pieces.empty())
  {
    whole.surface = vtkSmartPointer<vtkPolyData>::New();
  }
  else if (pieces.size() == 1)
  {
    whole.surface = pieces.front(); // one rank holds everything: exactly the serial input
  }
  else
  {
    vtkNew<vtkAppendPolyData> append; // points and cells in rank order
    std::vector<vtkIdType> firstPoint;
    vtkIdType points = 0;
    for (vtkPolyData* mesh : pieces)
    {
      append->AddInputData(mesh);
      firstPoint.push_back(points);
      points += mesh->GetNumberOfPoints();
    }
    append->Update();
    whole.surface = append->GetOutput();
    const std::vector<vtkIdType> target =
      partitionCopyTargets(whole.surface, firstPoint, whole.partitionCopies);
    if (mergePartitionCopies && whole.partitionCopies > 0)
    {
      whole.surface = mergedCopies(whole.surface, target);
      whole.partitionCopiesMerged = true;
    }
  }
  return whole;
}

bool onAnyProcess(bool value)
{
  vtkMultiProcessController* controller = distributedController();
  if (!controller)
  {
    return value;
  }
  const int local = value ? 1 : 0;
  int any = 0;
  if (!controller->AllReduce(&local, &any, 1, vtkCommunicator::LOGICAL_OR_OP))
  {
    throw std::runtime_error("combining a flag over the ranks failed");
  }
  return any != 0;
}

} // namespace vtkDevelopabilityDistributedInput
