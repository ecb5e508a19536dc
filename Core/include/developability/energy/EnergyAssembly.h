#pragma once
/// @file EnergyAssembly.h
/// The machinery every per-vertex energy shares: per-face geometry buffers, and the assembly of the
/// gradient of Σ_i E_i from face-local sensitivities by the chain rule of App. B.1 (eq. 7–9).
///
/// Each vertex term E_i depends only on the faces of its star St(i). A term reports, for every face
/// f ∈ St(i), its sensitivities to the face's unit normal N_f, area vector A_f N_f and the tip
/// angle θ_i^f at i's corner; setFaceContribution() turns them into ∂E_i/∂f_t for the three
/// vertices t of f. Each (face, corner) slot has exactly one owner vertex, so owners write in
/// parallel without races, and gather() sums every vertex's slots in a fixed order: results are
/// identical for any thread count, with no allocation after reset().

#include "developability/energy/Energy.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// Sensitivities of one vertex term E_i to the geometry of one face f of its star.
struct FaceSensitivity
{
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< ∂E_i/∂N_f (unit normal)
  Eigen::Vector3d areaVector = Eigen::Vector3d::Zero(); ///< ∂E_i/∂(A_f N_f) (½ (f_j−f_i)×(f_k−f_i))
  double cornerAngle = 0.0;                             ///< ∂E_i/∂θ_i^f (angle at i's corner)
};

/// Gradient blocks of a sum of vertex terms over a fixed connectivity.
class VertexTermGradient
{
public:
  /// Allocates the blocks for @p numberOfFaces faces (27 doubles each).
  void reset(Index numberOfFaces);

  /// Stores ∂E_owner/∂f_t (t = 0, 1, 2) for face @p f whose corner @p ownerCorner is the owner:
  ///   (∂N/∂f_t)ᵀ s.normal = N ((e_t × N)·s.normal) / (2A)      (eq. 8)
  ///   (∂(A N)/∂f_t)ᵀ s.areaVector = ½ s.areaVector × e_t      (eq. 7 in vector form)
  ///   s.cornerAngle ∇_{f_t} θ_owner                            (eq. 9)
  /// with e_t = f_{t+2} − f_{t+1} the edge opposite corner t. Zero-area faces contribute nothing
  /// (their normal is undefined; the energies give them zero weight).
  void setFaceContribution(Index f, int ownerCorner, const FaceSensitivity& s,
    const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const FaceGeometry& geometry);

  /// Whether reset() allocated the blocks.
  bool allocated() const { return !blocks_.empty(); }

  /// Zeroes the slot of (f, ownerCorner), e.g. for vertices without a term.
  void clearFaceContribution(Index f, int ownerCorner);

  /// ∂(Σ_i E_i)/∂f_p for every vertex p (#V×3), summing the slots of p's star in star order.
  void gather(const VertexStars& stars, Eigen::MatrixX3d& gradient) const;

private:
  /// Face f, owner corner c, target corner t: blocks_[27 f + 9 c + 3 t + (0..2)].
  std::vector<double> blocks_;
};

/// The faces cut into chunks of consecutive faces (chunkSize each, the last one shorter), the
/// chunks in groups of which no two share a vertex (greedy colouring in chunk order). The chunks of
/// one group may add their faces' contributions to their vertices' gradient rows in parallel
/// without races, each chunk in face order, and every vertex receives its contributions in the
/// same order for any thread count — without the 27 doubles per face of VertexTermGradient, and
/// with the locality of consecutive faces.
struct FaceColoring
{
  Index chunkSize = 1;
  Index numberOfFaces = 0;
  std::vector<Index> groupOffsets; ///< group k: chunks[groupOffsets[k] .. groupOffsets[k + 1])
  std::vector<Index> chunks;       ///< chunk c: faces [c chunkSize, min((c + 1) chunkSize, #F))
  Index numberOfGroups() const
  {
    return groupOffsets.empty() ? 0 : static_cast<Index>(groupOffsets.size()) - 1;
  }
};

/// Colours the chunks of (@p faces, @p stars) as FaceColoring describes.
FaceColoring colorFacesBySharedVertices(
  const Eigen::MatrixX3i& faces, const VertexStars& stars, Index chunkSize = 512);

/// Base of the energies whose terms live on vertex stars: it holds the connectivity, which
/// vertices have a term (hasEnergyTerm()), the face-geometry buffers, the per-vertex terms and the
/// gradient blocks, and does the parts of evaluate() that every such energy shares. A derived
/// evaluate() is: beginEvaluation(); a parallel loop over vertices filling terms_[v] and, when a
/// gradient is wanted, v's gradient slots; return finishEvaluation().
class VertexStarEnergy : public DevelopabilityEnergy
{
protected:
  /// Whether the terms read the tip angles θ (geometry_.angles); without them beginEvaluation()
  /// computes normals and areas only.
  enum class TipAngles
  {
    Needed,
    NotNeeded
  };

  /// @p energyName names the energy in error messages. Without @p gradientBlocks the derived
  /// energy writes the gradient itself (finishEvaluation() then does not gather).
  VertexStarEnergy(const char* energyName, const Eigen::MatrixX3i& faces, const VertexStars& stars,
    bool gradientBlocks = true, TipAngles tipAngles = TipAngles::Needed);

  /// Throws InvalidInputError unless @p vertices has one row per vertex; fills geometry_.
  void beginEvaluation(const Eigen::MatrixX3d& vertices);

  /// Σ_i terms_[i], summed in vertex order (identical for any thread count); copies the terms into
  /// @p vertexTerms and, with gradient blocks, gathers the gradient into @p gradient when they are
  /// non-null.
  double finishEvaluation(Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms) const;

  const char* energyName_;
  const Eigen::MatrixX3i& faces_;
  const VertexStars& stars_;
  std::vector<char> hasTerm_; ///< hasEnergyTerm() of each vertex
  TipAngles tipAngles_;
  // Scratch, sized once.
  FaceGeometry geometry_;             ///< N_f, A_f (and θ if needed) of the current positions
  Eigen::VectorXd terms_;             ///< E_i (0 where the vertex has no term)
  VertexTermGradient gradientBlocks_; ///< slots of never-written vertices stay zero
};

} // namespace developability
