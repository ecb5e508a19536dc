// Unit tests of vtkDevelopabilityFlowFilter in VTK's unit-test pattern: print, no input, empty
// input, one triangle, quads, non-manifold input, input unmodified, array names and types.

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityFlowFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace FilterTest;

namespace
{

} // namespace

TEST(DevelopabilityFlowFilter, PrintSelfMentionsEveryParameter)
{
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  std::ostringstream out;
  filter->Print(out);
  for (const char* name :
    { "EnergyType", "Optimizer", "MaximumIterations", "GradientTolerance", "StepSize",
      "SubdivisionLevels", "Remesh", "SmallAngleThreshold", "FidelityWeight", "MaximumDisplacement",
      "FixedPointsArray", "MergeCoincidentPoints", "SnapshotInterval", "NumberOfFlowRuns" })
  {
    EXPECT_NE(out.str().find(name), std::string::npos) << name;
  }
}

TEST(DevelopabilityFlowFilter, DefaultsAreTheDocumentedOnes)
{
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  EXPECT_EQ(filter->GetEnergyType(), vtkDevelopabilityFlowFilter::COVARIANCE);
  EXPECT_EQ(filter->GetMaximumIterations(), 200);
  EXPECT_DOUBLE_EQ(filter->GetGradientTolerance(), 1e-3);
  EXPECT_TRUE(filter->GetMergeCoincidentPoints());
  EXPECT_EQ(filter->GetOptimizer(), vtkDevelopabilityFlowFilter::LBFGS);
  EXPECT_DOUBLE_EQ(filter->GetStepSize(), 1e-3);
  EXPECT_EQ(filter->GetSubdivisionLevels(), 2);
  EXPECT_TRUE(filter->GetRemesh());
  EXPECT_DOUBLE_EQ(filter->GetSmallAngleThreshold(), 2.0);
  EXPECT_DOUBLE_EQ(filter->GetFidelityWeight(), 0.0);
  EXPECT_DOUBLE_EQ(filter->GetMaximumDisplacement(), 0.02);
  filter->SetMaximumDisplacement(2.0);
  EXPECT_EQ(filter->GetMaximumDisplacement(), 1.0);
  filter->SetMaximumDisplacement(-1.0);
  EXPECT_EQ(filter->GetMaximumDisplacement(), 0.0);
  EXPECT_STREQ(filter->GetFixedPointsArray(), "");
  EXPECT_EQ(filter->GetSnapshotInterval(), 0);
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 0);
  EXPECT_EQ(filter->GetNumberOfSnapshots(), 0);
  EXPECT_EQ(filter->GetSnapshotIteration(0), -1);
  filter->SetSnapshotInterval(-3);
  EXPECT_EQ(filter->GetSnapshotInterval(), 0);
  filter->SetSnapshotInterval(100001);
  EXPECT_EQ(filter->GetSnapshotInterval(), 100000);
  EXPECT_STREQ(vtkDevelopabilityFlowFilter::GetOptimizerName(0), "LBFGS");
  EXPECT_STREQ(vtkDevelopabilityFlowFilter::GetOptimizerName(2), "FixedStep");
  EXPECT_EQ(vtkDevelopabilityFlowFilter::GetOptimizerFromName("GradientDescent"), 1);
  EXPECT_EQ(vtkDevelopabilityFlowFilter::GetOptimizerFromName("Newton"), -1);
  filter->SetOptimizer(7);
  EXPECT_EQ(filter->GetOptimizer(), vtkDevelopabilityFlowFilter::FIXED_STEP);
  filter->SetSubdivisionLevels(9);
  EXPECT_EQ(filter->GetSubdivisionLevels(), 4);
  filter->SetMaximumIterations(-5);
  EXPECT_EQ(filter->GetMaximumIterations(), 0);
  filter->SetGradientTolerance(7.0);
  EXPECT_DOUBLE_EQ(filter->GetGradientTolerance(), 1.0);
  filter->SetEnergyType(9);
  EXPECT_EQ(filter->GetEnergyType(), vtkDevelopabilityFlowFilter::INTRINSIC_MAX_WIDTH);
  filter->SetEnergyType(-1);
  EXPECT_EQ(filter->GetEnergyType(), vtkDevelopabilityFlowFilter::COVARIANCE);
  const char* names[] = { "Covariance", "CovarianceMax", "Combinatorial", "CombinatorialMax",
    "IntrinsicCovariance", "IntrinsicMaxWidth" };
  for (int type = 0; type < 6; ++type)
  {
    EXPECT_STREQ(vtkDevelopabilityFlowFilter::GetEnergyTypeName(type), names[type]);
    EXPECT_EQ(vtkDevelopabilityFlowFilter::GetEnergyTypeFromName(names[type]), type);
  }
  EXPECT_STREQ(vtkDevelopabilityFlowFilter::GetEnergyTypeName(0), "Covariance");
  EXPECT_EQ(vtkDevelopabilityFlowFilter::GetEnergyTypeFromName("Covariance"), 0);
  EXPECT_EQ(vtkDevelopabilityFlowFilter::GetEnergyTypeFromName("Bogus"), -1);
}

