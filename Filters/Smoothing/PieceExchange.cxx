#include "PieceExchange.h"

#include "Base/RankLink.h"

#include "vtkMultiProcessController.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace ElasticQuadPiece
{
namespace
{
using ElasticQuad::Index;
using ElasticQuad::MeshPiece;
using ElasticQuad::PieceResult;
using ElasticQuad::RunReport;
using ElasticQuad::Quad;
using ElasticQuad::Triangle;

// One tag per message kind, so a message can never be taken for another.
enum Tag : int
{
  PieceHeader = 73100,
  PieceError,
  PiecePoints,
  PieceIdentity,
  PiecePinned,
  PieceSize,
  PieceQuads,
  PieceTriangles,
  ResultHeader,
  ResultError,
  ResultDescription,
  ResultMoved,
  ResultPoints,
  ResultDesiredSize,
  ResultCellValues,
  ResultFlipped,
  ResultSummary,
  JobHeader,
  JobIndices,
  JobQuads,
  JobTriangles,
  JobPositions,
  JobSize,
  JobMovable
};

// Sends or receives a vector whose length both sides know already; nothing for an empty one.
template <typename T>
void SendVector(vtkMultiProcessController* controller, const std::vector<T>& data, int to, int tag)
{
  if (!data.empty())
  {
    controller->Send(data.data(), static_cast<vtkIdType>(data.size()), to, tag);
  }
}

template <typename T>
void ReceiveVector(
  vtkMultiProcessController* controller, std::vector<T>& data, std::size_t size, int from, int tag)
{
  data.resize(size);
  if (size > 0)
  {
    controller->Receive(data.data(), static_cast<vtkIdType>(size), from, tag);
  }
}

void SendString(vtkMultiProcessController* controller, const std::string& text, int to, int tag)
{
  SendVector(controller, std::vector<char>(text.begin(), text.end()), to, tag);
}

std::string ReceiveString(vtkMultiProcessController* controller, std::size_t size, int from, int tag)
{
  std::vector<char> text;
  ReceiveVector(controller, text, size, from, tag);
  return std::string(text.begin(), text.end());
}

// Points, cells and Eigen vectors travel as flat arrays of their scalars.
std::vector<double> FlatPoints(const std::vector<ElasticQuad::Vector3>& points)
{
  std::vector<double> flat;
  flat.reserve(3 * points.size());
  for (const ElasticQuad::Vector3& p : points)
  {
    flat.insert(flat.end(), { p.x(), p.y(), p.z() });
  }
  return flat;
}

// Cells travel as their corners, cell after cell.
template <std::size_t N>
std::vector<Index> FlatCells(const std::vector<std::array<Index, N>>& cells)
{
  std::vector<Index> flat;
  flat.reserve(N * cells.size());
  for (const std::array<Index, N>& cell : cells)
  {
    flat.insert(flat.end(), cell.begin(), cell.end());
  }
  return flat;
}

template <std::size_t N>
std::vector<std::array<Index, N>> CellsFromFlat(const std::vector<Index>& flat)
{
  std::vector<std::array<Index, N>> cells(flat.size() / N);
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    std::copy_n(flat.begin() + N * c, N, cells[c].begin());
  }
  return cells;
}

// Broadcast from rank 0 of a vector whose length every rank already has (`data` sized).
template <typename T>
void BroadcastVector(vtkMultiProcessController* controller, std::vector<T>& data)
{
  if (!data.empty())
  {
    controller->Broadcast(data.data(), static_cast<vtkIdType>(data.size()), 0);
  }
}
} // namespace

