#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer, part of ASan on Linux)
# build of the core, the filter and quadsmooth, then their tests: the core, filter and tool
# suites of ctest, everything but the Python/ParaView ones (pvpython and paraview cannot load
# an instrumented library). The tests' own harness is not instrumented (Testing/CMakeLists.txt
# says why). Built with clang into its own folder, $SANITIZE_BUILD_DIR
# (default build-sanitize), together with the libFuzzer targets that scripts/checks/fuzz.sh runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
build_dir=${SANITIZE_BUILD_DIR:-build-sanitize}
# RelWithDebInfo's optimisation without its full -g: CMakeLists.txt adds line tables.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DELASTICQUAD_SANITIZE=address,undefined -DELASTICQUAD_FUZZ=ON
cmake --build "$build_dir" -j"${JOBS:-2}" --target \
  ElasticQuadCoreTests ElasticQuadGradedMeshTests ElasticQuadFilterTests QuadsmoothUnitTests \
  ElasticQuadGmshTests \
  quadsmooth QuadsmoothMakeFixtures QuadsmoothCheckMesh QuadsmoothInterruptAtCall ElasticQuadFuzzCore \
  ElasticQuadFuzzFilter

source scripts/checks/sanitizer-options.sh
# Instrumented code runs many times slower (over 20x for the numeric loops), so this run
# leaves out what only repeats, at length, code paths that the tests kept here already run:
# - the Python/ParaView tests (pvpython and paraview cannot load an instrumented library);
# - the brute-force reference scans of IdealDiagonal (20,000 long-double evaluations per
#   sample of test code; ComputeIdealDiagonal itself runs in every vertex solve below);
# - the filter tests that smooth 1,500-2,200-point meshes to convergence (hundreds of sweeps
#   of the same RequestData path that the small-mesh filter tests run end to end).
# - SweepReference.*: bit-level fingerprints of 25 sweeps recorded with the g++ Release build
#   (they guard the speed-ups against any change of result); clang's code rounds differently
#   in the last bits and 25 guarded sweeps amplify that, so they only hold for g++.
# - SharedSweeps.SharedObjectiveBlocksGiveTheSerialBits: a 14,641-vertex grid smoothed once
#   serially and on 2, 3 and 4 linked ranks; the small meshes of the other SharedSweeps tests
#   run the same exchange, reduction and gather code under the sanitizers.
# - OscillationDamping.EndsTheLimitCycleAtATrueEquilibrium, QualityStop.BeatsTheEquilibrium...,
#   the Baseline.SmoothsASampleMesh... and the PlateauStop/EqualQuality.DefaultRunIsClose...
#   instances: each runs a method to convergence (or 500 sweeps) on a sample mesh, together
#   over 500 s instrumented; the small-mesh OscillationDamping, StoppingRule (the quality and
#   plateau rules) and BaselineSweeps tests run the same code instrumented; so does
#   gmsh.GmshSurfaces.SampleSurfaces... (three 5,000-7,000-point sample surfaces to
#   convergence; the SurfaceSweeps and SurfacePieces tests run the surface path).
# - quadsmooth.out_of_memory_is_not_a_rejected_mesh: it scans prlimit --as address-space
#   limits, and ASan cannot start under any of them (it reserves terabytes of shadow address
#   space: "ReserveShadowMemoryRange failed ... Perhaps you're using ulimit -v").
# The property test runs 4 seeds of each kind here (100 valid, 50 tangled and 100
# quad-dominant in scripts/test.sh, 10,000 of each in scripts/checks/nightly.sh).
export ELASTICQUAD_PROPERTY_MESHES=${ELASTICQUAD_PROPERTY_MESHES:-4}
slow='^Python[.]|^IdealDiagonal[.]MatchesBruteForceScan'
slow+='|DefaultSettingsImproveAndKeepTheMeshValid|RelaxedJacobiSettlesOnAGradedUnstructuredMesh'
slow+='|ParallelSweepsAreIndependentOfThreadCount|GaussSeidelImprovesAndKeepsTheMeshValid'
slow+='|FullStepJacobiStillNeverInverts|ProgressNeverGoesBackAndReachesOne'
slow+='|^SweepReference[.]|SharedObjectiveBlocksGiveTheSerialBits'
slow+='|EndsTheLimitCycleAtATrueEquilibrium|BeatsTheEquilibriumOnAStronglyGradedMesh'
slow+='|SmoothsASampleMeshWithTheSharedGuarantees|DefaultRunIsCloseToFiveHundredSweeps'
slow+='|out_of_memory_is_not_a_rejected_mesh|SampleSurfacesAreSmoothedOnTheirSurfaceWithTheirCurvesKept'
cd "$build_dir"
ctest -E "$slow" --output-on-failure -j"${CTEST_PARALLEL_LEVEL:-2}"