TEST(DevelopabilityFlowFilter, NoInputIsAnErrorNotACrash)
{
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  MessageObserver executiveMessages(filter->GetExecutive());
  filter->Update();
  EXPECT_FALSE(messages.Errors.empty() && executiveMessages.Errors.empty());
}

TEST(DevelopabilityFlowFilter, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(DevelopabilityFlowFilter, OneTriangle)
{
  auto triangle = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } });
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(triangle);
  filter->SetSubdivisionLevels(0);
  filter->Update();
  ASSERT_TRUE(messages.Errors.empty());
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 3);
  EXPECT_EQ(out->GetNumberOfPolys(), 1);
  // Every vertex is a boundary vertex: no energy term, nothing moves.
  vtkDataArray* energy = PointArray(out, vtkDevelopabilityArrayNames::DevelopabilityEnergy);
  ASSERT_NE(energy, nullptr);
  for (vtkIdType v = 0; v < 3; ++v)
  {
    EXPECT_EQ(energy->GetComponent(v, 0), 0.0);
  }
  ExpectSamePoints(out, triangle);
  EXPECT_EQ(
    out->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::Iterations)->GetComponent(0, 0), 0);
}

TEST(DevelopabilityFlowFilter, QuadsAreTriangulated)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  plane->Update();
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputConnection(plane->GetOutputPort());
  filter->SetMaximumIterations(5);
  filter->SetSubdivisionLevels(0);
  filter->Update();
  ASSERT_TRUE(messages.Errors.empty());
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 20);
  EXPECT_EQ(out->GetNumberOfPolys(), 24);
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = out->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    EXPECT_EQ(count, 3);
  }
  // A flat sheet is developable: zero energy, zero curvature.
  vtkDataArray* energy = PointArray(out, vtkDevelopabilityArrayNames::DevelopabilityEnergy);
  ASSERT_NE(energy, nullptr);
  EXPECT_LT(energy->GetRange()[1], 1e-20);
}

TEST(DevelopabilityFlowFilter, NonManifoldInputIsAnError)
{
  // Three triangles on edge (0, 1).
  auto fin = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(fin);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("1 non-manifold edge"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(DevelopabilityFlowFilter, NonFiniteCoordinatesAreAnError)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  sphere->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("1 vertex with NaN/Inf coordinates"));
}

TEST(DevelopabilityFlowFilter, InputIsNotModified)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(sphere);
  const vtkMTimeType mtime = sphere->GetMTime();
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(10);
  filter->Update();
  EXPECT_EQ(sphere->GetMTime(), mtime);
  ExpectSamePoints(sphere, copy);
  EXPECT_EQ(sphere->GetPointData()->GetNumberOfArrays(), copy->GetPointData()->GetNumberOfArrays());
  EXPECT_EQ(sphere->GetFieldData()->GetNumberOfArrays(), 0);
}

