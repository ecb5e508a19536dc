// Unit tests of vtkDevelopabilityAlgorithm, the base of the four Developability filters: what it
// owns is checked on each of them (class hierarchy, empty input on every port, vertex/line-only
// input, non-manifold input reported with the filter's verb and every output emptied, abort).

#include "vtkDevelopabilityAlgorithm.h"
#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilityFlowFilter.h"
#include "vtkDevelopabilitySeamCutFilter.h"
#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using FilterTest::MakePolyData;
using FilterTest::MessageObserver;

/// One of the four filters, as the base sees it, and the wording of its messages.
struct FilterCase
{
  std::string name;
  std::function<vtkSmartPointer<vtkDevelopabilityAlgorithm>()> make;
  int outputPorts;
  std::string invalidMesh;  ///< the lead of an invalid-input error
  std::string surfacesOnly; ///< the end of the ignored-cells warning
};

std::vector<FilterCase> AllFilters()
{
  return {
    { "Flow",
      []
      {
        auto flow = vtkSmartPointer<vtkDevelopabilityFlowFilter>::New();
        flow->SetMaximumIterations(20);
        flow->SetSubdivisionLevels(0);
        return vtkSmartPointer<vtkDevelopabilityAlgorithm>(flow);
      },
      1, "Cannot run Developability Flow on this mesh: ", "only surfaces flow." },
    { "Subdivide",
      []
      {
        auto subdivide = vtkSmartPointer<vtkDevelopabilitySubdivideFilter>::New();
        subdivide->SetNumberOfSubdivisions(2);
        return vtkSmartPointer<vtkDevelopabilityAlgorithm>(subdivide);
      },
      1, "Cannot subdivide this mesh: ", "only surfaces are subdivided." },
    { "SeamCut",
      []
      {
        return vtkSmartPointer<vtkDevelopabilityAlgorithm>(
          vtkSmartPointer<vtkDevelopabilitySeamCutFilter>::New());
      },
      2, "Cannot cut this mesh: ", "only surfaces are cut." },
    { "Flatten",
      []
      {
        return vtkSmartPointer<vtkDevelopabilityAlgorithm>(
          vtkSmartPointer<vtkDevelopabilityFlattenFilter>::New());
      },
      2, "Cannot flatten this mesh: ", "only surfaces are flattened." },
  };
}

/// A bumpy open square of n × n quads split into triangles: a disk every filter accepts.
vtkSmartPointer<vtkPolyData> MakeBumpyDisk(int n = 6)
{
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
      points.push_back({ x, y, 0.2 * std::sin(3.0 * x) * std::cos(2.0 * y) });
    }
  }
  std::vector<std::vector<vtkIdType>> triangles;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      triangles.push_back({ a, b, d });
      triangles.push_back({ a, d, c });
    }
  }
  return MakePolyData(points, triangles);
}

/// Three triangles on edge (0, 1).
vtkSmartPointer<vtkPolyData> MakeFin()
{
  return MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
}

void ExpectEmptyOutputs(vtkDevelopabilityAlgorithm* filter, int ports, const std::string& name)
{
  ASSERT_EQ(filter->GetNumberOfOutputPorts(), ports) << name;
  for (int port = 0; port < ports; ++port)
  {
    vtkPolyData* output = filter->GetOutput(port);
    ASSERT_NE(output, nullptr) << name << " port " << port;
    EXPECT_EQ(output->GetNumberOfPoints(), 0) << name << " port " << port;
    EXPECT_EQ(output->GetNumberOfCells(), 0) << name << " port " << port;
  }
}

} // namespace

TEST(DevelopabilityAlgorithm, EveryFilterDerivesFromTheBase)
{
  for (const FilterCase& c : AllFilters())
  {
    vtkSmartPointer<vtkDevelopabilityAlgorithm> filter = c.make();
    EXPECT_TRUE(filter->IsA("vtkDevelopabilityAlgorithm")) << c.name;
    EXPECT_TRUE(filter->IsA("vtkPolyDataAlgorithm")) << c.name;
    EXPECT_EQ(std::string(filter->GetClassName()), "vtkDevelopability" + c.name + "Filter");
    EXPECT_NE(vtkDevelopabilityAlgorithm::SafeDownCast(filter), nullptr) << c.name;
    EXPECT_EQ(filter->GetNumberOfOutputPorts(), c.outputPorts) << c.name;
    std::ostringstream out;
    filter->Print(out);
    EXPECT_NE(out.str().find("vtkDevelopability" + c.name + "Filter"), std::string::npos);
  }
}