void GatherPieces(vtkMultiProcessController* controller, InputPiece& local,
  const std::string& localError, std::vector<MeshPiece>& pieces, std::vector<std::string>& errors,
  int& pointType)
{
  const int ranks = controller->GetNumberOfProcesses();
  if (controller->GetLocalProcessId() != 0)
  {
    const MeshPiece& mesh = local.Mesh;
    long header[8] = { static_cast<long>(localError.size()), static_cast<long>(mesh.Points.size()),
      static_cast<long>(mesh.Quads.size()), static_cast<long>(mesh.Identity.size()),
      static_cast<long>(mesh.Pinned.size()), static_cast<long>(mesh.Size.size()),
      local.PointType, static_cast<long>(mesh.Triangles.size()) };
    if (!localError.empty())
    {
      std::fill(header + 1, header + 6, 0L);
      header[7] = 0;
    }
    controller->Send(header, 8, 0, PieceHeader);
    if (!localError.empty())
    {
      SendString(controller, localError, 0, PieceError);
      return;
    }
    SendVector(controller, FlatPoints(mesh.Points), 0, PiecePoints);
    SendVector(controller, mesh.Identity, 0, PieceIdentity);
    SendVector(controller, mesh.Pinned, 0, PiecePinned);
    SendVector(controller, mesh.Size, 0, PieceSize);
    SendVector(controller, FlatCells(mesh.Quads), 0, PieceQuads);
    SendVector(controller, FlatCells(mesh.Triangles), 0, PieceTriangles);
    return;
  }
  pieces.clear();
  pieces.resize(ranks);
  errors.assign(ranks, std::string());
  pieces[0] = std::move(local.Mesh);
  errors[0] = localError;
  pointType = local.PointType;
  bool typeFromAPiece = !pieces[0].Quads.empty();
  for (int rank = 1; rank < ranks; ++rank)
  {
    long header[8];
    controller->Receive(header, 8, rank, PieceHeader);
    if (!typeFromAPiece && header[2] > 0)
    {
      pointType = static_cast<int>(header[6]); // the first piece with quads says
      typeFromAPiece = true;
    }
    if (header[0] > 0)
    {
      errors[rank] = ReceiveString(controller, header[0], rank, PieceError);
      continue;
    }
    MeshPiece& mesh = pieces[rank];
    std::vector<double> flat;
    ReceiveVector(controller, flat, 3 * header[1], rank, PiecePoints);
    mesh.Points.resize(header[1]);
    for (long v = 0; v < header[1]; ++v)
    {
      mesh.Points[v] = { flat[3 * v], flat[3 * v + 1], flat[3 * v + 2] };
    }
    ReceiveVector(controller, mesh.Identity, header[3], rank, PieceIdentity);
    ReceiveVector(controller, mesh.Pinned, header[4], rank, PiecePinned);
    ReceiveVector(controller, mesh.Size, header[5], rank, PieceSize);
    std::vector<Index> corners;
    ReceiveVector(controller, corners, 4 * header[2], rank, PieceQuads);
    mesh.Quads = CellsFromFlat<4>(corners);
    ReceiveVector(controller, corners, 3 * header[7], rank, PieceTriangles);
    mesh.Triangles = CellsFromFlat<3>(corners);
  }
}

void AnnounceSweepJobs(
  vtkMultiProcessController* controller, const ElasticQuad::SmoothingSettings* settings)
{
  long shared = settings ? 1 : 0;
  controller->Broadcast(&shared, 1, 0);
  if (!settings)
  {
    return;
  }
  // Every rank runs this same program: the settings record travels as its bytes.
  static_assert(std::is_trivially_copyable<ElasticQuad::SmoothingSettings>::value,
    "the settings must be plain data to travel as bytes");
  std::vector<unsigned char> record(sizeof(*settings));
  std::memcpy(record.data(), settings, sizeof(*settings));
  BroadcastVector(controller, record);
}

namespace
{
// A sub-mesh job's integers travel in one stream: counts, then the cells, then the lists of
// the partition and of the objective share, each list as its length and its items.
void AppendList(std::vector<Index>& stream, const std::vector<Index>& list)
{
  stream.push_back(static_cast<Index>(list.size()));
  stream.insert(stream.end(), list.begin(), list.end());
}

void AppendLists(std::vector<Index>& stream, const std::vector<std::vector<Index>>& lists)
{
  stream.push_back(static_cast<Index>(lists.size()));
  for (const std::vector<Index>& list : lists)
  {
    AppendList(stream, list);
  }
}

// Reads a stream AppendList wrote; throws on a stream that ends early.
class IndexReader
{
public:
  explicit IndexReader(const std::vector<Index>& stream)
    : Stream(stream)
  {
  }
  Index Next()
  {
    if (this->At >= this->Stream.size())
    {
      throw std::runtime_error("the sub-mesh job rank 0 sent ends early");
    }
    return this->Stream[this->At++];
  }
  std::vector<Index> Items(std::size_t count)
  {
    if (this->Stream.size() - this->At < count)
    {
      throw std::runtime_error("the sub-mesh job rank 0 sent ends early");
    }
    std::vector<Index> items(this->Stream.begin() + static_cast<std::ptrdiff_t>(this->At),
      this->Stream.begin() + static_cast<std::ptrdiff_t>(this->At + count));
    this->At += count;
    return items;
  }
  std::vector<Index> List() { return this->Items(static_cast<std::size_t>(this->Next())); }
  std::vector<std::vector<Index>> Lists()
  {
    std::vector<std::vector<Index>> lists(static_cast<std::size_t>(this->Next()));
    for (std::vector<Index>& list : lists)
    {
      list = this->List();
    }
    return lists;
  }

private:
  const std::vector<Index>& Stream;
  std::size_t At = 0;
};
} // namespace

