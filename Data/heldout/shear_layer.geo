// shear_layer.geo -- held-out mesh for issue 18 (made after the shape candidates were chosen;
// nothing was tuned on it). Domain: the rectangle [0,3]x[0,1]. Size field: a refined layer
// along the slanted line y = 0.3 + 0.2 x, which crosses the grid's directions,
//   h = 0.016 + 0.064*(1 - exp(-abs(y - 0.3 - 0.2*x)/0.15)),
// 0.016 on the line, up to about 0.08 away from it (ratio 5).
// The MathEval string below is the single definition of the size function:
// Data/gmsh_to_vtp.py reads it from this file and writes it as the "size" point array.
// Regenerate with Data/make_sample_meshes.sh heldout.
SetFactory("Built-in");

Point(1) = {0, 0, 0};
Point(2) = {3, 0, 0};
Point(3) = {3, 1, 0};
Point(4) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Surface("domain", 1) = {1};

Field[1] = MathEval;
Field[1].F = "0.016 + 0.064*(1 - exp(-abs(y - 0.3 - 0.2*x)/0.15))";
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
