// The Gleeble C45 specimen of mesh.ini (10 mm x 125 mm, grips over [0, 40] and [85, 125] mm)
// as a Gmsh geometry whose mesh is refined where the hybrid stage's particles go: the molten
// and mushy core of the default heating (r < 5 mm, about 12 mm along the axis round z = 62.5
// mm) plus a margin. Debian's gmsh 4.8 meshes it, solidus-mesh --shape gmsh imports it:
//   gmsh -3 -format msh41 cases/gleeble-c45/refined.geo -o mesh.msh
//   make -f pipelines/gleeble-c45.mk refined      (the whole scene on this mesh)
// Sizes (m) can be set on gmsh's command line, e.g. -setnumber h_fine 0.0005.
SetFactory("OpenCASCADE");

DefineConstant[
  R = 0.005,           // radius
  L = 0.125,           // length
  grip_low_end = 0.040,    // the low grip covers [0, grip_low_end]
  grip_high_start = 0.085, // the high grip covers [grip_high_start, L]
  h_coarse = 0.00125,  // element size away from the core: mesh.ini's (R/4)
  h_fine = 0.000625,   // in the core (R/8)
  z_fine_low = 0.0525, // the refined core: z in [z_fine_low, z_fine_high], the whole section
  z_fine_high = 0.0725,
  h_ramp = 0.005       // over which the size grows from h_fine to h_coarse beyond the core
];

// Three pieces along the axis, so that the grips' lateral surfaces are surfaces of their own.
Cylinder(1) = {0, 0, 0, 0, 0, grip_low_end, R};
Cylinder(2) = {0, 0, grip_low_end, 0, 0, grip_high_start - grip_low_end, R};
Cylinder(3) = {0, 0, grip_high_start, 0, 0, L - grip_high_start, R};
BooleanFragments{ Volume{1, 2, 3}; Delete; }{}

// The tags solidus-mesh's cylinder gives (docs/heating.md): each boundary face one of them.
eps = 1e-5;  // OpenCASCADE pads bounding boxes by its tolerance
grip_low[] = {};
grip_high[] = {};
lateral[] = {};
end_low[] = {};
end_high[] = {};
all_surfaces[] = Surface{:};
For k In {0 : #all_surfaces[] - 1}
  s = all_surfaces[k];
  box[] = BoundingBox Surface{s};  // xmin, ymin, zmin, xmax, ymax, zmax
  If (box[5] - box[2] < eps)  // a disk: an end, or an interface between two pieces (inside)
    If (box[5] < eps)
      end_low[] += s;
    ElseIf (box[2] > L - eps)
      end_high[] += s;
    EndIf
  ElseIf (box[5] < grip_low_end + eps)
    grip_low[] += s;
  ElseIf (box[2] > grip_high_start - eps)
    grip_high[] += s;
  Else
    lateral[] += s;
  EndIf
EndFor
Physical Surface("lateral") = lateral[];
Physical Surface("grip_low") = grip_low[];
Physical Surface("grip_high") = grip_high[];
Physical Surface("end_low") = end_low[];
Physical Surface("end_high") = end_high[];
Physical Volume("specimen") = Volume{:};

// The size: h_fine in the core, growing linearly to h_coarse over h_ramp beyond it.
Field[1] = Box;
Field[1].VIn = h_fine;
Field[1].VOut = h_coarse;
Field[1].XMin = -R; Field[1].XMax = R;
Field[1].YMin = -R; Field[1].YMax = R;
Field[1].ZMin = z_fine_low; Field[1].ZMax = z_fine_high;
Field[1].Thickness = h_ramp;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.ElementOrder = 1;
// HXT (Delaunay, then optimised): smallest dihedral angle 14 deg where the default left 1.6 deg slivers;
// one thread, so that the same file gives the same mesh.
Mesh.Algorithm3D = 10;
General.NumThreads = 1;
Mesh.MaxNumThreads3D = 1;
Mesh.Optimize = 1;
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
