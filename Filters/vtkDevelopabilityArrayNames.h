/**
 * @file vtkDevelopabilityArrayNames.h
 * The fixed public names of the arrays the Developability filters produce (SPEC §4). Every filter,
 * the CLI and the tests use these constants; other tools depend on the strings.
 */
#ifndef vtkDevelopabilityArrayNames_h
#define vtkDevelopabilityArrayNames_h

namespace vtkDevelopabilityArrayNames
{
// Point data of the flow output.
constexpr const char* DevelopabilityEnergy = "DevelopabilityEnergy";
constexpr const char* GaussianCurvature = "GaussianCurvature";
constexpr const char* RulingDirection = "RulingDirection";
// Field data of the flow output.
constexpr const char* TotalEnergy = "TotalEnergy";
constexpr const char* EnergyHistory = "EnergyHistory";
constexpr const char* Iterations = "Iterations";
} // namespace vtkDevelopabilityArrayNames

#endif
