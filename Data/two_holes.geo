// two_holes.geo -- sample mesh for the elastic quad smoother, made after the smoother's
// defaults were fixed and run once with them (a mesh nobody tuned anything on).
// Domain: rectangle [0,3]x[0,1.5] with two circular holes of radius 0.2 centred at
// (0.9, 0.75) and (2.1, 0.6).  Size field: fine at the holes, coarse away from them,
//   h = 0.025 + 0.045*clamp(d/0.6, 0, 1),  d = distance to the nearer hole,
// i.e. ratio 2.8.  The MathEval string below is the single definition of the size
// function (Data/gmsh_to_vtp.py evaluates it for the "size" array).
SetFactory("Built-in");

Point(1) = {0, 0, 0};
Point(2) = {3, 0, 0};
Point(3) = {3, 1.5, 0};
Point(4) = {0, 1.5, 0};
Point(5) = {0.9, 0.75, 0};
Point(6) = {1.1, 0.75, 0};
Point(7) = {0.9, 0.95, 0};
Point(8) = {0.7, 0.75, 0};
Point(9) = {0.9, 0.55, 0};
Point(10) = {2.1, 0.6, 0};
Point(11) = {2.3, 0.6, 0};
Point(12) = {2.1, 0.8, 0};
Point(13) = {1.9, 0.6, 0};
Point(14) = {2.1, 0.4, 0};

Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};
Circle(9) = {11, 10, 12};
Circle(10) = {12, 10, 13};
Circle(11) = {13, 10, 14};
Circle(12) = {14, 10, 11};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Curve Loop(3) = {9, 10, 11, 12};
Plane Surface(1) = {1, 2, 3};
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.025 + 0.045*min(max(min(sqrt((x - 0.9)*(x - 0.9) + (y - 0.75)*(y - 0.75)), sqrt((x - 2.1)*(x - 2.1) + (y - 0.6)*(y - 0.6))) - 0.2, 0)/0.6, 1)";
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
