/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::piecewisePolynomial

Description
    A temperature-dependent property as a general piecewise polynomial:
    a list of contiguous intervals, each with the coefficients of a
    polynomial in T (c0 + c1 T + c2 T^2 + ...):

        k   ( (0    1268 (19.0))
              (1268 1923 (-0.797 0.018 -2e-6))
              (1923 1973 (33.4))
              (1973 1e5  (34.6)) );

    or a single number for a constant property (`k 28.8;`).

    Read with validation: an interval with T_low >= T_high, a gap or an
    overlap between neighbours, or a value <= 0 anywhere in an interval
    (checked on the end points and 64 points inside) is a FatalIOError
    naming the dictionary and the entry.

    Outside the table the end intervals are evaluated at the nearest end
    point (the property is held constant beyond the table). At a breakpoint
    the upper interval applies (Eq. 10 is discontinuous there).

    integralProduct(a, b) gives the exact antiderivative of a(T) b(T)
    (polynomial products per merged interval), e.g. the volumetric sensible
    enthalpy from rho and C.

\*---------------------------------------------------------------------------*/

#ifndef piecewisePolynomial_H
#define piecewisePolynomial_H

#include "dictionary.H"
#include "scalarList.H"
#include "List.H"

namespace Foam
{

class piecewisePolynomial
{
    // Private data

        //- Breakpoints T_0 < T_1 < ... < T_n (n intervals)
        scalarList T_;

        //- Coefficients of each interval's polynomial in T
        List<scalarList> c_;

        //- Antiderivative mode: values at the breakpoints (cumulative)
        scalarList cum_;

        //- Slope of the antiderivative beyond the ends (value of the
        //  integrand at the end points)
        scalar slopeLow_, slopeHigh_;

        bool isIntegral_;


    // Private member functions

        label interval(scalar T) const;

        static scalar poly(const scalarList& c, scalar T);


public:

    // Constructors

        piecewisePolynomial();

        //- Read entry `name` of dict (validated, see above)
        piecewisePolynomial(const dictionary& dict, const word& name);

        //- The exact antiderivative of a*b, zero at T0
        static piecewisePolynomial integralProduct
        (
            const piecewisePolynomial& a,
            const piecewisePolynomial& b,
            scalar T0
        );

        //- Constant
        static piecewisePolynomial constant(scalar v);


    // Member functions

        //- Value at T (held constant beyond the table; linear beyond it
        //  for an antiderivative)
        scalar value(scalar T) const;

        //- Breakpoints
        const scalarList& breakpoints() const
        {
            return T_;
        }
};

} // End namespace Foam

#endif
