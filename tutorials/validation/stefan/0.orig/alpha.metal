/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: validation stefan
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      alpha.metal;
}

dimensions      [0 0 0 0 0 0 0];
internalField   uniform 1;
boundaryField
{
    hot   { type zeroGradient; }
    cold  { type zeroGradient; }
    sides { type empty; }
}
