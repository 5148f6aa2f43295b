// The side of a cylinder of radius 0.5 and length 2 (the caps left out): an open pipe with
// two boundary circles, its quads graded from 0.04 at z = 0 to 0.12 at z = 2.
//   gmsh open_pipe.geo -2 -format msh41 -o open_pipe.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 2, 0.5};
Physical Surface("pipe", 1) = {1};
Field[1] = MathEval;
Field[1].F = "0.04 + 0.04 * z";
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
