// One rigid overwrite (eq. 16) and flux re-projection (pcorr), see
// correctRigid.H
{
    if (coupling.fluxIncrement())
    {
        // The flow step's flux, changed by the flux of the overwrite's
        // change (zero away from the blocks)
        const volVectorField Uflow("Uflow", U);
        coupling.correctVelocity(U, rho);
        phi += fvc::flux(U - Uflow);
    }
    else
    {
        coupling.correctVelocity(U, rho);
        phi = fvc::flux(U);
    }

    const surfaceScalarField rAUc
    (
        "rAUc",
        runTime.deltaT()/fvc::interpolate(rho)
    );

    if (pcorr.needReference())
    {
        adjustPhi(phi, U, pcorr);
    }

    while (piso.correctNonOrthogonal())
    {
        fvScalarMatrix pcorrEqn
        (
            fvm::laplacian(rAUc, pcorr) == fvc::div(phi)
        );

        pcorrEqn.setReference(pRefCell, 0);
        pcorrEqn.solve(mesh.solver("pcorr"));

        if (piso.finalNonOrthogonalIter())
        {
            const surfaceScalarField dPhi(pcorrEqn.flux());
            phi -= dPhi;
            U -= faceReconstruct(dPhi);
            U.correctBoundaryConditions();
        }
    }

    Info<< "Rigid correction: ";
    #include "continuityErrs.H"
}