TEST(DevelopabilityFlowFilter, ArraysHaveTheSpecifiedNamesAndTypes)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(20);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  for (const char* name : { vtkDevelopabilityArrayNames::DevelopabilityEnergy,
         vtkDevelopabilityArrayNames::GaussianCurvature })
  {
    vtkDoubleArray* a = vtkDoubleArray::SafeDownCast(PointArray(out, name));
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), 1);
    EXPECT_EQ(a->GetNumberOfTuples(), n);
  }
  vtkDoubleArray* ruling =
    vtkDoubleArray::SafeDownCast(PointArray(out, vtkDevelopabilityArrayNames::RulingDirection));
  ASSERT_NE(ruling, nullptr);
  EXPECT_EQ(ruling->GetNumberOfComponents(), 3);
  EXPECT_EQ(ruling->GetNumberOfTuples(), n);

  vtkFieldData* fd = out->GetFieldData();
  vtkDoubleArray* total =
    vtkDoubleArray::SafeDownCast(fd->GetArray(vtkDevelopabilityArrayNames::TotalEnergy));
  vtkDoubleArray* history =
    vtkDoubleArray::SafeDownCast(fd->GetArray(vtkDevelopabilityArrayNames::EnergyHistory));
  vtkIntArray* iterations =
    vtkIntArray::SafeDownCast(fd->GetArray(vtkDevelopabilityArrayNames::Iterations));
  ASSERT_NE(total, nullptr);
  ASSERT_NE(history, nullptr);
  ASSERT_NE(iterations, nullptr);
  EXPECT_EQ(total->GetNumberOfTuples(), 1);
  EXPECT_GT(iterations->GetValue(0), 0);
  EXPECT_EQ(history->GetNumberOfTuples(), iterations->GetValue(0) + 1);
  EXPECT_LT(total->GetValue(0), history->GetValue(0)); // the flow lowers the energy
  EXPECT_EQ(history->GetValue(history->GetNumberOfTuples() - 1), total->GetValue(0));
  // Stale normals are not passed; the sphere's other arrays are none.
  EXPECT_EQ(out->GetPointData()->GetNormals(), nullptr);
}

TEST(DevelopabilityFlowFilter, ZeroIterationsKeepsThePointsInOrder)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(10);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(0);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ExpectSamePoints(out, sphere);
  EXPECT_EQ(
    out->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::Iterations)->GetComponent(0, 0), 0);
  // Gauss–Bonnet on the closed sphere: Σ Ω = 4π.
  vtkDataArray* curvature = PointArray(out, vtkDevelopabilityArrayNames::GaussianCurvature);
  double sum = 0.0;
  for (vtkIdType p = 0; p < curvature->GetNumberOfTuples(); ++p)
  {
    sum += curvature->GetComponent(p, 0);
  }
  EXPECT_NEAR(sum, 4.0 * M_PI, 1e-6);
}

TEST(DevelopabilityFlowFilter, MergesCoincidentPointsAndMapsPointData)
{
  // Square split into two triangles with point 2 duplicated as point 4 (as OBJ readers do).
  auto split = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, 1, 0 } },
    { { 0, 1, 2 }, { 0, 4, 3 } });
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("Label");
  for (int k = 0; k < 5; ++k)
  {
    scalars->InsertNextValue(10.0f * k);
  }
  split->GetPointData()->AddArray(scalars);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(split);
  filter->SetMaximumIterations(0);
  filter->Update();
  vtkPolyData* merged = filter->GetOutput();
  EXPECT_EQ(merged->GetNumberOfPoints(), 4);
  vtkDataArray* label = merged->GetPointData()->GetArray("Label");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->GetComponent(2, 0), 20.0);
  EXPECT_EQ(label->GetComponent(3, 0), 30.0);

  // Without merging, the two triangles touch at vertex 0 only: a non-manifold vertex.
  filter->MergeCoincidentPointsOff();
  MessageObserver messages(filter);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("1 non-manifold vertex (MergeCoincidentPoints is off)"));
}

