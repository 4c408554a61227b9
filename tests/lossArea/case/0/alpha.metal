/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: test case of tests/tests/loss_area.rs
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      alpha.metal;
}

// Gas; the drop is set by setAlphaField (a sphere) or setFields (a block of cells)
dimensions      [0 0 0 0 0 0 0];
internalField   uniform 0;
boundaryField { walls { type zeroGradient; } }
