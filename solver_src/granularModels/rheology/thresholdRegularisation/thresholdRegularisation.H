/*---------------------------------------------------------------------------*\
Description
    The threshold of the Mohr-Coulomb rheology and of the frictional wall,
    one keyword for both:
        regularisation max;     // Delta = max(rate, d0), the paper's
        regularisation smooth;  // Delta = sqrt(rate^2 + d0^2), no kink
    The smooth form keeps a slope of the stress in the rate near d0, so a
    cell's viscosity does not switch branch from one iteration to the next.
\*---------------------------------------------------------------------------*/

#ifndef thresholdRegularisation_H
#define thresholdRegularisation_H

#include "dictionary.H"
#include "error.H"
#include "tmp.H"

namespace Foam
{

//- true for "smooth", false for "max" (the default); any other word is a
//  fatal error naming `who`
inline bool readSmoothRegularisation
(
    const dictionary& dict,
    const std::string& who
)
{
    const word form(dict.getOrDefault<word>("regularisation", "max"));
    if (form != "max" && form != "smooth")
    {
        FatalIOErrorInFunction(dict)
            << who.c_str() << ": regularisation must be max or smooth, not "
            << form
            << exit(FatalIOError);
    }
    return form == "smooth";
}

//- Delta of the threshold: max(rate, d) or, smooth, sqrt(rate^2 + d^2); for
//  the cell field (dimensioned d) and for a patch field (scalar d)
template<class RateField, class Threshold>
inline tmp<RateField> regularisedRate
(
    const RateField& rate,
    const Threshold& d,
    const bool smooth
)
{
    return smooth ? sqrt(sqr(rate) + sqr(d)) : max(rate, d);
}

} // End namespace Foam

#endif
