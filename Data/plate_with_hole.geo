// plate_with_hole.geo -- sample mesh for the elastic quad smoother.
// Domain: square plate [-1,1]x[-1,1] with a circular hole of radius R = 0.3
// centred at the origin.  Size field: fine at the hole, coarse outside,
//   h = 0.02 + (0.08 - 0.02)*clamp((r - R)/0.7, 0, 1),  r = sqrt(x^2+y^2),
// i.e. h = 0.02 on the hole, growing linearly to 0.08 at r = 1 (the middle
// of the outer edges) and constant 0.08 beyond (plate corners); ratio 4.
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size"
// point array.  Regenerate with Data/make_sample_meshes.sh.
SetFactory("Built-in");

Point(1) = {-1, -1, 0};
Point(2) = { 1, -1, 0};
Point(3) = { 1,  1, 0};
Point(4) = {-1,  1, 0};
Point(5) = { 0,  0, 0};     // hole centre
Point(6) = { 0.3, 0, 0};
Point(7) = { 0, 0.3, 0};
Point(8) = {-0.3, 0, 0};
Point(9) = { 0, -0.3, 0};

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
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.02 + 0.06*min(max((sqrt(x*x + y*y) - 0.3)/0.7, 0), 1)";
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