// A sub-mesh job's cells and positions travel straight from their arrays, without a copy:
// rank 0 holds the whole mesh while it sends.
static_assert(sizeof(ElasticQuad::Quad) == 4 * sizeof(Index) &&
    sizeof(ElasticQuad::Triangle) == 3 * sizeof(Index) &&
    sizeof(ElasticQuad::Vector2) == 2 * sizeof(double),
  "cells and positions must be packed arrays of their scalars");

template <typename Cell>
void SendCells(vtkMultiProcessController* controller, const std::vector<Cell>& cells, int to, int tag)
{
  if (!cells.empty())
  {
    controller->Send(reinterpret_cast<const Index*>(cells.data()),
      static_cast<vtkIdType>(sizeof(Cell) / sizeof(Index) * cells.size()), to, tag);
  }
}

template <typename Cell>
void ReceiveCells(
  vtkMultiProcessController* controller, std::vector<Cell>& cells, std::size_t count, int tag)
{
  cells.resize(count);
  if (count > 0)
  {
    controller->Receive(reinterpret_cast<Index*>(cells.data()),
      static_cast<vtkIdType>(sizeof(Cell) / sizeof(Index) * count), 0, tag);
  }
}

void SendSubMeshJob(
  vtkMultiProcessController* controller, int rank, const ElasticQuad::SubMeshJob& job)
{
  const ElasticQuad::SweepShare& share = job.Share;
  const ElasticQuad::SweepPartition& partition = share.Partition;
  const ElasticQuad::ObjectiveShare& objective = share.Objective;
  std::vector<Index> stream = { share.VerticesPerSweep, share.UntanglingSweeps, partition.Rank,
    partition.NumberOfRanks, objective.VertexBlocks, objective.CellBlocks, objective.Edges,
    objective.GrowthPairs, objective.Cells };
  AppendLists(stream, partition.OwnedClasses);
  for (const auto* lists : { &partition.Send, &partition.Receive })
  {
    stream.push_back(static_cast<Index>(lists->size()));
    for (const std::vector<std::vector<Index>>& byRank : *lists)
    {
      AppendLists(stream, byRank);
    }
  }
  AppendList(stream, partition.Owned[partition.Rank]);
  for (const std::vector<Index>* list : { &objective.VertexBlockIds,
         &objective.VertexBlockOffsets, &objective.BlockVertices, &objective.CellBlockIds,
         &objective.CellBlockOffsets, &objective.BlockCells })
  {
    AppendList(stream, *list);
  }
  long header[4] = { static_cast<long>(stream.size()), static_cast<long>(job.NumberOfPoints),
    static_cast<long>(job.Quads.size()), static_cast<long>(job.Triangles.size()) };
  controller->Send(header, 4, rank, JobHeader);
  SendVector(controller, stream, rank, JobIndices);
  SendCells(controller, job.Quads, rank, JobQuads);
  SendCells(controller, job.Triangles, rank, JobTriangles);
  if (!job.Positions.empty())
  {
    controller->Send(reinterpret_cast<const double*>(job.Positions.data()),
      static_cast<vtkIdType>(2 * job.Positions.size()), rank, JobPositions);
  }
  SendVector(controller, job.Size, rank, JobSize);
  SendVector(controller, job.Movable, rank, JobMovable);
}

void SendNoSubMeshJob(vtkMultiProcessController* controller, int rank)
{
  long header[4] = { -1, 0, 0, 0 };
  controller->Send(header, 4, rank, JobHeader);
}

