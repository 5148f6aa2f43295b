#include "Quality/StoppingRule.h"

#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"
#include "Quality/SurfaceCells.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ElasticQuad
{
namespace
{
constexpr double RadiansPerDegree = 0.017453292519943295769236907684886;

// A cell's Oddy distortion and whether it is inverted: in the plane, or (a surface run) in
// the cell's own plane (Quality/SurfaceCells.h), which is where the surface sweeps' guard
// keeps it; the surface run checks inversion against the surface itself.
struct CellShapeValue
{
  double Distortion;
  bool Inverted;
};
template <std::size_t N>
CellShapeValue PlaneCellShape(const std::array<Vector2, N>& corners)
{
  if constexpr (N == 4)
  {
    return { QuadDistortion(corners), IsInvertedQuad(corners) };
  }
  else
  {
    return { TriangleDistortion(corners), IsInvertedTriangle(corners) };
  }
}
CellShapeValue CellShape(const std::vector<Vector2>& positions, const Quad& quad)
{
  return PlaneCellShape(QuadCorners(positions, quad));
}
CellShapeValue CellShape(const std::vector<Vector2>& positions, const Triangle& triangle)
{
  return PlaneCellShape(TriangleCorners(positions, triangle));
}
CellShapeValue CellShape(const std::vector<Vector3>& points, const Quad& quad)
{
  return PlaneCellShape(QuadInOwnPlane(CornerPoints(points, quad)));
}
CellShapeValue CellShape(const std::vector<Vector3>& points, const Triangle& triangle)
{
  return PlaneCellShape(TriangleInOwnPlane(CornerPoints(points, triangle)));
}

Index NumberOfBlocks(std::size_t items)
{
  return static_cast<Index>((items + ObjectiveBlockSize - 1) / ObjectiveBlockSize);
}

// The sum of per-block partial sums, in block order.
double SumInOrder(const std::vector<double>& partials)
{
  double total = 0.0;
  for (const double partial : partials)
  {
    total += partial;
  }
  return total;
}

// The smallest corner of cell c (quads first, then triangles).
Index SmallestCorner(const QuadMesh& mesh, std::size_t c)
{
  const std::size_t quads = mesh.Quads.size();
  if (c < quads)
  {
    return *std::min_element(mesh.Quads[c].begin(), mesh.Quads[c].end());
  }
  const Triangle& triangle = mesh.Triangles[c - quads];
  return *std::min_element(triangle.begin(), triangle.end());
}

// Whether this rank sums vertex block `block` (every block without ranks).
bool SumsVertexBlock(const QuadMesh& mesh, Index block, const RankLink* ranks)
{
  return !ranks ||
    ObjectiveVertexRank(mesh, block * ObjectiveBlockSize, ranks->NumberOfRanks()) == ranks->Rank();
}

bool SumsCellBlock(const QuadMesh& mesh, std::size_t block, const RankLink* ranks)
{
  return !ranks ||
    ObjectiveCellRank(mesh, block * ObjectiveBlockSize, ranks->NumberOfRanks()) == ranks->Rank();
}
} // namespace

int ObjectiveVertexRank(const QuadMesh& mesh, Index v, int ranks)
{
  return ShareOwner(v - v % ObjectiveBlockSize, ranks, mesh.NumberOfPoints);
}

int ObjectiveCellRank(const QuadMesh& mesh, std::size_t c, int ranks)
{
  return ShareOwner(SmallestCorner(mesh, c - c % ObjectiveBlockSize), ranks, mesh.NumberOfPoints);
}

ObjectiveShare ShareObjective(const QuadMesh& mesh, int rank, int ranks,
  const std::vector<Index>& localVertex, const std::vector<Index>& localCell)
{
  ObjectiveShare share;
  const std::size_t numberOfCells = mesh.Quads.size() + mesh.Triangles.size();
  share.VertexBlocks = NumberOfBlocks(static_cast<std::size_t>(mesh.NumberOfPoints));
  share.CellBlocks = NumberOfBlocks(numberOfCells);
  share.Edges = static_cast<Index>(mesh.NumberOfEdges());
  share.Cells = static_cast<Index>(numberOfCells);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    share.GrowthPairs += OppositeNeighbourPairs(mesh, v).empty() ? 0 : 2;
  }
  for (Index block = 0; block < share.VertexBlocks; ++block)
  {
    if (ObjectiveVertexRank(mesh, block * ObjectiveBlockSize, ranks) != rank)
    {
      continue;
    }
    share.VertexBlockIds.push_back(block);
    const Index end = std::min<Index>((block + 1) * ObjectiveBlockSize, mesh.NumberOfPoints);
    for (Index v = block * ObjectiveBlockSize; v < end; ++v)
    {
      if (mesh.IsUsed(v))
      {
        share.BlockVertices.push_back(localVertex[v]);
      }
    }
    share.VertexBlockOffsets.push_back(static_cast<Index>(share.BlockVertices.size()));
  }
  for (Index block = 0; block < share.CellBlocks; ++block)
  {
    if (ObjectiveCellRank(mesh, static_cast<std::size_t>(block) * ObjectiveBlockSize, ranks) != rank)
    {
      continue;
    }
    share.CellBlockIds.push_back(block);
    const std::size_t begin = static_cast<std::size_t>(block) * ObjectiveBlockSize;
    const std::size_t end = std::min(begin + ObjectiveBlockSize, numberOfCells);
    for (std::size_t c = begin; c < end; ++c)
    {
      share.BlockCells.push_back(localCell[c]);
    }
    share.CellBlockOffsets.push_back(static_cast<Index>(share.BlockCells.size()));
  }
  return share;
}

