// Newton-Krylov step (createNewtonKrylov.H), from the state the next
// iteration would start from
if (nkKrylov > 0)
{
    if (stageKept)
    {
        nkStageIterations = 0;
    }
    else if
    (
        ++nkStageIterations > nkAfter
     && (nkStageIterations - nkAfter) % nkEvery == 0
    )
    {
        const label nkN = mesh.nCells();
        // the face fluxes of both phases are state too (the momentum
        // interpolation makes them more than the interpolated velocities):
        // internal faces, then the faces of the non-constraint patches
        labelList nkPatches;
        label nkNf = mesh.nInternalFaces();
        forAll(mesh.boundary(), patchi)
        {
            if (!polyPatch::constraintType(mesh.boundary()[patchi].type()))
            {
                nkPatches.append(patchi);
                nkNf += mesh.boundary()[patchi].size();
            }
        }
        const label nkNv = 6*nkN + 2*nkNf;

        // Scaled state: each value in units of its tolerance, weighted by
        // the cell's share of the volume (Anderson's weights)
        const scalarField& nkW = andersonCellWeight;
        const scalar wU = 1/(tolU*Uref);
        const scalar wp = 1/(tolp*max(gMax(mag(p)().primitiveField()), VSMALL));
        const scalar wAlpha = 1/tolAlpha;

        // eta and K as the plain iteration left them, for a step not taken
        const volScalarField eta1("etaNK", eta);
        const volScalarField K1("KNK", K);

        // Every entry of the state vector in its order, with its scale:
        // per cell Us x y, Uf x y, p_rgh, r_s, then the fluxes per face
        auto forEachEntry = [&](const std::function<void(scalar&, scalar)>& fn)
        {
            forAll(nkW, i)
            {
                fn(Us[i].x(), nkW[i]*wU);
                fn(Us[i].y(), nkW[i]*wU);
                fn(Uf[i].x(), nkW[i]*wU);
                fn(Uf[i].y(), nkW[i]*wU);
                fn(p_rgh[i], nkW[i]*wp);
                fn(alphaS[i], nkW[i]*wAlpha);
            }
            const labelUList& own = mesh.owner();
            for (label facei = 0; facei < mesh.nInternalFaces(); ++facei)
            {
                const scalar c = nkW[own[facei]]*wU/mesh.magSf()[facei];
                fn(phiS[facei], c);
                fn(phiF[facei], c);
            }
            for (const label patchi : nkPatches)
            {
                const labelUList& fc = mesh.boundary()[patchi].faceCells();
                const scalarField& mag = mesh.magSf().boundaryField()[patchi];
                forAll(fc, facei)
                {
                    const scalar c = nkW[fc[facei]]*wU/mag[facei];
                    fn(phiS.boundaryFieldRef()[patchi][facei], c);
                    fn(phiF.boundaryFieldRef()[patchi][facei], c);
                }
            }
        };
        // Entry c (0-5: Us x y, Uf x y, p_rgh, r_s) of cell i of a state-sized
        // vector, in physical units (w: the component's scale above)
        auto cellValue =
            [&](const scalarField& v, label i, direction c, scalar w)
        {
            return v[6*i + c]/(nkW[i]*w);
        };
        auto pack = [&](scalarField& x)
        {
            x.setSize(nkNv);
            label j = 0;
            forEachEntry([&](scalar& v, scalar c) { x[j++] = c*v; });
        };
        auto unpack = [&](const scalarField& x)
        {
            label j = 0;
            forEachEntry([&](scalar& v, scalar c) { v = x[j++]/c; });
            Us.correctBoundaryConditions();
            Uf.correctBoundaryConditions();
            p_rgh.correctBoundaryConditions();
            p = p_rgh + rhoF*gh;
            #include "boundAlpha.H"
            // eta and K of this state
            K = drag->K(alphaS, Uf, Us);
            #include "solidViscosity.H"
        };

        // While the step differences the map: the inner solves take
        // innerSolverDict's differencing controls (createNewtonKrylov.H) and
        // their output is quiet
        auto setDifferencing = [&](bool on)
        {
            nkEvaluating = on;
            SolverPerformance<scalar>::debug = on ? 0 : 1;
            SolverPerformance<vector>::debug = on ? 0 : 1;
        };

        // G(x) with eta and K from x
        auto evaluate = [&](const scalarField& x, scalarField& nkOut)
        {
            unpack(x);
            ++nkMapEvaluations;
            p_rgh.storePrevIter();
            {
                #include "outerMap.H"
            }
            pack(nkOut);
        };

        setDifferencing(true);

        scalarField x1;
        pack(x1);
        scalarField g1;
        evaluate(x1, g1);
        const scalarField f1(g1 - x1);
        const scalar beta = Foam::sqrt(scalar(gSumSqr(f1)));
        // its share by component (Us x y, Uf x y, p_rgh, r_s, fluxes)
        FixedList<scalar, 7> fParts(Zero);
        forAll(nkW, i)
        {
            for (direction c = 0; c < 6; ++c)
            {
                fParts[c] += sqr(f1[6*i + c]);
            }
        }
        for (label j = 6*nkN; j < nkNv; ++j)
        {
            fParts[6] += sqr(f1[j]);
        }
        for (direction c = 0; c < 7; ++c)
        {
            reduce(fParts[c], sumOp<scalar>());
            fParts[c] = Foam::sqrt(fParts[c]);
        }

        // Arnoldi (modified Gram-Schmidt) on J - I
        const label m = nkKrylov;
        List<scalarField> V(m + 1);
        V[0] = f1/max(beta, VSMALL);
        scalarRectangularMatrix H(m + 1, m, Zero);
        label k = 0;
        scalarField gp;
        for (; k < m; ++k)
        {
            evaluate(x1 + nkEpsilon*V[k], gp);
            scalarField v((gp - g1)/nkEpsilon - V[k]);
            for (label i = 0; i <= k; ++i)
            {
                H(i, k) = gSumProd(v, V[i]);
                v -= H(i, k)*V[i];
            }
            H(k + 1, k) = Foam::sqrt(scalar(gSumSqr(v)));
            if (H(k + 1, k) < 1e-12*beta)
            {
                ++k;
                break;
            }
            V[k + 1] = v/H(k + 1, k);
        }

        // The Arnoldi matrix, for its Ritz values (eigenvalues of J - I on
        // the Krylov space) outside the solver: one file per step
        if (nkDump && Pstream::master())
        {
            OFstream os
            (
                runTime.path()/("newtonKrylov_H_" + runTime.timeName() + ".txt")
            );
            os.precision(12);
            for (label i = 0; i <= k; ++i)
            {
                for (label j = 0; j < k; ++j)
                {
                    os << H(i, j) << (j + 1 < k ? " " : "");
                }
                os << nl;
            }
        }
        // dumpBasis yes (serial): the Krylov basis in physical units per
        // cell (centre x y, then per vector r_s, Us x, Us y, p_rgh), for
        // the Ritz vectors, where a mode of the iteration lives
        // (benchmarks/vessel_case3_ritz.py)
        if (nkDump && nkDumpBasis && !Pstream::parRun())
        {
            OFstream os
            (
                runTime.path()/("newtonKrylov_V_" + runTime.timeName() + ".txt")
            );
            os.precision(7);
            os << nkN << " " << k << nl;
            forAll(nkW, i)
            {
                os << mesh.C()[i].x() << " " << mesh.C()[i].y();
                for (label j = 0; j < k; ++j)
                {
                    os  << " " << cellValue(V[j], i, 5, wAlpha)
                        << " " << cellValue(V[j], i, 0, wU)
                        << " " << cellValue(V[j], i, 1, wU)
                        << " " << cellValue(V[j], i, 4, wp);
                }
                os << nl;
            }
        }

        // least |beta e1 + H y| over y: QR of the Hessenberg matrix by
        // Givens rotations, then back substitution; the last rotated
        // right-hand side is the residual of the linear model
        scalarRectangularMatrix R(H);
        scalarField g(k + 1, Zero);
        g[0] = -beta;
        for (label i = 0; i < k; ++i)
        {
            const scalar a = R(i, i);
            const scalar b = R(i + 1, i);
            const scalar h = Foam::sqrt(sqr(a) + sqr(b));
            if (h < VSMALL)
            {
                continue;
            }
            const scalar c = a/h;
            const scalar s = b/h;
            for (label j = i; j < k; ++j)
            {
                const scalar t = c*R(i, j) + s*R(i + 1, j);
                R(i + 1, j) = -s*R(i, j) + c*R(i + 1, j);
                R(i, j) = t;
            }
            const scalar t = c*g[i] + s*g[i + 1];
            g[i + 1] = -s*g[i] + c*g[i + 1];
            g[i] = t;
        }
        scalar rMax = 0;
        for (label i = 0; i < k; ++i) rMax = max(rMax, mag(R(i, i)));
        scalarField y(k, Zero);
        for (label i = k - 1; i >= 0; --i)
        {
            scalar t = g[i];
            for (label j = i + 1; j < k; ++j) t -= R(i, j)*y[j];
            // a (numerically) singular direction takes no step
            y[i] = mag(R(i, i)) > 1e-13*rMax ? t/R(i, i) : 0;
        }
        const scalar res2 = sqr(g[k]);

        scalarField dx(nkNv, Zero);
        for (label j = 0; j < k; ++j)
        {
            dx += y[j]*V[j];
        }
        // trust region on r_s
        scalar maxDAlpha = 0;
        forAll(nkW, i)
        {
            maxDAlpha = max(maxDAlpha, mag(cellValue(dx, i, 5, wAlpha)));
        }
        reduce(maxDAlpha, maxOp<scalar>());
        // Backtracking on |F|: from the step (scaled so that no r_s moves by
        // more than maxStepAlpha) halve it until |G(x) - x| falls below
        // |F| of the start; if none of nkBacktrack tries does, no step is
        // taken and the plain iteration goes on
        // (backtrack 0, the default: the whole step if no r_s moves by more
        // than maxStepAlpha, else none. |G(x) - x| is a poor measure of the
        // step here: the map with eta from its input has an eigenvalue near
        // -1.16 on case 3, and on 36x82 backtracking refused the steps that
        // the plain rule took to convergence; README, case 3)
        scalar scale =
            maxDAlpha > nkMaxStepAlpha ? nkMaxStepAlpha/maxDAlpha : 1;
        scalar normTried = beta;
        label tries = 0;
        bool accepted = nkBacktrack == 0 && maxDAlpha <= nkMaxStepAlpha;
        for (; !accepted && tries < nkBacktrack; ++tries)
        {
            const scalarField xt(x1 + scale*dx);
            evaluate(xt, gp);
            normTried = Foam::sqrt(scalar(gSumSqr(gp - xt)));
            if (normTried < (1 - 1e-4*scale)*beta)
            {
                accepted = true;
                break;
            }
            scale *= 0.5;
        }
        const bool rejected = !accepted;

        setDifferencing(false);
        if (rejected)
        {
            unpack(x1);
            eta == eta1;
            K == K1;
            scale = 0;
        }
        else
        {
            unpack(x1 + scale*dx);
        }

        Info<< "Newton-Krylov: |F| " << beta << " (Us " << fParts[0] << " "
            << fParts[1] << ", Uf " << fParts[2] << " " << fParts[3]
            << ", p_rgh " << fParts[4] << ", r_s " << fParts[5] << ", phi "
            << fParts[6] << "), " << k
            << " Krylov vectors, linear residual "
            << Foam::sqrt(res2)/max(beta, VSMALL) << ", step scaled by "
            << scale << " (max r_s step " << scale*maxDAlpha << " of "
            << maxDAlpha << " asked), "
            << nkMapEvaluations << " outer iterations in the steps so far";
        if (nkBacktrack > 0)
        {
            Info<< ", |F| there " << normTried << " after " << tries + 1
                << " tries";
        }
        Info<< endl;
    }
}
