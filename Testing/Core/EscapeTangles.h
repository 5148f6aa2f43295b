// The tangles of the 10,000-seed property run (ROBUSTNESS.md §1) that the count-keeping
// untangling sweeps leave tangled and the escape phase untangles, written out bit for bit.
//
// RandomTangledMesh(seed) builds them with std::pow, std::sin and std::cos, whose last bits
// differ between CPUs (glibc picks an FMA variant where the CPU has one): on CI's machine two
// of these seeds came out a hair different and needed no escape. The untangler itself uses only
// + - * / and sqrt, so these literal meshes replay the same everywhere.
#ifndef ElasticQuad_EscapeTangles_h
#define ElasticQuad_EscapeTangles_h

#include "TestMeshes.h"

#include <cstdint>
#include <vector>

namespace ElasticQuadTest
{
struct EscapeTangle
{
  std::uint64_t Seed = 0;           ///< the RandomTangledMesh seed it was printed from
  PlanarMesh Mesh;                  ///< Size is 1 everywhere: untangling does not read it
  std::vector<std::uint8_t> Pinned; ///< one per vertex
};

/// The meshes of seeds 2499, 5256 and 7314 as RandomTangledMesh gave them on the machine of
/// the 10,000-seed run.
std::vector<EscapeTangle> EscapeTangles();
} // namespace ElasticQuadTest

#endif
