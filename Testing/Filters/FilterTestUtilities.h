// Helpers shared by the filter tests: an observer that records VTK errors and warnings, small
// meshes, and point comparisons.
#ifndef FilterTestUtilities_h
#define FilterTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

namespace FilterTest
{

/// Records the error and warning messages of a VTK object (so they are not printed).
class MessageObserver
{
public:
  explicit MessageObserver(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(&MessageObserver::Record);
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  bool ErrorContains(const std::string& text) const
  {
    for (const auto& e : this->Errors)
    {
      if (e.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }

private:
  static void Record(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<MessageObserver*>(clientData);
    (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings)
      .emplace_back(static_cast<const char*>(callData));
  }
  vtkNew<vtkCallbackCommand> Callback;
};

inline vtkSmartPointer<vtkPolyData> MakeSphere(int resolution = 12)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  // The source's point normals stay: the filter must not pass them on (they go stale).
  return sphere->GetOutput();
}

inline vtkSmartPointer<vtkPolyData> MakePolyData(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& cells)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& c : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  mesh->SetPoints(p);
  mesh->SetPolys(polys);
  return mesh;
}

inline vtkDataArray* PointArray(vtkPolyData* data, const char* name)
{
  return data->GetPointData()->GetArray(name);
}

/// Bitwise equality of the points of two data sets, in order.
inline void ExpectSamePoints(vtkPolyData* actual, vtkPolyData* expected)
{
  ASSERT_EQ(actual->GetNumberOfPoints(), expected->GetNumberOfPoints());
  for (vtkIdType p = 0; p < expected->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    actual->GetPoint(p, a);
    expected->GetPoint(p, b);
    EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }
}

} // namespace FilterTest

#endif
