// A channel as a solver would mesh it for the gmsh tests: physical groups on the walls, the
// inlet, the outlet and the fluid, so a written-back .msh must keep them. The geometry and
// the mesh options are Data/holdout_channel.geo's (a bump on the bottom wall, a size field
// refined towards it, Blossom recombination and subdivision into quads).
SetFactory("Built-in");

Point(1) = {0, 0, 0};
Point(2) = {1.5, 0, 0};
For i In {1:9}
  xb = 1.5 + i/10;
  Point(2 + i) = {xb, 0.2*(1 - Cos(2*Pi*(xb - 1.5)))/2, 0};
EndFor
Point(12) = {2.5, 0, 0};
Point(13) = {5, 0, 0};
Point(14) = {5, 1, 0};
Point(15) = {0, 1, 0};

Line(1) = {1, 2};
Spline(2) = {2:12};
Line(3) = {12, 13};
Line(4) = {13, 14};
Line(5) = {14, 15};
Line(6) = {15, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Physical Curve("wall", 10) = {1, 2, 3, 5};
Physical Curve("outlet", 11) = {4};
Physical Curve("inlet", 12) = {6};
Physical Surface("fluid", 20) = {1};

Field[1] = MathEval;
Field[1].F = "0.09 - 0.06*exp(-y/0.25)";
Background Field = 1;

Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeFactor = 2;
Mesh.Algorithm = 8;
Mesh.CrossFieldClosestPoint = 0;
Mesh.RecombinationAlgorithm = 1;
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;
Mesh.Smoothing = 0;
Mesh.RandomSeed = 1;
General.NumThreads = 1;
