// walkthrough_bracket.geo -- the mesh of docs/gmsh.md, as a gmsh user would write it.
// A bracket plate [0,3]x[0,1.6] with a bolt hole of radius 0.3 at (2.1, 0.8): the left edge
// is clamped, the hole carries the load. The size field is the usual gmsh one for a hole, a
// Distance field to the hole's curves fed into a Threshold field: 0.025 on the hole, growing
// linearly to 0.09 at 0.9 from it (ratio 3.6). Blossom recombination and subdivision give
// an all-quad mesh; physical groups name the boundaries and the surface for the solver.
// scripts/figures/gmsh-walkthrough.sh meshes it, smooths it with quadsmooth and reads it back.
SetFactory("Built-in");

r = 0.3;          // hole radius
xc = 2.1;         // hole centre
yc = 0.8;

Point(1) = {0, 0, 0};
Point(2) = {3, 0, 0};
Point(3) = {3, 1.6, 0};
Point(4) = {0, 1.6, 0};
Point(5) = {xc, yc, 0};
Point(6) = {xc + r, yc, 0};
Point(7) = {xc, yc + r, 0};
Point(8) = {xc - r, yc, 0};
Point(9) = {xc, yc - r, 0};

Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};

Physical Curve("clamp", 1) = {4};
Physical Curve("hole", 2) = {5, 6, 7, 8};
Physical Curve("free", 3) = {1, 2, 3};
Physical Surface("bracket", 10) = {1};

// Size: graded towards the hole.
Field[1] = Distance;
Field[1].CurvesList = {5, 6, 7, 8};
Field[1].NumPointsPerCurve = 200;  // later gmsh versions: Sampling
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.025;
Field[2].SizeMax = 0.09;
Field[2].DistMin = 0;
Field[2].DistMax = 0.9;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

// Quads: triangulate at twice the size, recombine with Blossom, split every quad into 4 and
// every leftover triangle into 3 (so the final sides are about the field's size).
Mesh.MeshSizeFactor = 2;
Mesh.Algorithm = 8;                // Frontal-Delaunay for quads
Mesh.CrossFieldClosestPoint = 0;   // Debian's gmsh 4.8.4 segfaults with Algorithm 8 otherwise
Mesh.RecombinationAlgorithm = 1;   // Blossom
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;     // all quadrangles
Mesh.RandomSeed = 1;               // the same mesh on every run (with -nt 1)
General.NumThreads = 1;
