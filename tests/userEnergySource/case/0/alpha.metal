/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: test case of tests/userEnergySource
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
    ends  { type zeroGradient; }
    sides { type empty; }
}
