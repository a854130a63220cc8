// Step 5: rigid-body velocity in the covered cells (eq. 16), then
// re-projection of the face fluxes and of U so that continuity holds again:
//
//     U    = sum_b phi_b u_b + (1 - alpha.solid) U      (coupling, kept as
//                                                        the rigid field)
//     phi  = flux(U)
//     lapl(dt/rho_f, pcorr) = div(phi)
//     phi -= (dt/rho_f) snGrad(pcorr) |Sf|,   U -= reconstruct(same)
//
// The correction is the pressure impulse that makes the overwritten field
// solenoidal. Its effect on the solid is not lost: the next step's
// hydrodynamic force uses Du/Dt = (U after the flow - rigid field)/dt,
// which contains it (without it the body would not pay for pushing the
// fluid it moves into, and the drag would depend on the number of steps).
// Done before the time index advances, so that U.oldTime() and
// phi.oldTime() of the next step are the corrected fields and the ddt flux
// correction sees a flux consistent with U.
{
    coupling.correctVelocity(U);

    phi = fvc::flux(U);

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