TEST(DevelopabilityFlowFilter, LinesAndVerticesAreIgnoredWithAWarning)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  sphere->SetLines(lines);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(0);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(messages.Warnings.size(), 1u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfLines(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPolys(), sphere->GetNumberOfPolys());
}

TEST(DevelopabilityFlowFilter, AbortReturnsTheBestMeshSoFar)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(16);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(5000);
  filter->SetGradientTolerance(0.0);
  int events = 0;
  vtkNew<vtkCallbackCommand> abortAfterThree;
  abortAfterThree->SetClientData(&events);
  abortAfterThree->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void*)
    {
      int* count = static_cast<int*>(clientData);
      if (++*count == 4)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, abortAfterThree);
  MessageObserver messages(filter);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  const double iterations =
    out->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::Iterations)->GetComponent(0, 0);
  EXPECT_GE(iterations, 1);
  EXPECT_LT(iterations, 10);
  ASSERT_NE(PointArray(out, vtkDevelopabilityArrayNames::DevelopabilityEnergy), nullptr);
}

TEST(DevelopabilityFlowFilter, AbortExecutingFiltersStopsTheRunningOneOnly)
{
  // ParaView's abort button (the plugin's GUI part) calls AbortExecutingFilters(): it reaches
  // the filter computing now, not an idle one, and the next run of the aborted filter is whole.
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(16);
  vtkNew<vtkDevelopabilityFlowFilter> idle;
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(400);
  filter->SetGradientTolerance(0.0);
  filter->SetSubdivisionLevels(0);
  EXPECT_EQ(vtkDevelopabilityAlgorithm::AbortExecutingFilters(), 0) << "nothing computes yet";
  struct Count
  {
    int events = 0;
    int aborted = -1;
  } count;
  vtkNew<vtkCallbackCommand> press;
  press->SetClientData(&count);
  press->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void*)
    {
      auto* c = static_cast<Count*>(clientData);
      if (++c->events == 4)
      {
        c->aborted = vtkDevelopabilityAlgorithm::AbortExecutingFilters();
      }
    });
  const unsigned long tag = filter->AddObserver(vtkCommand::ProgressEvent, press);
  MessageObserver messages(filter);
  filter->Update();
  EXPECT_EQ(count.aborted, 1) << "one filter computing";
  EXPECT_EQ(idle->GetAbortExecute(), 0);
  EXPECT_EQ(filter->GetAbortExecute(), 0) << "the abort applied to its run only";
  const double aborted = filter->GetOutput()
                           ->GetFieldData()
                           ->GetArray(vtkDevelopabilityArrayNames::Iterations)
                           ->GetComponent(0, 0);
  EXPECT_LT(aborted, 400);
  filter->RemoveObserver(tag);
  filter->Modified();
  filter->Update();
  EXPECT_EQ(filter->GetOutput()
              ->GetFieldData()
              ->GetArray(vtkDevelopabilityArrayNames::Iterations)
              ->GetComponent(0, 0),
    400);
}

#include <fstream>
#include <regex>