QualityObjective::QualityObjective(
  const QuadMesh& mesh, const std::vector<double>& size, const ObjectiveShare* share)
  : Mesh(mesh)
  , Size(size)
  , Share(share)
{
  this->OppositeOfFirst.assign(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const auto pairs = OppositeNeighbourPairs(mesh, v);
    if (!pairs.empty())
    {
      // The first pair holds the first neighbour (OppositeNeighbourPairs scans in order).
      const Index* around = mesh.Neighbours.data() + mesh.NeighbourOffsets[v];
      this->OppositeOfFirst[v] =
        static_cast<std::uint8_t>(std::find(around, around + 4, pairs[0].second) - around);
      this->NumberOfGrowthPairs += 2;
    }
  }
}

double QualityObjective::operator()(const std::vector<Vector2>& positions) const
{
  bool anyInverted = false;
  return this->Evaluate(positions, anyInverted);
}

double QualityObjective::Evaluate(const std::vector<Vector2>& positions, bool& anyInverted,
  const ParallelFor& parallelFor, RankLink* ranks) const
{
  return this->EvaluateAt(positions, anyInverted, parallelFor, ranks);
}

double QualityObjective::Evaluate(const std::vector<Vector3>& points, bool& anyInverted,
  const ParallelFor& parallelFor, RankLink* ranks) const
{
  return this->EvaluateAt(points, anyInverted, parallelFor, ranks);
}

