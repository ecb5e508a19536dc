// Unit tests of vtkDevelopabilityRulingsFilter: defaults (the Core's table) and print, the
// polylines of an open cylinder carrying the flow's arrays (axis-parallel, the full height long,
// cell data Length), PatchId passed from a cut mesh, the arrays it needs named when missing, and
// the input left as it was.

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityRulingsFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using FilterTest::MessageObserver;

namespace
{

/// An open cylinder (radius 1, height 2, @p segments around, 8 rows) with RulingDirection ±z and
/// DevelopabilityEnergy 0, as the flow leaves a cylinder.
vtkSmartPointer<vtkPolyData> Cylinder(int segments)
{
  const int rows = 8;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> rulings;
  rulings->SetName(vtkDevelopabilityArrayNames::RulingDirection);
  rulings->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> energy;
  energy->SetName(vtkDevelopabilityArrayNames::DevelopabilityEnergy);
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i < segments; ++i)
    {
      const double angle = 2.0 * vtkMath::Pi() * i / segments;
      points->InsertNextPoint(std::cos(angle), std::sin(angle), 2.0 * j / rows);
      const double sign = (i + j) % 2 == 0 ? 1.0 : -1.0;
      rulings->InsertNextTuple3(0.0, 0.0, sign);
      energy->InsertNextValue(0.0);
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < segments; ++i)
    {
      const vtkIdType a = j * segments + i, b = j * segments + (i + 1) % segments;
      const vtkIdType c = a + segments, d = b + segments;
      const vtkIdType first[3] = { a, b, d };
      const vtkIdType second[3] = { a, d, c };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  vtkSmartPointer<vtkPolyData> cylinder = vtkSmartPointer<vtkPolyData>::New();
  cylinder->SetPoints(points);
  cylinder->SetPolys(triangles);
  cylinder->GetPointData()->AddArray(rulings);
  cylinder->GetPointData()->AddArray(energy);
  return cylinder;
}

} // namespace

TEST(DevelopabilityRulingsFilter, DefaultsAndPrint)
{
  vtkNew<vtkDevelopabilityRulingsFilter> filter;
  EXPECT_DOUBLE_EQ(filter->GetSpacing(), 0.02);
  EXPECT_DOUBLE_EQ(filter->GetEnergyThreshold(), 1e-3);
  std::ostringstream printed;
  filter->Print(printed);
  EXPECT_NE(printed.str().find("Spacing: 0.02"), std::string::npos);
  EXPECT_NE(printed.str().find("EnergyThreshold: 0.001"), std::string::npos);
}

TEST(DevelopabilityRulingsFilter, CylinderGivesAxisParallelLinesOfTheFullHeight)
{
  vtkSmartPointer<vtkPolyData> cylinder = Cylinder(48);
  const vtkMTimeType before = cylinder->GetMTime();
  vtkNew<vtkDevelopabilityRulingsFilter> filter;
  filter->SetInputData(cylinder);
  filter->Update();
  vtkPolyData* lines = filter->GetOutput();
  ASSERT_GE(lines->GetNumberOfLines(), 48);
  EXPECT_EQ(lines->GetNumberOfPolys(), 0);
  vtkDataArray* length = lines->GetCellData()->GetArray("Length");
  ASSERT_NE(length, nullptr);
  EXPECT_EQ(lines->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId), nullptr);
  EXPECT_EQ(lines->GetFieldData()->GetArray("NumberOfRulings")->GetTuple1(0),
    static_cast<double>(lines->GetNumberOfLines()));
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* cells = lines->GetLines();
  vtkIdType cell = 0;
  for (cells->InitTraversal(); cells->GetNextCell(count, ids); ++cell)
  {
    EXPECT_NEAR(length->GetTuple1(cell), 2.0, 1e-9);
    double first[3], last[3];
    lines->GetPoint(ids[0], first);
    lines->GetPoint(ids[count - 1], last);
    EXPECT_NEAR(std::abs(last[2] - first[2]), 2.0, 1e-9);
    EXPECT_NEAR(first[0], last[0], 1e-9);
    EXPECT_NEAR(first[1], last[1], 1e-9);
  }
  EXPECT_EQ(cylinder->GetMTime(), before) << "the input was modified";
}

TEST(DevelopabilityRulingsFilter, PatchIdOfACutMeshIsPassedToTheLines)
{
  vtkSmartPointer<vtkPolyData> cylinder = Cylinder(24);
  vtkNew<vtkIntArray> patch;
  patch->SetName(vtkDevelopabilityArrayNames::PatchId);
  for (vtkIdType c = 0; c < cylinder->GetNumberOfCells(); ++c)
  {
    patch->InsertNextValue(7);
  }
  cylinder->GetCellData()->AddArray(patch);
  vtkNew<vtkDevelopabilityRulingsFilter> filter;
  filter->SetInputData(cylinder);
  filter->Update();
  vtkDataArray* pieces =
    filter->GetOutput()->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId);
  ASSERT_NE(pieces, nullptr);
  ASSERT_GT(pieces->GetNumberOfTuples(), 0);
  EXPECT_EQ(pieces->GetRange()[0], 7.0);
  EXPECT_EQ(pieces->GetRange()[1], 7.0);
}

TEST(DevelopabilityRulingsFilter, MissingArraysAreNamed)
{
  vtkSmartPointer<vtkPolyData> cylinder = Cylinder(12);
  cylinder->GetPointData()->RemoveArray(vtkDevelopabilityArrayNames::RulingDirection);
  vtkNew<vtkDevelopabilityRulingsFilter> filter;
  MessageObserver messages(filter);
  MessageObserver executiveMessages(filter->GetExecutive());
  filter->SetInputData(cylinder);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains(vtkDevelopabilityArrayNames::RulingDirection));
  EXPECT_EQ(filter->GetOutput()->GetNumberOfLines(), 0);
}
