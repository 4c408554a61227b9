/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- piecewisePolynomial
\*---------------------------------------------------------------------------*/

#include "piecewisePolynomial.H"
#include "ITstream.H"
#include "DynamicList.H"
#include "error.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::piecewisePolynomial::poly(const scalarList& c, scalar T)
{
    scalar v = 0;
    for (label i = c.size() - 1; i >= 0; --i)
    {
        v = v*T + c[i];
    }
    return v;
}


Foam::label Foam::piecewisePolynomial::interval(scalar T) const
{
    const label n = c_.size();
    if (T < T_[1] || n == 1)
    {
        return 0;
    }
    if (T >= T_[n - 1])
    {
        return n - 1;
    }
    // Binary search: T_[lo] <= T < T_[hi]
    label lo = 1, hi = n - 1;
    while (hi - lo > 1)
    {
        const label mid = (lo + hi)/2;
        if (T >= T_[mid])
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return lo;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::piecewisePolynomial::piecewisePolynomial()
:
    T_(),
    c_(),
    cum_(),
    slopeLow_(0),
    slopeHigh_(0),
    isIntegral_(false)
{}


Foam::piecewisePolynomial Foam::piecewisePolynomial::constant(scalar v)
{
    piecewisePolynomial p;
    p.T_.setSize(2);
    p.T_[0] = 0;
    p.T_[1] = GREAT;
    p.c_ = List<scalarList>(1, scalarList(1, v));
    return p;
}


Foam::piecewisePolynomial::piecewisePolynomial
(
    const dictionary& dict,
    const word& name
)
:
    piecewisePolynomial()
{
    const entry* ePtr = dict.findEntry(name, keyType::LITERAL);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "missing property entry '" << name << "' in dictionary "
            << dict.name() << exit(FatalIOError);
    }
    if (ePtr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << name << "' of " << dict.name()
            << " must be a number or a list of (T_low T_high (c0 c1 ...))"
            << exit(FatalIOError);
    }

    ITstream& is = ePtr->stream();
    const token first(is);
    is.rewind();

    if (first.isNumber())
    {
        const scalar v = dict.get<scalar>(name);
        *this = constant(v);
    }
    else
    {
        // Each row: (T_low T_high (c...)), read by hand for a clear message
        ITstream& is2 = ePtr->stream();
        token t(is2);
        if (!t.isPunctuation() || t.pToken() != token::BEGIN_LIST)
        {
            FatalIOErrorInFunction(dict)
                << "entry '" << name << "' of " << dict.name()
                << ": expected a number or a list of (T_low T_high (c0 c1 ...))"
                << exit(FatalIOError);
        }
        DynamicList<scalar> Ts;
        DynamicList<scalarList> cs;
        while (true)
        {
            token r(is2);
            if (r.isPunctuation() && r.pToken() == token::END_LIST)
            {
                break;
            }
            if (!r.isPunctuation() || r.pToken() != token::BEGIN_LIST)
            {
                FatalIOErrorInFunction(dict)
                    << "entry '" << name << "' of " << dict.name()
                    << ": interval " << cs.size()
                    << " is not of the form (T_low T_high (c0 c1 ...))"
                    << exit(FatalIOError);
            }
            scalar lo = 0, hi = 0;
            scalarList c;
            is2 >> lo >> hi >> c;
            token close(is2);
            const label i = cs.size();
            if (!(lo < hi))
            {
                FatalIOErrorInFunction(dict)
                    << "entry '" << name << "' of " << dict.name()
                    << ": interval " << i << " (" << lo << " " << hi
                    << ") is empty or reversed" << exit(FatalIOError);
            }
            if (c.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "entry '" << name << "' of " << dict.name()
                    << ": interval " << i << " has no coefficients"
                    << exit(FatalIOError);
            }
            if (i > 0)
            {
                const scalar prevHi = Ts.last();
                const scalar tol = 1e-9*max(mag(prevHi), 1.0);
                if (lo > prevHi + tol)
                {
                    FatalIOErrorInFunction(dict)
                        << "entry '" << name << "' of " << dict.name()
                        << ": gap between intervals " << i - 1 << " and " << i
                        << " (" << prevHi << " to " << lo << " K not covered)"
                        << exit(FatalIOError);
                }
                if (lo < prevHi - tol)
                {
                    FatalIOErrorInFunction(dict)
                        << "entry '" << name << "' of " << dict.name()
                        << ": intervals " << i - 1 << " and " << i
                        << " overlap (" << lo << " to " << prevHi << " K)"
                        << exit(FatalIOError);
                }
            }
            else
            {
                Ts.append(lo);
            }
            Ts.append(hi);
            cs.append(c);
        }
        if (cs.empty())
        {
            FatalIOErrorInFunction(dict)
                << "entry '" << name << "' of " << dict.name()
                << ": empty table" << exit(FatalIOError);
        }
        T_.transfer(Ts);
        c_.setSize(cs.size());
        forAll(cs, i)
        {
            c_[i] = cs[i];
        }
    }

    // Values must be positive everywhere
    forAll(c_, i)
    {
        const scalar lo = T_[i];
        const scalar hi = min(T_[i + 1], max(1e4, 10*lo));
        for (label s = 0; s <= 65; ++s)
        {
            const scalar T = lo + (hi - lo)*s/65.0;
            const scalar v = poly(c_[i], T);
            if (!(v > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "entry '" << name << "' of " << dict.name()
                    << ": value " << v << " <= 0 at T = " << T
                    << " K (interval " << i << ")" << exit(FatalIOError);
            }
        }
    }
}


Foam::piecewisePolynomial Foam::piecewisePolynomial::integralProduct
(
    const piecewisePolynomial& a,
    const piecewisePolynomial& b,
    scalar T0
)
{
    // Merged breakpoints
    DynamicList<scalar> Ts;
    {
        label i = 0, j = 0;
        const scalarList& A = a.T_;
        const scalarList& B = b.T_;
        Ts.append(min(A[0], B[0]));
        while (i < A.size() || j < B.size())
        {
            scalar next;
            if (j >= B.size() || (i < A.size() && A[i] <= B[j]))
            {
                next = A[i++];
            }
            else
            {
                next = B[j++];
            }
            if (next > Ts.last())
            {
                Ts.append(next);
            }
        }
    }

    piecewisePolynomial p;
    p.isIntegral_ = true;
    p.T_.transfer(Ts);
    const label n = p.T_.size() - 1;
    p.c_.setSize(n);
    p.cum_.setSize(n + 1, scalar(0));

    for (label k = 0; k < n; ++k)
    {
        const scalar mid = 0.5*(p.T_[k] + p.T_[k + 1]);
        // Beyond a table the property is constant
        const scalar ma = min(max(mid, a.T_.first()), a.T_.last());
        const scalar mb = min(max(mid, b.T_.first()), b.T_.last());
        scalarList ca(a.c_[a.interval(ma)]);
        scalarList cb(b.c_[b.interval(mb)]);
        if (mid < a.T_.first() || mid > a.T_.last())
        {
            ca = scalarList(1, a.value(mid));
        }
        if (mid < b.T_.first() || mid > b.T_.last())
        {
            cb = scalarList(1, b.value(mid));
        }
        scalarList prod(ca.size() + cb.size() - 1, scalar(0));
        forAll(ca, i)
        {
            forAll(cb, j)
            {
                prod[i + j] += ca[i]*cb[j];
            }
        }
        // Antiderivative, zero constant
        scalarList I(prod.size() + 1, scalar(0));
        forAll(prod, i)
        {
            I[i + 1] = prod[i]/(i + 1);
        }
        p.c_[k] = I;
        p.cum_[k + 1] =
            p.cum_[k] + poly(I, p.T_[k + 1]) - poly(I, p.T_[k]);
    }
    p.slopeLow_ = a.value(p.T_.first())*b.value(p.T_.first());
    p.slopeHigh_ = a.value(p.T_.last())*b.value(p.T_.last());

    // Shift so that the antiderivative is zero at T0
    const scalar v0 = p.value(T0);
    forAll(p.cum_, k)
    {
        p.cum_[k] -= v0;
    }
    return p;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::piecewisePolynomial::value(scalar T) const
{
    if (!isIntegral_)
    {
        const scalar Tc = min(max(T, T_.first()), T_.last());
        return poly(c_[interval(Tc)], Tc);
    }

    if (T <= T_.first())
    {
        return cum_.first() + slopeLow_*(T - T_.first());
    }
    if (T >= T_.last())
    {
        return cum_.last() + slopeHigh_*(T - T_.last());
    }
    const label k = interval(T);
    return cum_[k] + poly(c_[k], T) - poly(c_[k], T_[k]);
}


// ************************************************************************* //
