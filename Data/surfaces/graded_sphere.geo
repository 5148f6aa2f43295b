// A unit sphere meshed with quads whose size grows from 0.06 at the south pole to 0.2 at the
// north pole: a closed surface (no boundary, no feature) with a graded size.
//   gmsh graded_sphere.geo -2 -format msh41 -o graded_sphere.msh
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Field[1] = MathEval;
Field[1].F = "0.06 + 0.07 * (z + 1)";
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
Mesh.Smoothing = 1;
Mesh.RandomSeed = 1;
General.NumThreads = 1;
