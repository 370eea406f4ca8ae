/*---------------------------------------------------------------------------*\
    compliantSpheres.H
        Umbrella header of the pure C++ core (header-only, C++11, no OpenFOAM)
        of the Jenkins & Berzi compliant-sphere rheology; the contract is
        MODEL.md, the shared conventions docs/model-notes.md.

        One concept per header:
          InputError             the error type (parameter, value, range)
          Constants              fixed numbers (0.49, 0.64, sqrt(pi))
          Effects                the five switches
          Material               the spheres and their admissible ranges
          closures/              one table per closure family: name,
                                 function(s), derivative, source
            RadialDistribution   g0, g0'
            EffectiveRestitution eps
          CriticalVolumeFraction phic(mu)
          PairCorrection         J
          CorrelationLength      A, B, F, L
          ContactDuration        tauc, E from kn
          Closures               the selected closure of each family
          Limiters               rcpGap, phicGap, nuMax, limitRigid
          SolveControls          tolerance, maxIterations
          TemperatureSolve       the local T solve
          Stresses               p, s, f, pPrime, nu in both regimes
          Regime, Result         the outputs at one state
          Model                  all of it for one material
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_compliantSpheres_H
#define compliantSpheres_compliantSpheres_H

#include "InputError.H"
#include "Constants.H"
#include "Effects.H"
#include "Material.H"
#include "CriticalVolumeFraction.H"
#include "PairCorrection.H"
#include "CorrelationLength.H"
#include "ContactDuration.H"
#include "Closures.H"
#include "Limiters.H"
#include "SolveControls.H"
#include "TemperatureSolve.H"
#include "Stresses.H"
#include "Regime.H"
#include "Result.H"
#include "Model.H"
#include "closures/Conductivity.H"

#endif
