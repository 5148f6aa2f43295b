#include "PieceExchange.h"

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
  ResultSummary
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

void BroadcastSweepJob(vtkMultiProcessController* controller, const ElasticQuad::QuadMesh* mesh,
  const std::vector<ElasticQuad::Vector2>& positions, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const ElasticQuad::SmoothingSettings& settings)
{
  long header[4] = { mesh ? 1 : 0, mesh ? static_cast<long>(mesh->NumberOfPoints) : 0,
    mesh ? static_cast<long>(mesh->Quads.size()) : 0,
    mesh ? static_cast<long>(mesh->Triangles.size()) : 0 };
  controller->Broadcast(header, 4, 0);
  if (!mesh)
  {
    return;
  }
  // Every rank runs this same program: the settings record travels as its bytes.
  static_assert(std::is_trivially_copyable<ElasticQuad::SmoothingSettings>::value,
    "the settings must be plain data to travel as bytes");
  std::vector<unsigned char> record(sizeof(settings));
  std::memcpy(record.data(), &settings, sizeof(settings));
  BroadcastVector(controller, record);
  std::vector<Index> corners = FlatCells(mesh->Quads);
  BroadcastVector(controller, corners);
  corners = FlatCells(mesh->Triangles);
  BroadcastVector(controller, corners);
  std::vector<double> flat(2 * positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    flat[2 * v] = positions[v].x();
    flat[2 * v + 1] = positions[v].y();
  }
  BroadcastVector(controller, flat);
  flat = size;
  BroadcastVector(controller, flat);
  std::vector<std::uint8_t> mask = movable;
  BroadcastVector(controller, mask);
}

bool ReceiveSweepJob(vtkMultiProcessController* controller, SweepJob& job, bool& announced)
{
  long header[4];
  controller->Broadcast(header, 4, 0);
  announced = header[0] != 0;
  if (!announced)
  {
    return false;
  }
  // Everything is received before anything is checked: rank 0 goes on broadcasting until the
  // job is complete, so a rank that stopped half-way would leave it waiting.
  std::vector<unsigned char> record(sizeof(job.Settings));
  BroadcastVector(controller, record);
  std::memcpy(&job.Settings, record.data(), sizeof(job.Settings));
  std::vector<Index> quads(4 * header[2]);
  BroadcastVector(controller, quads);
  std::vector<Index> triangles(3 * header[3]);
  BroadcastVector(controller, triangles);
  std::vector<double> flat(2 * header[1]);
  BroadcastVector(controller, flat);
  job.Size.resize(header[1]);
  BroadcastVector(controller, job.Size);
  job.Movable.resize(header[1]);
  BroadcastVector(controller, job.Movable);
  job.Positions.resize(header[1]);
  for (long v = 0; v < header[1]; ++v)
  {
    job.Positions[v] = ElasticQuad::Vector2(flat[2 * v], flat[2 * v + 1]);
  }
  // The same cells in the same order give the adjacency rank 0 has: orientation only swaps
  // corners and keeps the corner numbers in step (Testing/Core/OrientationTest.cxx checks
  // the rebuilt mesh against the re-oriented one).
  ElasticQuad::QuadMeshOrError built = ElasticQuad::BuildQuadMesh(static_cast<Index>(header[1]),
    CellsFromFlat<4>(quads), CellsFromFlat<3>(triangles));
  if (!built.Error.empty())
  {
    throw std::runtime_error("the mesh rank 0 sent does not build: " + built.Error);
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
