// A quad-dominant mesh (issue 17): gmsh's "simple" recombination leaves some triangles among
// the quads. A plate with a hole, graded towards the hole, with physical groups.
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 2, 1};
Disk(2) = {0.7, 0.5, 0, 0.2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Field[1] = Distance;
Field[1].CurvesList = {5};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.015;
Field[2].SizeMax = 0.06;
Field[2].DistMin = 0.02;
Field[2].DistMax = 0.8;
Background Field = 2;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 0;
Mesh.SubdivisionAlgorithm = 0;
Physical Surface("plate") = {1};
Physical Curve("walls") = {1, 2, 3, 4};
Physical Curve("hole") = {5};
