/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: validation marangoni-layer (flow, issue 4). The validation writes the
  initial alpha.metal (and T) cell by cell into 0/ from 0.orig/.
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
boundaryField { walls { type zeroGradient; } frontAndBack { type empty; } }