TEST(DevelopabilityAlgorithm, EmptyInputGivesEmptyOutputsOnEveryPort)
{
  for (const FilterCase& c : AllFilters())
  {
    vtkSmartPointer<vtkDevelopabilityAlgorithm> filter = c.make();
    MessageObserver messages(filter);
    vtkNew<vtkPolyData> empty;
    filter->SetInputData(empty);
    EXPECT_EQ(filter->GetExecutive()->Update(), 1) << c.name;
    EXPECT_TRUE(messages.Errors.empty()) << c.name << ": " << messages.Errors.front();
    EXPECT_TRUE(messages.Warnings.empty()) << c.name << ": " << messages.Warnings.front();
    ExpectEmptyOutputs(filter, c.outputPorts, c.name);

    // Points but no cells: empty too.
    vtkNew<vtkPolyData> pointsOnly;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    pointsOnly->SetPoints(points);
    filter->SetInputData(pointsOnly);
    EXPECT_EQ(filter->GetExecutive()->Update(), 1) << c.name;
    EXPECT_TRUE(messages.Errors.empty()) << c.name;
    ExpectEmptyOutputs(filter, c.outputPorts, c.name);
  }
}

TEST(DevelopabilityAlgorithm, LinesOnlyGiveAWarningAndEmptyOutputs)
{
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  lines->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  const vtkIdType line[2] = { 0, 1 };
  cells->InsertNextCell(2, line);
  lines->SetLines(cells);
  for (const FilterCase& c : AllFilters())
  {
    vtkSmartPointer<vtkDevelopabilityAlgorithm> filter = c.make();
    MessageObserver messages(filter);
    filter->SetInputData(lines);
    EXPECT_EQ(filter->GetExecutive()->Update(), 1) << c.name;
    EXPECT_TRUE(messages.Errors.empty()) << c.name;
    ASSERT_EQ(messages.Warnings.size(), 1u) << c.name;
    EXPECT_NE(
      messages.Warnings[0].find("Ignoring 0 vertex cells and 1 line cells: " + c.surfacesOnly),
      std::string::npos)
      << c.name << ": " << messages.Warnings[0];
    ExpectEmptyOutputs(filter, c.outputPorts, c.name);
  }
}

TEST(DevelopabilityAlgorithm, NonManifoldInputIsAnErrorAndEmptiesEveryOutput)
{
  vtkSmartPointer<vtkPolyData> disk = MakeBumpyDisk();
  vtkSmartPointer<vtkPolyData> fin = MakeFin();
  for (const FilterCase& c : AllFilters())
  {
    vtkSmartPointer<vtkDevelopabilityAlgorithm> filter = c.make();
    MessageObserver messages(filter);
    MessageObserver executiveMessages(filter->GetExecutive()); // "returned failure", not printed
    // A valid run first, so that emptying the outputs after the error is observable.
    filter->SetInputData(disk);
    ASSERT_EQ(filter->GetExecutive()->Update(), 1) << c.name;
    ASSERT_TRUE(messages.Errors.empty()) << c.name << ": " << messages.Errors.front();
    EXPECT_GT(filter->GetOutput(0)->GetNumberOfCells(), 0) << c.name;

    const vtkMTimeType finTime = fin->GetMTime();
    filter->SetInputData(fin);
    EXPECT_EQ(filter->GetExecutive()->Update(), 0) << c.name;
    ASSERT_EQ(messages.Errors.size(), 1u) << c.name;
    EXPECT_NE(messages.Errors[0].find(c.invalidMesh), std::string::npos)
      << c.name << ": " << messages.Errors[0];
    EXPECT_NE(messages.Errors[0].find("1 non-manifold edge"), std::string::npos)
      << c.name << ": " << messages.Errors[0];
    ExpectEmptyOutputs(filter, c.outputPorts, c.name);
    EXPECT_EQ(fin->GetMTime(), finTime) << c.name; // the input is not modified
    EXPECT_EQ(fin->GetNumberOfCells(), 3) << c.name;
  }
}