TEST(DevelopabilityFlowFilter, PluginXmlDefaultsAndRangesEqualTheCxxOnes)
{
  std::ifstream file(DEVELOPABILITY_PLUGIN_XML);
  ASSERT_TRUE(file.good()) << DEVELOPABILITY_PLUGIN_XML;
  const std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  auto property = [&xml](const std::string& name)
  {
    const std::regex pattern("<(Int|Double)VectorProperty name=\"" + name + "\" command=\"Set" +
      name + "\"[^>]*default_values=\"([^\"]*)\"[^>]*>([\\s\\S]*?)</\\1VectorProperty>");
    std::smatch match;
    EXPECT_TRUE(std::regex_search(xml, match, pattern)) << name;
    return std::make_pair(match.size() > 2 ? match[2].str() : std::string(),
      match.size() > 3 ? match[3].str() : std::string());
  };
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  EXPECT_EQ(std::stoi(property("EnergyType").first), filter->GetEnergyType());
  EXPECT_EQ(std::stoi(property("MaximumIterations").first), filter->GetMaximumIterations());
  EXPECT_DOUBLE_EQ(std::stod(property("GradientTolerance").first), filter->GetGradientTolerance());
  EXPECT_EQ(
    std::stoi(property("MergeCoincidentPoints").first) != 0, filter->GetMergeCoincidentPoints());
  EXPECT_EQ(std::stoi(property("Optimizer").first), filter->GetOptimizer());
  EXPECT_DOUBLE_EQ(std::stod(property("StepSize").first), filter->GetStepSize());
  EXPECT_EQ(std::stoi(property("SubdivisionLevels").first), filter->GetSubdivisionLevels());
  EXPECT_EQ(std::stoi(property("Remesh").first) != 0, filter->GetRemesh());
  EXPECT_DOUBLE_EQ(
    std::stod(property("SmallAngleThreshold").first), filter->GetSmallAngleThreshold());
  EXPECT_DOUBLE_EQ(std::stod(property("FidelityWeight").first), filter->GetFidelityWeight());
  EXPECT_EQ(std::stoi(property("SnapshotInterval").first), filter->GetSnapshotInterval());
  EXPECT_NE(property("SnapshotInterval").second.find("min=\"0\"/>"), std::string::npos);
  EXPECT_NE(property("StepSize").second.find("min=\"1e-06\"/>"), std::string::npos);
  EXPECT_NE(property("SubdivisionLevels").second.find("min=\"0\" max=\"4\""), std::string::npos);
  EXPECT_NE(property("SmallAngleThreshold").second.find("min=\"0.01\"/>"), std::string::npos);
  EXPECT_NE(property("FidelityWeight").second.find("min=\"0\"/>"), std::string::npos);
  EXPECT_DOUBLE_EQ(
    std::stod(property("MaximumDisplacement").first), filter->GetMaximumDisplacement());
  EXPECT_NE(property("MaximumDisplacement").second.find("min=\"0\"/>"), std::string::npos);
  EXPECT_NE(
    property("MaximumDisplacement").second.find("Default 0.02; range [0, 1]"), std::string::npos);
  // Minimums equal the clamp ranges' (entry fields: no slider over a wide range; the setters
  // still clamp to the documented range).
  EXPECT_NE(property("MaximumIterations").second.find("min=\"0\"/>"), std::string::npos);
  EXPECT_NE(property("GradientTolerance").second.find("min=\"0\"/>"), std::string::npos);
  filter->SetMaximumIterations(100001);
  EXPECT_EQ(filter->GetMaximumIterations(), 100000);
  EXPECT_NE(xml.find("label=\"Developability Flow\""), std::string::npos);
  EXPECT_NE(xml.find("<ShowInMenu category=\"Developability\"/>"), std::string::npos);
}

