// Tetrahedra between a sphere of radius 0.5 (the body) and one of radius 1.5,
// for cases/meshing/imported-gmsh.yaml:
//   gmsh sphere-tets.geo -3 -format msh41 -o sphere-tets.msh
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1.5};
Sphere(2) = {0, 0, 0, 0.5};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
MeshSize{ PointsOf{ Volume{3}; } } = 0.45;
Mesh.MeshSizeFromCurvature = 10;
Physical Surface("wall") = {2};
Physical Surface("outer") = {1};
Physical Volume("fluid") = {3};
