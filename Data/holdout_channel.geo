// holdout_channel.geo -- held-out test mesh for the elastic quad smoother.
// Domain: channel [0,5]x[0,1] with a smooth bump on the bottom wall,
//   y = 0.2*(1 - cos(2*pi*(x - 1.5)))/2  for 1.5 <= x <= 2.5
// (a spline through 11 points of that curve).  Size field: boundary-layer-like
// exponential refinement toward the bottom wall y = 0,
//   h = 0.09 - 0.06*exp(-y/0.25),
// i.e. h = 0.03 at y = 0, about 0.089 at the top wall (ratio ~3).
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size"
// point array.  Regenerate with Data/make_sample_meshes.sh.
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
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.09 - 0.06*exp(-y/0.25)";
Background Field = 1;

// ---- Mesh options (identical in every sample .geo; see README.md) ----------
// Size comes only from the background MathEval field above.
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
// Triangulate at twice the target size, recombine with Blossom, then split
// every quad into 4 and every leftover triangle into 3 quads (all-quad mesh
// whose edge length ~ the field value).  Blossom alone leaves some triangles.
Mesh.MeshSizeFactor = 2;
Mesh.Algorithm = 8;                // Frontal-Delaunay for quads
Mesh.CrossFieldClosestPoint = 0;   // Debian gmsh 4.8.4 segfaults with Algorithm 8 otherwise
Mesh.RecombinationAlgorithm = 1;   // Blossom
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;     // all quadrangles
Mesh.Smoothing = 0;                // raw, unsmoothed mesh: the smoother's job
Mesh.RandomSeed = 1;
General.NumThreads = 1;            // deterministic (also run with -nt 1)