TEST(DevelopabilityFlowFilter, FixedPointsArrayHoldsPointsInPlace)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(14);
  vtkNew<vtkIntArray> fixed;
  fixed->SetName("Mount");
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    double x[3];
    sphere->GetPoint(p, x);
    fixed->InsertNextValue(x[2] > 0.2 ? 1 : 0);
  }
  sphere->GetPointData()->AddArray(fixed);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(30);
  filter->SetSubdivisionLevels(0);
  filter->SetFixedPointsArray("Mount");
  filter->Update();
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  double largestMove = 0.0;
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    out->GetPoint(p, a);
    sphere->GetPoint(p, b);
    const double move = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    if (fixed->GetValue(p))
    {
      EXPECT_LT(move, 1e-12) << p;
    }
    largestMove = std::max(largestMove, move);
  }
  EXPECT_GT(largestMove, 1e-4);

  filter->SetFixedPointsArray("NoSuchArray");
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("no numeric point-data array named 'NoSuchArray'"));

  // "None" (the array chooser's entry) fixes nothing; an array named "None" is still used.
  messages.Errors.clear();
  filter->SetFixedPointsArray(vtkDevelopabilityFlowFilter::NoFixedPointsArray);
  filter->Update();
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  double movedFixed = 0.0;
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    filter->GetOutput()->GetPoint(p, a);
    sphere->GetPoint(p, b);
    movedFixed = std::max(
      movedFixed, fixed->GetValue(p) ? std::sqrt(vtkMath::Distance2BetweenPoints(a, b)) : 0.0);
  }
  EXPECT_GT(movedFixed, 1e-4) << "\"None\" held the Mount points";
  fixed->SetName("None");
  filter->Modified();
  filter->Update();
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    filter->GetOutput()->GetPoint(p, a);
    sphere->GetPoint(p, b);
    if (fixed->GetValue(p))
    {
      EXPECT_LT(std::sqrt(vtkMath::Distance2BetweenPoints(a, b)), 1e-12) << p;
    }
  }
}

TEST(DevelopabilityFlowFilter, SubdivisionLevelsRefineAndMapAttributes)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(10);
  vtkNew<vtkFloatArray> label;
  label->SetName("Label");
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    label->InsertNextValue(static_cast<float>(p));
  }
  sphere->GetPointData()->AddArray(label);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(10);
  filter->SetSubdivisionLevels(1);
  filter->Update();
  ASSERT_TRUE(messages.Errors.empty());
  vtkPolyData* out = filter->GetOutput();
  EXPECT_GT(out->GetNumberOfPolys(), 3 * sphere->GetNumberOfPolys());
  vtkDataArray* mapped = out->GetPointData()->GetArray("Label");
  ASSERT_NE(mapped, nullptr);
  EXPECT_EQ(mapped->GetNumberOfTuples(), out->GetNumberOfPoints());
  EXPECT_EQ(PointArray(out, vtkDevelopabilityArrayNames::DevelopabilityEnergy)->GetNumberOfTuples(),
    out->GetNumberOfPoints());
  const double iterations =
    out->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::Iterations)->GetComponent(0, 0);
  EXPECT_GT(iterations, 10); // both levels iterated
  EXPECT_EQ(
    out->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::EnergyHistory)->GetNumberOfTuples(),
    iterations + 1);
}

