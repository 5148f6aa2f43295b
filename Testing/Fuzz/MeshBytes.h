// Decodes arbitrary bytes as a small mesh (points, cells, sizes, pins, method, sweep mode,
// sweep cap) for the fuzzers.
//
// The encoding is made so that short inputs already mean something: a point is a lattice
// point plus a small offset unless its tag byte asks for a raw double (NaN, infinity,
// 1e300, denormals), a cell is a lattice quad unless its tag asks for explicit indices (out
// of range, repeated, 3-6 of them), a size is about 1 unless its byte asks for 0, -1, NaN,
// infinity or an extreme value, and one byte scales the whole mesh by 2^-128..2^127.
#ifndef ElasticQuad_MeshBytes_h
#define ElasticQuad_MeshBytes_h

#include "Mesh/PlanarFrame.h"
#include "Solve/Sweeps.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ElasticQuadFuzz
{
struct DecodedMesh
{
  std::vector<ElasticQuad::Vector3> Points;
  std::vector<std::vector<ElasticQuad::Index>> Cells; ///< any length, indices unchecked
  std::vector<double> Sizes;                          ///< may be shorter or longer than Points
  std::vector<std::uint8_t> Pinned;                   ///< empty or one per point
  ElasticQuad::SmoothingMethod Method = ElasticQuad::SmoothingMethod::Elastic;
  ElasticQuad::SweepMode Mode = ElasticQuad::SweepMode::ColoredGaussSeidel;
  int MaximumSweeps = 1;
};

DecodedMesh DecodeMesh(const std::uint8_t* data, std::size_t size);
} // namespace ElasticQuadFuzz

#endif