bool ReceiveSweepJob(vtkMultiProcessController* controller, SweepJob& job, bool& announced)
{
  long shared = 0;
  controller->Broadcast(&shared, 1, 0);
  announced = shared != 0;
  if (!announced)
  {
    return false;
  }
  // Everything is received before anything is checked: rank 0 goes on sending until every
  // job is out, so a rank that stopped half-way would leave it waiting.
  std::vector<unsigned char> record(sizeof(job.Settings));
  BroadcastVector(controller, record);
  std::memcpy(&job.Settings, record.data(), sizeof(job.Settings));
  long header[4];
  controller->Receive(header, 4, 0, JobHeader);
  if (header[0] < 0)
  {
    throw ElasticQuad::AnotherRankFailed(); // rank 0 reports why
  }
  std::vector<Index> stream;
  ReceiveVector(controller, stream, static_cast<std::size_t>(header[0]), 0, JobIndices);
  const std::size_t points = static_cast<std::size_t>(header[1]);
  std::vector<ElasticQuad::Quad> quads;
  ReceiveCells(controller, quads, static_cast<std::size_t>(header[2]), JobQuads);
  std::vector<ElasticQuad::Triangle> triangles;
  ReceiveCells(controller, triangles, static_cast<std::size_t>(header[3]), JobTriangles);
  job.Positions.resize(points);
  if (points > 0)
  {
    controller->Receive(reinterpret_cast<double*>(job.Positions.data()),
      static_cast<vtkIdType>(2 * points), 0, JobPositions);
  }
  ReceiveVector(controller, job.Size, points, 0, JobSize);
  ReceiveVector(controller, job.Movable, points, 0, JobMovable);

  IndexReader read(stream);
  ElasticQuad::SweepShare& share = job.Share;
  share.VerticesPerSweep = read.Next();
  share.UntanglingSweeps = read.Next();
  ElasticQuad::SweepPartition& partition = share.Partition;
  partition.Rank = read.Next();
  partition.NumberOfRanks = read.Next();
  ElasticQuad::ObjectiveShare& objective = share.Objective;
  objective.VertexBlocks = read.Next();
  objective.CellBlocks = read.Next();
  objective.Edges = read.Next();
  objective.GrowthPairs = read.Next();
  objective.Cells = read.Next();
  if (points > static_cast<std::size_t>(ElasticQuad::MaximumIndex) ||
    partition.Rank != controller->GetLocalProcessId() ||
    partition.NumberOfRanks != controller->GetNumberOfProcesses())
  {
    throw std::runtime_error("the sub-mesh job rank 0 sent does not fit this rank");
  }
  partition.OwnedClasses = read.Lists();
  for (auto* lists : { &partition.Send, &partition.Receive })
  {
    lists->resize(static_cast<std::size_t>(read.Next()));
    for (std::vector<std::vector<Index>>& byRank : *lists)
    {
      byRank = read.Lists();
    }
  }
  partition.Owned.assign(static_cast<std::size_t>(partition.NumberOfRanks), {});
  partition.Owned[partition.Rank] = read.List();
  for (std::vector<Index>* list : { &objective.VertexBlockIds, &objective.VertexBlockOffsets,
         &objective.BlockVertices, &objective.CellBlockIds, &objective.CellBlockOffsets,
         &objective.BlockCells })
  {
    *list = read.List();
  }
  std::vector<Index>().swap(stream);
  // The cells in the whole mesh's order and the vertices in its order give each vertex's
  // cells, neighbours and corners in the whole mesh's order (Solve/SweepShare.h).
  ElasticQuad::QuadMeshOrError built = ElasticQuad::BuildQuadMesh(
    static_cast<Index>(points), std::move(quads), std::move(triangles));
  if (!built.Error.empty())
  {
    throw std::runtime_error("the sub-mesh rank 0 sent does not build: " + built.Error);
  }
  job.Mesh = std::move(built.Mesh);
  return true;
}

void SendResults(vtkMultiProcessController* controller, std::vector<PieceResult>& results,
  const RunReport& report, const std::string& error)
{
  for (int rank = 1; rank < controller->GetNumberOfProcesses(); ++rank)
  {
    static const PieceResult none;
    const PieceResult& result = error.empty() ? results[rank] : none;
    long header[7] = { static_cast<long>(error.size()), static_cast<long>(result.Moved.size()),
      static_cast<long>(result.Flipped.size()), static_cast<long>(result.DesiredSize.size()),
      static_cast<long>(report.SizeDescription.size()), static_cast<long>(report.Summary.size()),
      report.SweepRanks };
    controller->Send(header, 7, rank, ResultHeader);
    if (!error.empty())
    {
      SendString(controller, error, rank, ResultError);
      continue;
    }
    SendString(controller, report.SizeDescription, rank, ResultDescription);
    SendVector(controller, result.Moved, rank, ResultMoved);
    SendVector(controller, result.Points, rank, ResultPoints);
    SendVector(controller, result.DesiredSize, rank, ResultDesiredSize);
    SendVector(controller, result.CellValues, rank, ResultCellValues);
    SendVector(controller, result.Flipped, rank, ResultFlipped);
    SendVector(controller, report.Summary, rank, ResultSummary);
    results[rank] = PieceResult(); // sent: free it
  }
}

std::string ReceiveResult(
  vtkMultiProcessController* controller, PieceResult& result, RunReport& report)
{
  long header[7];
  controller->Receive(header, 7, 0, ResultHeader);
  if (header[0] > 0)
  {
    return ReceiveString(controller, header[0], 0, ResultError);
  }
  report.SweepRanks = static_cast<int>(header[6]);
  report.SizeDescription = ReceiveString(controller, header[4], 0, ResultDescription);
  ReceiveVector(controller, result.Moved, header[1], 0, ResultMoved);
  ReceiveVector(controller, result.Points, 3 * header[1], 0, ResultPoints);
  ReceiveVector(controller, result.DesiredSize, header[3], 0, ResultDesiredSize);
  ReceiveVector(controller, result.CellValues, 3 * header[2], 0, ResultCellValues);
  ReceiveVector(controller, result.Flipped, header[2], 0, ResultFlipped);
  ReceiveVector(controller, report.Summary, header[5], 0, ResultSummary);
  return {};
}
} // namespace ElasticQuadPiece