namespace
{
std::vector<double> OutputTimeSteps(vtkAlgorithm* filter)
{
  vtkInformation* info = filter->GetOutputInformation(0);
  if (!info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    return {};
  }
  const double* values = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return std::vector<double>(
    values, values + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}
} // namespace

TEST(DevelopabilityFlowFilter, SnapshotsAreTimeStepsServedWithoutRunningAgain)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(10);
  filter->SetGradientTolerance(0.0);
  filter->SetSubdivisionLevels(1);
  // Off: no time steps.
  filter->UpdateInformation();
  EXPECT_TRUE(OutputTimeSteps(filter).empty());
  // On: every multiple of 4 up to the budget 10 × 2, and the budget itself.
  filter->SetSnapshotInterval(4);
  filter->UpdateInformation();
  EXPECT_EQ(OutputTimeSteps(filter), (std::vector<double>{ 0, 4, 8, 12, 16, 20 }));
  const double* range =
    filter->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range[0], 0.0);
  EXPECT_EQ(range[1], 20.0);

  // The first update runs the flow once; later times are served from the snapshots.
  ASSERT_TRUE(filter->UpdateTimeStep(0.0));
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 1);
  vtkPolyData* out = filter->GetOutput();
  ExpectSamePoints(out, sphere); // time 0 is the input
  EXPECT_EQ(FieldValue(out, vtkDevelopabilityArrayNames::Iterations), 0.0);
  const int snapshots = filter->GetNumberOfSnapshots();
  ASSERT_GE(snapshots, 3);
  const int iterations = filter->GetSnapshotIteration(snapshots - 1);
  ASSERT_GT(iterations, 10); // the fine level ran
  std::vector<double> history;
  {
    // The result's history, at a time after the last iteration.
    ASSERT_TRUE(filter->UpdateTimeStep(1000.0));
    out = filter->GetOutput();
    EXPECT_EQ(FieldValue(out, vtkDevelopabilityArrayNames::Iterations), iterations);
    vtkDataArray* h = out->GetFieldData()->GetArray(vtkDevelopabilityArrayNames::EnergyHistory);
    ASSERT_NE(h, nullptr);
    for (vtkIdType k = 0; k < h->GetNumberOfTuples(); ++k)
    {
      history.push_back(h->GetComponent(k, 0));
    }
    ASSERT_EQ(static_cast<int>(history.size()), iterations + 1);
    EXPECT_DOUBLE_EQ(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1000.0);
    EXPECT_GT(out->GetNumberOfPoints(), 3 * sphere->GetNumberOfPoints());
  }
  // Times between snapshots get the latest snapshot at or before them.
  const std::vector<std::pair<double, int>> requests = { { 5.5, 4 }, { 8.0, 8 }, { 13.0, 12 } };
  for (const auto& request : requests)
  {
    ASSERT_TRUE(filter->UpdateTimeStep(request.first));
    out = filter->GetOutput();
    EXPECT_EQ(FieldValue(out, vtkDevelopabilityArrayNames::Iterations), request.second)
      << request.first;
    const double total = FieldValue(out, vtkDevelopabilityArrayNames::TotalEnergy);
    EXPECT_NEAR(total, history[static_cast<size_t>(request.second)], 1e-12) << request.first;
    vtkDataArray* energy = PointArray(out, vtkDevelopabilityArrayNames::DevelopabilityEnergy);
    vtkDataArray* curvature = PointArray(out, vtkDevelopabilityArrayNames::GaussianCurvature);
    ASSERT_NE(energy, nullptr);
    ASSERT_NE(curvature, nullptr);
    ASSERT_NE(PointArray(out, vtkDevelopabilityArrayNames::RulingDirection), nullptr);
    EXPECT_EQ(energy->GetNumberOfTuples(), out->GetNumberOfPoints());
    EXPECT_EQ(out->GetPointData()->GetScalars(), energy) << "the energy is the colouring";
    double sum = 0.0;
    for (vtkIdType p = 0; p < energy->GetNumberOfTuples(); ++p)
    {
      sum += energy->GetComponent(p, 0);
    }
    EXPECT_NEAR(sum, total, 1e-10);
    EXPECT_EQ(out->GetFieldData()
                ->GetArray(vtkDevelopabilityArrayNames::EnergyHistory)
                ->GetNumberOfTuples(),
      request.second + 1);
    EXPECT_DOUBLE_EQ(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), request.first);
    // Level 0 snapshots have the input's vertex count, level 1 ones about 4 times as many.
    if (request.second > 10)
    {
      EXPECT_GT(out->GetNumberOfPoints(), 3 * sphere->GetNumberOfPoints());
    }
    else
    {
      EXPECT_LE(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
    }
  }
  // Four time changes after the first update: still one run.
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 1);
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];

  // A parameter change runs the flow again, once.
  filter->SetFidelityWeight(1.0);
  ASSERT_TRUE(filter->UpdateTimeStep(4.0));
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 2);
  ASSERT_TRUE(filter->UpdateTimeStep(8.0));
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 2);
  // So does a change of the input.
  sphere->GetPoints()->SetPoint(0, 0.0, 0.0, 0.51);
  sphere->Modified();
  ASSERT_TRUE(filter->UpdateTimeStep(8.0));
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 3);
  // Off again: no time steps, the result whatever the time.
  filter->SetSnapshotInterval(0);
  ASSERT_TRUE(filter->UpdateTimeStep(4.0));
  EXPECT_TRUE(OutputTimeSteps(filter).empty());
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 4);
  EXPECT_EQ(filter->GetNumberOfSnapshots(), 0);
  EXPECT_GT(FieldValue(filter->GetOutput(), vtkDevelopabilityArrayNames::Iterations), 10.0);
}

