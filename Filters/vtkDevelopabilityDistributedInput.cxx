#include "vtkDevelopabilityDistributedInput.h"

#include "vtkAppendPolyData.h"
#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <stdexcept>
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
} // namespace

WholeInput gatherOnFirstRank(vtkPolyData* piece)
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
    for (vtkPolyData* mesh : pieces)
    {
      append->AddInputData(mesh);
    }
    append->Update();
    whole.surface = append->GetOutput();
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
