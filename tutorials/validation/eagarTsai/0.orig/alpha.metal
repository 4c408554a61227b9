/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: validation eagar-tsai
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
    symmetry { type symmetryPlane; }
    top      { type zeroGradient; }
    walls    { type zeroGradient; }
}