TEST(DevelopabilityFlowFilter, UnchangedUpdatesAndSnapshotsOffDoNotRunAgain)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(10);
  vtkNew<vtkDevelopabilityFlowFilter> filter;
  filter->SetInputData(sphere);
  filter->SetMaximumIterations(5);
  filter->SetSubdivisionLevels(0);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 1);
  // Without snapshots, asking for times (a time-aware consumer) serves the same result.
  ASSERT_TRUE(filter->UpdateTimeStep(3.0));
  ASSERT_TRUE(filter->UpdateTimeStep(7.0));
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 1);
  filter->Modified(); // an explicit Modified() runs it again, as in VTK
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfFlowRuns(), 2);
}

// A symmetric start of a max energy: the flow makes no step and says why.
TEST(DevelopabilityFlowFilter, NoStepAtASymmetricStartIsExplained)
{
  // A regular UV sphere in double precision: 15 rings of 16 points and the two poles.
  const int n = 16;
  std::vector<std::array<double, 3>> points;
  for (int i = 1; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double theta = vtkMath::Pi() * i / n;
      const double phi = 2.0 * vtkMath::Pi() * j / n;
      points.push_back({ std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
        std::cos(theta) });
    }
  }
  points.push_back({ 0, 0, 1 });
  points.push_back({ 0, 0, -1 });
  auto ring = [n](int i, int j) { return static_cast<vtkIdType>((i - 1) * n + (j % n)); };
  std::vector<std::vector<vtkIdType>> cells;
  for (int i = 1; i + 1 < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      cells.push_back({ ring(i, j), ring(i + 1, j), ring(i + 1, j + 1) });
      cells.push_back({ ring(i, j), ring(i + 1, j + 1), ring(i, j + 1) });
    }
  }
  const vtkIdType north = (n - 1) * n;
  for (int j = 0; j < n; ++j)
  {
    cells.push_back({ north, ring(1, j), ring(1, j + 1) });
    cells.push_back({ north + 1, ring(n - 1, j + 1), ring(n - 1, j) });
  }
  vtkSmartPointer<vtkPolyData> sphere = FilterTest::MakePolyData(points, cells);
  vtkNew<vtkPoints> exact; // double precision: in float the symmetry is broken enough to move
  exact->SetDataTypeToDouble();
  for (const auto& x : points)
  {
    exact->InsertNextPoint(x.data());
  }
  sphere->SetPoints(exact);
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  FilterTest::MessageObserver messages(flow);
  flow->SetInputData(sphere);
  flow->SetEnergyTypeToCovarianceMax();
  flow->SetSubdivisionLevels(0);
  flow->SetMaximumIterations(20);
  flow->Update();
  EXPECT_TRUE(messages.Errors.empty());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("made no step"), std::string::npos) << messages.Warnings[0];
  EXPECT_NE(messages.Warnings[0].find("symmetric"), std::string::npos) << messages.Warnings[0];
  vtkDataArray* iterations = flow->GetOutput()->GetFieldData()->GetArray("Iterations");
  ASSERT_NE(iterations, nullptr);
  EXPECT_EQ(iterations->GetComponent(0, 0), 0);
}