TEST(DevelopabilityAlgorithm, AbortGivesValidOutputsWithoutErrors)
{
  vtkSmartPointer<vtkPolyData> disk = MakeBumpyDisk();
  const vtkIdType nCells = disk->GetNumberOfCells();
  for (const FilterCase& c : AllFilters())
  {
    // Set before Update (whether the executive keeps the flag for the execution depends on the
    // VTK version): whatever the filter returns is valid, and nothing is reported as an error.
    {
      vtkSmartPointer<vtkDevelopabilityAlgorithm> filter = c.make();
      MessageObserver messages(filter);
      filter->SetInputData(disk);
      filter->SetAbortExecute(1);
      EXPECT_NO_THROW(filter->Update()) << c.name;
      EXPECT_TRUE(messages.Errors.empty()) << c.name << ": " << messages.Errors.front();
      vtkPolyData* output = filter->GetOutput(0);
      if (c.name == "Flow")
      {
        // The best mesh so far: at worst the input, with its arrays.
        EXPECT_GT(output->GetNumberOfCells(), 0);
        vtkDataArray* energy =
          output->GetPointData()->GetArray(vtkDevelopabilityArrayNames::DevelopabilityEnergy);
        ASSERT_NE(energy, nullptr);
        EXPECT_EQ(energy->GetNumberOfTuples(), output->GetNumberOfPoints());
      }
      else if (c.name == "Subdivide")
      {
        // A completed level: the first, or both.
        EXPECT_TRUE(
          output->GetNumberOfCells() == 4 * nCells || output->GetNumberOfCells() == 16 * nCells)
          << output->GetNumberOfCells();
      }
      else if (output->GetNumberOfCells() > 0)
      {
        EXPECT_EQ(output->GetNumberOfCells(), nCells) << c.name;
        EXPECT_NE(output->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId), nullptr);
        EXPECT_GT(filter->GetOutput(1)->GetNumberOfCells(), 0) << c.name;
      }
      else
      {
        ExpectEmptyOutputs(filter, c.outputPorts, c.name); // aborted before the work
      }
    }

    // Set at the first progress event, before the filter's own work: Flow returns the best mesh so
    // far, Subdivide the last completed level, Seam Cut and Flatten empty outputs (each with a
    // warning).
    vtkSmartPointer<vtkDevelopabilityAlgorithm> filter = c.make();
    vtkNew<vtkCallbackCommand> abort;
    abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
      { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
    filter->AddObserver(vtkCommand::ProgressEvent, abort);
    MessageObserver messages(filter);
    filter->SetInputData(disk);
    EXPECT_NO_THROW(filter->Update()) << c.name;
    EXPECT_TRUE(messages.Errors.empty()) << c.name << ": " << messages.Errors.front();
    ASSERT_EQ(messages.Warnings.size(), 1u) << c.name;
    EXPECT_NE(messages.Warnings[0].find("aborted"), std::string::npos)
      << c.name << ": " << messages.Warnings[0];
    vtkPolyData* output = filter->GetOutput(0);
    if (c.name == "Flow")
    {
      EXPECT_EQ(output->GetNumberOfPoints(), disk->GetNumberOfPoints());
      EXPECT_EQ(output->GetNumberOfCells(), nCells);
      EXPECT_NE(output->GetPointData()->GetArray(vtkDevelopabilityArrayNames::DevelopabilityEnergy),
        nullptr);
      vtkDataArray* iterations =
        output->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::Iterations);
      ASSERT_NE(iterations, nullptr);
      EXPECT_LT(iterations->GetComponent(0, 0), 20);
    }
    else if (c.name == "Subdivide")
    {
      EXPECT_EQ(output->GetNumberOfCells(), 4 * nCells); // the first of two levels
    }
    else
    {
      ExpectEmptyOutputs(filter, c.outputPorts, c.name);
    }
  }
}
