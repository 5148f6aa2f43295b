// notched_disc.geo -- held-out mesh for issue 18 (made after the shape candidates were chosen;
// nothing was tuned on it). Domain: the unit disc minus a rectangular notch [0.4,1.1]x[-0.1,0.1]
// cut in from the right. Size field: a linear gradient across the disc, fine on the left,
//   h = 0.014 + 0.028*(x + 1),
// 0.014 at x = -1, 0.07 at x = 1 (ratio 5), so the notch sits in the coarse part.
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size" point array.
// Regenerate with Data/make_sample_meshes.sh heldout.
SetFactory("Built-in");

Point(1) = {0, 0, 0};                       // centre
Point(2) = {Sqrt(1 - 0.01), 0.1, 0};        // where the notch meets the circle, above
Point(3) = {0.4, 0.1, 0};
Point(4) = {0.4, -0.1, 0};
Point(5) = {Sqrt(1 - 0.01), -0.1, 0};       // below
Point(6) = {0, 1, 0};
Point(7) = {-1, 0, 0};
Point(8) = {0, -1, 0};
Line(1) = {2, 3};
Line(2) = {3, 4};
Line(3) = {4, 5};
Circle(4) = {5, 1, 8};
Circle(5) = {8, 1, 7};
Circle(6) = {7, 1, 6};
Circle(7) = {6, 1, 2};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7};
Plane Surface(1) = {1};
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.014 + 0.028*(x + 1)";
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
