// One mesh from the pieces a partition cut it into, numbered canonically.
//
// A distributed run gathers every rank's piece and smooths the whole mesh once (its ranks
// sharing the sweeps of that one mesh, Solve/SweepPartition.h), so the result
// must not depend on how the mesh was cut or numbered: points shared by several pieces (seams,
// ghost layers; told by their global ids) become one point, quads given by several pieces become one quad, and both are
// numbered in an order that depends only on the geometry. A serial run goes through the same
// merge with its single piece, which is what makes serial and distributed results equal bit
// for bit, on any number of ranks and any partition, and a serial result independent of the
// input's point and cell order.
#ifndef ElasticQuad_MergePieces_h
#define ElasticQuad_MergePieces_h

#include "Base/Geometry.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ElasticQuad
{
/// One piece of a mesh in its own numbering: every point of the piece (those no quad or
/// triangle uses are ignored), its quads and its triangles.
struct MeshPiece
{
  std::vector<Vector3> Points;
  /// What makes two points of different pieces the same point: a global id per point (two
  /// points are one when their ids and coordinates are equal), or empty: then this piece's
  /// points are all distinct, which only a lone piece may be (MergePieces).
  std::vector<std::int64_t> Identity;
  /// Flags per point, the caller's (0: none; the VTK filter's are ElasticQuadPiece::PointFlag),
  /// merged by bitwise OR; empty: none.
  std::vector<std::uint8_t> Pinned;
  std::vector<double> Size;         ///< desired size per point; empty: none given
  std::vector<Quad> Quads;          ///< in the piece's point numbers, orientation as given
  std::vector<Triangle> Triangles;  ///< the same for the triangles of a quad-dominant mesh
};

/// The merged mesh and, for each piece, where its points and quads went.
struct MergedMesh
{
  std::vector<Vector3> Points;
  std::vector<std::uint8_t> Pinned; ///< one per point: the OR of its pieces' flags
  std::vector<double> Size;         ///< one per point, or empty when no piece gave sizes
  /// Each quad rotated so its smallest point comes first (its cyclic order, so its
  /// orientation, kept), all sorted.
  std::vector<Quad> Quads;
  std::vector<Triangle> Triangles; ///< the same for the triangles
  /// PointOf[p][i]: the merged point of piece p's point i, or -1 when no cell uses it.
  std::vector<std::vector<Index>> PointOf;
  /// QuadOf[p][q]: the merged quad of piece p's quad q.
  std::vector<std::vector<Index>> QuadOf;
  /// TriangleOf[p][t]: the merged triangle of piece p's triangle t.
  std::vector<std::vector<Index>> TriangleOf;
  std::string Error; ///< set when the pieces do not fit together; the rest is then unset
};

/// Merges the pieces. Points are ordered along a Morton (Z-order) curve through the bounding
/// box of all used points, ties broken by the exact coordinates, then, for distinct points at
/// one place, by the cells that use them: an order of the geometry alone, which keeps
/// neighbours close in memory too. Points of different pieces are joined by their global ids
/// only, never by equal coordinates (which cannot tell a seam from a slit): when more than one
/// piece has cells they must all give identities, else Error says so. A lone piece needs
/// none: its points stay distinct, coincident ones too (a slit), as in a serial run. All pieces
/// must give sizes or none, and identities or none.
MergedMesh MergePieces(const std::vector<MeshPiece>& pieces);
} // namespace ElasticQuad

#endif
