// l_shape.geo -- sample mesh for the elastic quad smoother.
// Domain: L-shape [-1,1]x[-1,1] minus the quadrant [0,1]x[0,1]; the
// re-entrant corner is at the origin.  Size field: fine at the re-entrant
// corner, growing linearly with the distance r to it,
//   h = 0.015 + (0.075 - 0.015)*min(r/1.2, 1),  r = sqrt(x^2+y^2),
// i.e. h = 0.015 at the corner and 0.075 for r >= 1.2 (ratio 5).
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size"
// point array.  Regenerate with Data/make_sample_meshes.sh.
SetFactory("Built-in");

Point(1) = {-1, -1, 0};
Point(2) = { 1, -1, 0};
Point(3) = { 1,  0, 0};
Point(4) = { 0,  0, 0};     // re-entrant corner
Point(5) = { 0,  1, 0};
Point(6) = {-1,  1, 0};

Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.015 + 0.06*min(sqrt(x*x + y*y)/1.2, 1)";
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
