// One rigid overwrite (eq. 16) and flux re-projection (pcorr), see
// correctRigid.H
{
    // The overwrite changes U in the covered cells only: the face fluxes
    // take the interpolated change, the flow step's (Rhie-Chow) fluxes stay
    // elsewhere
    const volVectorField Uflow("Uflow", U);

    coupling.correctVelocity(U, rho);

    phi += fvc::flux(U - Uflow);

    volScalarField pcorr
    (
        IOobject
        (
            "pcorr",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(p_rgh.dimensions(), Zero),
        pcorrTypes
    );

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
            U -= fvc::reconstruct(dPhi);
            U.correctBoundaryConditions();
        }
    }

    Info<< "Rigid correction: ";
    #include "continuityErrs.H"
}
