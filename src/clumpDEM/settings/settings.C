/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    settings::validate: the range of every entry (settings.H).
\*---------------------------------------------------------------------------*/

#include "settings.H"
#include "contactModel.H"

void clumpDEM::settings::validate() const
{
    auto bad = [](const std::string& entry, double v, const std::string& rule)
    {
        throw inputError
        (
            "settings: entry " + entry + " = " + std::to_string(v)
          + " must be " + rule
        );
    };
    if (nDim != 2 && nDim != 3) bad("nDim", nDim, "2 or 3");
    if (!(depth > 0)) bad("depth", depth, "> 0");
    if (!(referenceVelocity > 0))
    {
        bad("referenceVelocity", referenceVelocity, "> 0");
    }
    if (!(youngsModulusScale > 0 && youngsModulusScale <= 1))
    {
        bad("youngsModulusScale", youngsModulusScale, "in (0, 1]");
    }
    if (!(stepFraction > 0 && stepFraction <= 0.5))
    {
        bad("stepFraction", stepFraction, "in (0, 0.5]");
    }
    if (!(fixedStep >= 0)) bad("fixedStep", fixedStep, ">= 0");
    if (!(overlapTolerance >= 0 && overlapTolerance < 1))
    {
        bad("overlapTolerance", overlapTolerance, "in [0, 1)");
    }
    if (!(neighbourSkin > 0 && neighbourSkin <= 2))
    {
        bad("neighbourSkin", neighbourSkin, "in (0, 2]");
    }
    if (!(contactMargin >= 0)) bad("contactMargin", contactMargin, ">= 0");
    if (!(sleepVelocity >= 0)) bad("sleepVelocity", sleepVelocity, ">= 0");
    if (sleepSteps < 1) bad("sleepSteps", sleepSteps, ">= 1");
    if (!(wakeForce > 0 && wakeForce < 1)) bad("wakeForce", wakeForce, "in (0, 1)");
    if (nDim == 2 && gravity.z() != 0)
    {
        bad("gravity (z component)", gravity.z(), "0 in 2D");
    }
    if (contactModel::table().count(contactModel) == 0)
    {
        std::string valid;
        for (const std::string& n : contactModel::names()) valid += " " + n;
        throw inputError
        (
            "settings: entry contactModel: unknown law " + contactModel
          + "; valid:" + valid
        );
    }
}
