# The smoothing core: plain C++17 and Eigen, no VTK, so GoogleTest can test it alone and a
# later distributed or GPU driver can reuse it. One folder per role ("room"); includes name
# the folder ("Mesh/QuadMesh.h"). The rooms stack, each using only those below it:
#   Base/       numbers (2D vectors, indices), the parallel-loop and rank-link interfaces the
#               caller implements, the safeguarded 2x2 Newton step
#   Mesh/       topology (CSR adjacency), the plane of the mesh, orientation, the boundary as
#               curves, the local size, merging distributed pieces, the movable mask and the
#               vertex colouring
#   Quality/    Oddy distortion, the quality measures of Table 1, the quality stopping rule
#   Elastic/    the paper's springs, ideal diagonals, the star of springs at a vertex, the
#               guard every move passes, the per-vertex semi-smooth Newton solve
#   Baselines/  the methods of Table 1 the paper compares against (they read the same star
#               and pass the same guard)
#   Untangle/   the untangling stage SmoothMesh runs first on a tangled input (regularised
#               distortion, per-vertex minimiser, coloured sweeps)
#   Solve/      the settings of a run, the per-vertex step of any method, the sweeps, the
#               damping, boundary sliding, the shape phase, the sweeps shared by the ranks
#   Pipeline/   a whole run from the pieces a caller read to each piece's results: merge,
#               orient, size, smooth, measure as stored, the quality summary's rows, progress
# Each room is its own static library that links only the room below it, so a call that
# points up does not link; Testing/Core/CheckRoomLayering.cmake (ctest
# Core.RoomLayering) also fails on an include that points up, or on a VTK header in the core.
set(ELASTICQUAD_CORE_ROOMS Base Mesh Quality Elastic Baselines Untangle Solve Pipeline
  CACHE INTERNAL "The rooms of Filters/Core, lowest first")

set(room_below "")
foreach (room IN LISTS ELASTICQUAD_CORE_ROOMS)
  file(GLOB room_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cxx")
  file(GLOB room_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.h")
  add_library(ElasticQuad${room} STATIC ${room_sources} ${room_headers})
  target_include_directories(ElasticQuad${room} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ElasticQuad${room} PUBLIC Eigen3::Eigen ${room_below})
  set_target_properties(ElasticQuad${room} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(ElasticQuad${room} PUBLIC cxx_std_17)
  set(room_below ElasticQuad${room})
endforeach ()

# The whole core, for the VTK module, the tool, the benchmarks and the tests.
add_library(ElasticQuadCore INTERFACE)
target_link_libraries(ElasticQuadCore INTERFACE ${room_below})
