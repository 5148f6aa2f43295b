// ellipse_wake.geo -- held-out mesh for issue 18 (made after the shape candidates were chosen;
// nothing was tuned on it). Domain: channel [-1,3]x[-1,1] around an elliptic hole (semi-axes
// 0.5 and 0.15, a spline through 24 points). Size field: fine at the hole, growing with an
// anisotropic distance that stretches downstream (the wake), tanh-shaped,
//   h = 0.018 + 0.06*tanh(2*sqrt(x*x/4 + y*y)),
// about 0.03 at the hole's tip, 0.078 far away (ratio ~4).
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size" point array.
// Regenerate with Data/make_sample_meshes.sh heldout.
SetFactory("Built-in");

Point(1) = {-1, -1, 0};
Point(2) = {3, -1, 0};
Point(3) = {3, 1, 0};
Point(4) = {-1, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
For i In {0:23}
  Point(10 + i) = {0.5*Cos(2*Pi*i/24), 0.15*Sin(2*Pi*i/24), 0};
EndFor
Spline(5) = {10:33, 10};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5};
Plane Surface(1) = {1, 2};
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.018 + 0.06*tanh(2*sqrt(x*x/4 + y*y))";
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
