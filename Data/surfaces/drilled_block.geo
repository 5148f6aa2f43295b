// A block 2 x 1 x 0.5 with a hole of radius 0.25 drilled through it: a closed surface with
// sharp edges (the block's twelve, the two rims of the hole) that meet at corners, and a
// size graded from 0.04 near the hole to 0.12 at the far end.
//   gmsh drilled_block.geo -2 -format msh41 -o drilled_block.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 0.5};
Cylinder(2) = {0.6, 0.5, -0.1, 0, 0, 0.7, 0.25};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Field[1] = MathEval;
Field[1].F = "0.04 + 0.05 * Sqrt((x - 0.6)^2 + (y - 0.5)^2)";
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
