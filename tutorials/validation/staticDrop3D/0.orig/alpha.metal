/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: validation static-drop-3d (flow, issue 4 a). One octant of a sphere of
  melt (symmetry planes x = 0, y = 0, z = 0); the validation sets the mesh and writes the
  initial alpha.metal cell by cell into 0/ from 0.orig/.
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    location    "0";
    object      alpha.metal;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField { walls { type zeroGradient; } symmetry { type symmetry; } }