template <typename Point>
double QualityObjective::EvaluateAt(const std::vector<Point>& positions, bool& anyInverted,
  const ParallelFor& parallelFor, RankLink* ranks) const
{
  const QuadMesh& mesh = this->Mesh;
  const std::vector<double>& size = this->Size;
  const ObjectiveShare* share = this->Share;
  // Vertex v's terms: the edges to its higher neighbours (so every edge once, in
  // ForEachEdge's order within a block) and its growth pairs.
  auto addVertexTerms = [&](Index v, double& sizeError, double& growthError) {
    auto addGrowth = [&](Index a, Index c) {
      growthError += std::abs(
        GrowthSlopeError(positions[a], positions[v], positions[c], size[a], size[v], size[c]));
    };
    const Index* around = mesh.Neighbours.data() + mesh.NeighbourOffsets[v];
    const Index count = mesh.NumberOfNeighboursOf(v);
    for (Index n = 0; n < count; ++n)
    {
      if (around[n] > v)
      {
        sizeError += SideSizeError(positions[v], positions[around[n]], size[v], size[around[n]]);
      }
    }
    const int opposite = this->OppositeOfFirst[v];
    if (opposite != 0)
    {
      // The pairs in OppositeNeighbourPairs' order: the first neighbour's, then the other
      // two ascending, so the sum is the same as over its list.
      const int first = opposite == 1 ? 2 : 1;
      const int second = opposite == 3 ? 2 : 3;
      addGrowth(around[0], around[opposite]);
      addGrowth(around[first], around[second]);
    }
  };
  // The cells: quads, then the triangles of a quad-dominant mesh (TriangleDistortion).
  const std::size_t numberOfQuads = mesh.Quads.size();
  auto addCellTerms = [&](std::size_t c, double& shapeError, bool& inverted) {
    const CellShapeValue shape = c < numberOfQuads
      ? CellShape(positions, mesh.Quads[c])
      : CellShape(positions, mesh.Triangles[c - numberOfQuads]);
    inverted = inverted || shape.Inverted;
    // D >= 0 in exact arithmetic (AM-GM); rounding can give -1e-16 on a perfect square.
    shapeError += std::sqrt(std::max(0.0, 0.5 * shape.Distortion));
  };
  const std::size_t numberOfCells =
    share ? static_cast<std::size_t>(share->Cells) : numberOfQuads + mesh.Triangles.size();
  const Index vertexBlocks = share
    ? share->VertexBlocks
    : NumberOfBlocks(static_cast<std::size_t>(mesh.NumberOfPoints));
  const Index cellBlocks = share ? share->CellBlocks : NumberOfBlocks(numberOfCells);
  std::vector<double> sizeErrors(vertexBlocks, 0.0);
  std::vector<double> growthErrors(vertexBlocks, 0.0);
  std::vector<double> shapeErrors(cellBlocks, 0.0);
  std::vector<std::uint8_t> invertedIn(cellBlocks, 0);
  if (share)
  {
    const Index summed = static_cast<Index>(share->VertexBlockIds.size());
    parallelFor(summed, [&](Index first, Index end) {
      for (Index b = first; b < end; ++b)
      {
        double sizeError = 0.0;
        double growthError = 0.0;
        for (Index n = share->VertexBlockOffsets[b]; n < share->VertexBlockOffsets[b + 1]; ++n)
        {
          addVertexTerms(share->BlockVertices[n], sizeError, growthError);
        }
        sizeErrors[share->VertexBlockIds[b]] = sizeError;
        growthErrors[share->VertexBlockIds[b]] = growthError;
      }
    });
    const Index summedCells = static_cast<Index>(share->CellBlockIds.size());
    parallelFor(summedCells, [&](Index first, Index end) {
      for (Index b = first; b < end; ++b)
      {
        double shapeError = 0.0;
        bool inverted = false;
        for (Index n = share->CellBlockOffsets[b]; n < share->CellBlockOffsets[b + 1]; ++n)
        {
          addCellTerms(static_cast<std::size_t>(share->BlockCells[n]), shapeError, inverted);
        }
        shapeErrors[share->CellBlockIds[b]] = shapeError;
        invertedIn[share->CellBlockIds[b]] = inverted ? 1 : 0;
      }
    });
  }
  else
  {
    parallelFor(vertexBlocks, [&](Index firstBlock, Index endBlock) {
      for (Index block = firstBlock; block < endBlock; ++block)
      {
        if (!SumsVertexBlock(mesh, block, ranks))
        {
          continue;
        }
        const Index begin = block * ObjectiveBlockSize;
        const Index end = std::min<Index>(begin + ObjectiveBlockSize, mesh.NumberOfPoints);
        double sizeError = 0.0;
        double growthError = 0.0;
        for (Index v = begin; v < end; ++v)
        {
          addVertexTerms(v, sizeError, growthError);
        }
        sizeErrors[block] = sizeError;
        growthErrors[block] = growthError;
      }
    });
    parallelFor(cellBlocks, [&](Index firstBlock, Index endBlock) {
      for (Index block = firstBlock; block < endBlock; ++block)
      {
        if (!SumsCellBlock(mesh, static_cast<std::size_t>(block), ranks))
        {
          continue;
        }
        const std::size_t begin = static_cast<std::size_t>(block) * ObjectiveBlockSize;
        const std::size_t end = std::min(begin + ObjectiveBlockSize, numberOfCells);
        double shapeError = 0.0;
        bool inverted = false;
        for (std::size_t c = begin; c < end; ++c)
        {
          addCellTerms(c, shapeError, inverted);
        }
        shapeErrors[block] = shapeError;
        invertedIn[block] = inverted ? 1 : 0;
      }
    });
  }
  if (ranks)
  {
    // Every slot was filled on one rank and is 0 on the others: the sums are exact.
    std::vector<double> slots(sizeErrors);
    slots.insert(slots.end(), growthErrors.begin(), growthErrors.end());
    slots.insert(slots.end(), shapeErrors.begin(), shapeErrors.end());
    slots.insert(slots.end(), invertedIn.begin(), invertedIn.end());
    ranks->SumOverRanks(slots);
    auto next = slots.begin();
    for (std::vector<double>* partials : { &sizeErrors, &growthErrors, &shapeErrors })
    {
      std::copy_n(next, partials->size(), partials->begin());
      next += static_cast<std::ptrdiff_t>(partials->size());
    }
    std::transform(next, slots.end(), invertedIn.begin(),
      [](double count) { return count > 0.0 ? std::uint8_t(1) : std::uint8_t(0); });
  }
  anyInverted = std::find(invertedIn.begin(), invertedIn.end(), 1) != invertedIn.end();
  auto mean = [](double total, std::size_t count) {
    return count > 0 ? total / static_cast<double>(count) : 0.0;
  };
  const std::size_t edges = share ? static_cast<std::size_t>(share->Edges) : mesh.NumberOfEdges();
  const std::size_t growthPairs =
    share ? static_cast<std::size_t>(share->GrowthPairs) : this->NumberOfGrowthPairs;
  return mean(SumInOrder(sizeErrors), edges) +
    mean(SumInOrder(growthErrors), growthPairs) * RadiansPerDegree +
    mean(SumInOrder(shapeErrors), numberOfCells);
}

