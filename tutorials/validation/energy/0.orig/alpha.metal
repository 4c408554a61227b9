/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: validation energy
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      alpha.metal;
}

dimensions      [0 0 0 0 0 0 0];
internalField   uniform 0;
boundaryField { walls { type zeroGradient; } }
