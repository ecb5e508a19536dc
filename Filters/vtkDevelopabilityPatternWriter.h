/**
 * @class   vtkDevelopabilityPatternWriter
 * @brief   Writes the cutting pattern of Developability Flatten's output as SVG or DXF.
 *
 * The input is the first output of Developability Flatten (the 3D mesh with the flat layout as
 * texture coordinates, cell data PatchId, point data vtkOriginalPointIds from Seam Cut and, for
 * score lines, RulingDirection from Developability Flow). The file name's extension chooses the
 * format: .svg (a standalone SVG 1.1 document) or .dxf (ASCII DXF R2000 with the layers CUT,
 * SCORE, TAB and LABEL). Both hold one closed outline per boundary loop of every piece, a label
 * "P<k>" per piece and the same label "a<n>" on the two sides of every seam, optionally glue tabs
 * and score lines along the rulings of the bent parts.
 *
 * Size: the drawing is in Units (mm, cm, m, in or px). With Scale > 0 one input length unit is
 * drawn as Scale units (Scale 1: true scale); with Scale 0 the pattern is scaled so that the
 * longest side of all its pieces is TargetSize units, or 300 mm (in Units) when TargetSize is 0.
 *
 * The file is written in full to a temporary file beside it, then renamed over FileName: a failed
 * write (full disk, bad input) leaves an existing file untouched. Errors are reported with
 * vtkErrorMacro and the writer's ErrorCode; nothing throws.
 */
#ifndef vtkDevelopabilityPatternWriter_h
#define vtkDevelopabilityPatternWriter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string>

class vtkPolyData;

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilityPatternWriter : public vtkWriter
{
public:
  static vtkDevelopabilityPatternWriter* New();
  vtkTypeMacro(vtkDevelopabilityPatternWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write: .svg or .dxf (the extension chooses the format, case-insensitive).
  void SetFileName(const char* fileName);
  const char* GetFileName() const { return this->FileName.c_str(); }
  ///@}

  ///@{
  /// The length unit of the drawing: "mm" (default), "cm", "m", "in" or "px" (1/96 in).
  void SetUnits(const char* units);
  const char* GetUnits() const { return this->Units.c_str(); }
  ///@}

  ///@{
  /// Drawing units per input length unit (1: true scale); 0 (default): scale to TargetSize.
  virtual void SetScale(double value);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// With Scale 0: the longest side of the pattern's pieces, in Units; 0 (default): 300 mm.
  virtual void SetTargetSize(double value);
  vtkGetMacro(TargetSize, double);
  ///@}

  ///@{
  /// A glue tab along one side of every seam (default off).
  vtkSetMacro(GlueTabs, bool);
  vtkGetMacro(GlueTabs, bool);
  vtkBooleanMacro(GlueTabs, bool);
  ///@}

  ///@{
  /// Width of the glue tabs in input length units; 0 (default): 2 % of the largest piece.
  virtual void SetTabWidth(double value);
  vtkGetMacro(TabWidth, double);
  ///@}

  ///@{
  /// Score lines along the rulings of the bent parts (default off; needs RulingDirection).
  vtkSetMacro(ScoreLines, bool);
  vtkGetMacro(ScoreLines, bool);
  vtkBooleanMacro(ScoreLines, bool);
  ///@}

  ///@{
  /// Piece labels P<k>, seam labels a<n> and the legend with a scale bar (default on). Every
  /// label lies inside its piece, off the outline and off the other labels (shrunk to fit; a
  /// seam whose labels fit nowhere is left without, counted in NumberOfSeamLabelPairsLeftOut).
  vtkSetMacro(Labels, bool);
  vtkGetMacro(Labels, bool);
  vtkBooleanMacro(Labels, bool);
  ///@}

  ///@{
  /// What the last successful Write() drew: outlines (one per piece), seam label pairs (and
  /// those left out for want of room), pairs of overlapping labels (0 unless a piece label fit
  /// nowhere), piece and seam labels drawn beside their piece (no room inside), glue
  /// tabs (and of them at half width, and seams left without one), score lines, pieces under 1 %
  /// of the largest piece's area; the drawing's scale (units per input unit) and the pieces'
  /// extent in units.
  vtkGetMacro(NumberOfOutlines, int);
  vtkGetMacro(NumberOfSeamLabelPairs, int);
  vtkGetMacro(NumberOfSeamLabelPairsLeftOut, int);
  vtkGetMacro(NumberOfLabelOverlaps, int);
  vtkGetMacro(NumberOfPieceLabelsOutside, int);
  vtkGetMacro(NumberOfSeamLabelsOutside, int);
  vtkGetMacro(NumberOfGlueTabs, int);
  vtkGetMacro(NumberOfHalvedGlueTabs, int);
  vtkGetMacro(NumberOfDroppedGlueTabs, int);
  vtkGetMacro(NumberOfScoreLines, int);
  vtkGetMacro(NumberOfSmallPieces, int);
  vtkGetMacro(DrawingScale, double);
  vtkGetMacro(PatternWidth, double);
  vtkGetMacro(PatternHeight, double);
  ///@}

  /// The input (the first output of Developability Flatten).
  vtkPolyData* GetInput();

protected:
  vtkDevelopabilityPatternWriter();
  ~vtkDevelopabilityPatternWriter() override = default;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;
  std::string Units = "mm";
  double Scale = 0.0;
  double TargetSize = 0.0;
  bool GlueTabs = false;
  double TabWidth = 0.0;
  bool ScoreLines = false;
  bool Labels = true;

  int NumberOfOutlines = 0;
  int NumberOfSeamLabelPairs = 0;
  int NumberOfSeamLabelPairsLeftOut = 0;
  int NumberOfLabelOverlaps = 0;
  int NumberOfPieceLabelsOutside = 0;
  int NumberOfSeamLabelsOutside = 0;
  int NumberOfGlueTabs = 0;
  int NumberOfHalvedGlueTabs = 0;
  int NumberOfDroppedGlueTabs = 0;
  int NumberOfScoreLines = 0;
  int NumberOfSmallPieces = 0;
  double DrawingScale = 0.0;
  double PatternWidth = 0.0;
  double PatternHeight = 0.0;

private:
  vtkDevelopabilityPatternWriter(const vtkDevelopabilityPatternWriter&) = delete;
  void operator=(const vtkDevelopabilityPatternWriter&) = delete;
};

#endif