bool OnPlateau(double windowFall, double totalFall, double plateau)
{
  return windowFall <= plateau * totalFall;
}

template <typename Point>
BestIterateKeeperOf<Point>::BestIterateKeeperOf(const QuadMesh& mesh,
  const std::vector<double>& size, int window, double plateau, const std::vector<Point>& start,
  ParallelFor parallelFor, RankLink* ranks, const ObjectiveShare* share)
  : Objective(mesh, size, share)
  , Window(std::max(1, window))
  , Plateau(plateau)
  , For(std::move(parallelFor))
  , Ranks(ranks)
  , Positions(start)
{
  this->BestValue = this->Objective.Evaluate(start, this->BestInverted, this->For, this->Ranks);
  this->BestHistory.push_back(this->BestValue);
  if (!this->BestInverted)
  {
    this->UntangledSweep = 0;
    this->UntangledValue = this->BestValue;
  }
}

template <typename Point>
bool BestIterateKeeperOf<Point>::Record(int sweep, const std::vector<Point>& positions)
{
  bool inverted = false;
  const double value = this->Objective.Evaluate(positions, inverted, this->For, this->Ranks);
  if (value < this->BestValue)
  {
    this->BestValue = value;
    this->BestInverted = inverted;
    this->Best = sweep;
    // The copy is part of nearly every sweep's work: split like the rest.
    this->For(static_cast<Index>(positions.size()), [&](Index begin, Index end) {
      std::copy(positions.begin() + begin, positions.begin() + end, this->Positions.begin() + begin);
    });
  }
  this->BestHistory.push_back(this->BestValue);
  if (this->BestInverted)
  {
    return false;
  }
  if (this->UntangledSweep < 0)
  {
    this->UntangledSweep = sweep;
    this->UntangledValue = this->BestValue;
  }
  if (sweep - this->UntangledSweep < this->Window)
  {
    return false;
  }
  const double windowFall = this->BestHistory[sweep - this->Window] - this->BestValue;
  const double totalFall = this->UntangledValue - this->BestValue;
  if (totalFall > 0.0 && windowFall > 0.0 && this->Plateau > 0.0 && this->Plateau < 1.0)
  {
    const double share = std::min(1.0, windowFall / totalFall);
    this->Progress = std::max(this->Progress,
      std::min(0.99, std::log(share) / std::log(this->Plateau)));
  }
  return OnPlateau(windowFall, totalFall, this->Plateau);
}

template class BestIterateKeeperOf<Vector2>;
template class BestIterateKeeperOf<Vector3>;
} // namespace ElasticQuad
