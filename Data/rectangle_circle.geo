// rectangle_circle.geo -- sample mesh for the elastic quad smoother.
// Domain: rectangle [0,2]x[-1,1] joined on its right side to the half-disk
// of radius 1 centred at (2,0) (like Blecua & Falco's test domain); symmetric
// about y = 0.  Size field: linear in x, halving from the far straight side
// (x = 0, h = 0.08) to the tip of the curved side (x = 3, h = 0.04).
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size"
// point array.  Regenerate with Data/make_sample_meshes.sh.
SetFactory("Built-in");

Point(1) = {0, -1, 0};
Point(2) = {2, -1, 0};
Point(3) = {3,  0, 0};
Point(4) = {2,  1, 0};
Point(5) = {0,  1, 0};
Point(6) = {2,  0, 0};   // centre of the half-disk

Line(1)   = {1, 2};
Circle(2) = {2, 6, 3};
Circle(3) = {3, 6, 4};
Line(4)   = {4, 5};
Line(5)   = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.08 - 0.04*x/3";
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
