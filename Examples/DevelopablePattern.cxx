/**
 * @file DevelopablePattern.cxx
 * A small VTK application using the Developability filters in one pipeline:
 *
 *   reader → vtkDevelopabilityFlowFilter → vtkDevelopabilitySeamCutFilter
 *          → vtkDevelopabilityFlattenFilter → vtkXMLPolyDataWriter (port 1: the flat layout)
 *
 * Usage: DevelopablePattern INPUT.{obj,ply,stl,vtp,vtk} LAYOUT.vtp [--check]
 *
 * Prints the flow's energy before and after, the cut's pieces and seam length and the layout's
 * distortion. With --check the exit code is non-zero unless the energy dropped, every piece was
 * flattened without flipped triangles and the layout has points (used by the tests). It uses only
 * the public filter headers, so it builds in this tree and against an installed one
 * (find_package(Developability), Developability::Filters).
 */
#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilityFlowFilter.h"
#include "vtkDevelopabilitySeamCutFilter.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

namespace
{
/// A reader for the file's extension (.obj .ply .stl .vtp .vtk), or nullptr.
vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path)
{
  const std::string::size_type dot = path.rfind('.');
  const std::string extension = dot == std::string::npos ? "" : path.substr(dot);
  if (extension == ".obj")
  {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".ply")
  {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".stl")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".vtp")
  {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".vtk")
  {
    auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  return nullptr;
}

/// Component 0 of tuple `index` of the field-data array `name`, or NaN when it is missing.
double fieldValue(vtkPolyData* data, const char* name, vtkIdType index = 0)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  if (!array || index >= array->GetNumberOfTuples())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return array->GetComponent(index, 0);
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3 || argc > 4 || (argc == 4 && std::string(argv[3]) != "--check"))
  {
    std::cerr << "Usage: " << argv[0] << " INPUT.{obj,ply,stl,vtp,vtk} LAYOUT.vtp [--check]\n";
    return EXIT_FAILURE;
  }
  const bool check = argc == 4;
  vtkSmartPointer<vtkAlgorithm> reader = makeReader(argv[1]);
  if (!reader)
  {
    std::cerr << "Unsupported input format: " << argv[1] << "\n";
    return EXIT_FAILURE;
  }

  // Flow toward a piecewise developable surface (defaults: Covariance energy, L-BFGS).
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  flow->SetInputConnection(reader->GetOutputPort());
  // Cut along the seams where the curvature gathered: every piece becomes a disk.
  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  cut->SetInputConnection(flow->GetOutputPort());
  // Flatten every piece (boundary first flattening); port 1 is the flat layout.
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  flatten->SetInputConnection(cut->GetOutputPort());
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(flatten->GetOutputPort(1));
  writer->SetFileName(argv[2]);
  // Inline base64 data: Debian 12's expat makes VTK's readers fail on large appended blocks.
  writer->SetDataModeToBinary();
  if (writer->Write() != 1)
  {
    std::cerr << "The pipeline failed (see the messages above).\n";
    return EXIT_FAILURE;
  }

  vtkPolyData* input = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  vtkPolyData* flowed = flow->GetOutput();
  vtkPolyData* pieces = cut->GetOutput();
  vtkPolyData* flat = flatten->GetOutput(0);
  vtkPolyData* layout = flatten->GetOutput(1);
  namespace names = vtkDevelopabilityArrayNames;
  const double initialEnergy = fieldValue(flowed, names::EnergyHistory, 0);
  const double finalEnergy = fieldValue(flowed, names::TotalEnergy);
  const double flipped = fieldValue(flat, names::FlippedTriangles);
  std::cout << "input points:      " << input->GetNumberOfPoints() << "\n"
            << "flow iterations:   " << fieldValue(flowed, names::Iterations) << "\n"
            << "energy:            " << initialEnergy << " -> " << finalEnergy << "\n"
            << "punctures:         " << fieldValue(pieces, names::NumberOfPunctures) << "\n"
            << "cut pieces:        " << fieldValue(pieces, names::NumberOfPieces) << "\n"
            << "seam length:       " << fieldValue(pieces, names::SeamLength) << "\n"
            << "layout pieces:     " << fieldValue(flat, names::NumberOfPieces) << "\n"
            << "mean |log sigma|:  " << fieldValue(flat, names::MeanAbsLogConformalFactor) << "\n"
            << "flipped triangles: " << flipped << "\n"
            << "layout points:     " << layout->GetNumberOfPoints() << "\n"
            << "wrote " << argv[2] << "\n";

  if (check)
  {
    // NaN comparisons are false: a missing array fails the check too.
    const bool energyLowered = finalEnergy < initialEnergy;
    const bool noFlips = flipped == 0.0;
    const bool hasLayout = layout->GetNumberOfPoints() > 0 && layout->GetNumberOfPolys() > 0;
    if (!energyLowered || !noFlips || !hasLayout)
    {
      std::cerr << "check failed: energy lowered " << energyLowered << ", no flipped triangles "
                << noFlips << ", layout present " << hasLayout << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "check passed\n";
  }
  return EXIT_SUCCESS;
}
