// Geometric advection of alpha1 (isoAdvector) and the mass flux it implies
{
    advector.advect();

    if (!isoAdvectorClips)
    {
        // Bound alpha1 where it strays more than alphaTol from [0, 1],
        // counted (never silently)
        scalarField& a = alpha1.primitiveFieldRef();
        label n = 0;
        forAll(a, i)
        {
            if (a[i] < -flowAlphaTol || a[i] > 1 + flowAlphaTol)
            {
                a[i] = min(max(a[i], 0.0), 1.0);
                ++n;
            }
        }
        reduce(n, sumOp<label>());
        if (n)
        {
            alpha1.correctBoundaryConditions();
            flowAlphaBounded = n;
            flowAlphaBoundedTotal += n;
            Info<< "slmFoam limit: alpha bounded to [0, 1] in " << n
                << " cells (" << flowAlphaBoundedTotal << " so far)" << endl;
        }
    }

    rhoPhi = advector.getRhoPhi(rho1, rho2);

    alpha2 = 1.0 - alpha1;

    mixture.correct();
}

Info<< "Phase-1 volume fraction = "
    << alpha1.weightedAverage(mesh.Vsc()).value()
    << "  Min(" << alpha1.name() << ") = " << min(alpha1).value()
    << "  Max(" << alpha1.name() << ") = " << max(alpha1).value()
    << endl;
