// Paint the particles of this coupling step as the fluid void fraction
{
    const double t0 = couplingInterface::clock();

    painter.paint(coupling.particles());

    coupling.addCouplingTime(couplingInterface::clock() - t0);

    Info<< "Painted " << coupling.particles().size() << " particles on "
        << painter.nPaintedCells() << " cells" << nl << endl;
}
