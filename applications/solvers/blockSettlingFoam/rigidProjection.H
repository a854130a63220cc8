// One rigid overwrite (eq. 16) and flux re-projection (pcorr), see
// correctRigid.H
{
    coupling.correctVelocity(U, rho);

    // (phi += flux(U - U_flow), keeping the flow step's fluxes away from
    // the blocks, was measured: settling disk d/8 0.6545 instead of 0.6570,
    // but the leaf motion of singleBlockSettling lost its tilt reversals)
    phi = fvc::flux(U);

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
