// Unit tests of vtkDevelopabilityMetricsFilter: the table's columns and keys, values checked
// against what is known of the input (a closed sphere's angle defects sum to 4π, a plane's are
// zero, a design measured against itself is at distance 0), the optional reference, and an empty
// design reported as an error with an empty table.

#include "vtkDevelopabilityMetricsFilter.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using FilterTest::MessageObserver;

namespace
{

/// Key → value of the metrics table.
std::map<std::string, double> Values(vtkTable* table)
{
  std::map<std::string, double> values;
  auto* keys = vtkStringArray::SafeDownCast(table->GetColumnByName("Key"));
  auto* numbers = vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value"));
  EXPECT_NE(keys, nullptr);
  EXPECT_NE(numbers, nullptr);
  EXPECT_NE(table->GetColumnByName("Metric"), nullptr);
  if (keys && numbers)
  {
    for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
    {
      values[keys->GetValue(row)] = numbers->GetValue(row);
    }
  }
  return values;
}

} // namespace

TEST(DevelopabilityMetricsFilter, ClosedSphereAgainstItself)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkDevelopabilityMetricsFilter> metrics;
  metrics->SetInputConnection(sphere->GetOutputPort());
  metrics->SetReferenceConnection(sphere->GetOutputPort());
  metrics->Update();
  vtkTable* table = metrics->GetOutput();
  ASSERT_EQ(table->GetNumberOfColumns(), 3);
  const std::map<std::string, double> values = Values(table);
  ASSERT_TRUE(values.count("mean_abs_angle_defect") && values.count("interior_vertices"));
  // Gauss–Bonnet: every defect of a convex closed surface is positive, and they sum to 4π.
  EXPECT_NEAR(
    values.at("mean_abs_angle_defect") * values.at("interior_vertices"), 4.0 * vtkMath::Pi(), 1e-9);
  EXPECT_EQ(values.at("flat_fraction"), 0.0);
  EXPECT_EQ(values.at("max_distance_pct"), 0.0);
  EXPECT_EQ(values.at("max_distance_sym_pct"), 0.0);
  EXPECT_EQ(values.at("triangles"), static_cast<double>(sphere->GetOutput()->GetNumberOfPolys()));
  EXPECT_EQ(values.count("pieces"), 0u) << "no PatchId, no pieces";
}

TEST(DevelopabilityMetricsFilter, PlaneIsFlatAndTheReferenceIsOptional)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(6, 4);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkDevelopabilityMetricsFilter> metrics;
  metrics->SetInputConnection(triangles->GetOutputPort());
  metrics->Update();
  const std::map<std::string, double> values = Values(metrics->GetOutput());
  EXPECT_EQ(values.at("interior_vertices"), 5.0 * 3.0);
  EXPECT_NEAR(values.at("max_abs_angle_defect"), 0.0, 1e-12);
  EXPECT_EQ(values.at("flat_fraction"), 1.0);
  EXPECT_EQ(values.count("max_distance_pct"), 0u) << "no reference, no distances";
}

TEST(DevelopabilityMetricsFilter, EmptyDesignIsAnErrorNotACrash)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkDevelopabilityMetricsFilter> metrics;
  MessageObserver messages(metrics);
  MessageObserver executiveMessages(metrics->GetExecutive());
  metrics->SetInputData(empty);
  metrics->Update();
  EXPECT_TRUE(messages.ErrorContains("no triangles")) << messages.Errors.size();
  EXPECT_EQ(metrics->GetOutput()->GetNumberOfRows(), 0);
}
