/*--------------------------------*- C++ -*----------------------------------*\
  slm-couple: validation/wallDrop (slm-couple validate wall-contact-angle):
  a quarter Ti-6Al-4V drop (the volume of melt-wets-particle's R 12 um drop)
  on a wall with OpenFOAM's own contact angle condition, interIsoFoam, the
  cells of melt-wets-particle (2.5 um): the reference for that validation's
  angle measure (docs/contact.md)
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
boundaryField
{
    // OpenFOAM's wall contact angle (interfaceProperties::correctContactAngle);
    // the validation sets theta0
    wall { type constantAlphaContactAngle; theta0 60; limit gradient; value uniform 0; }
    "sym.*" { type symmetryPlane; }
    top { type inletOutlet; inletValue uniform 0; value uniform 0; }
}
