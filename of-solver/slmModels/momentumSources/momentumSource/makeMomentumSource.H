/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Description
    makeMomentumSource(Type): registers Foam::momentumSources::Type (type
    name and debug switch, and its dictionary constructor in momentumSource's
    run-time selection table), so that flow's momentumSources list can name
    it. One line in each source's .C instead of the same namespace block.

\*---------------------------------------------------------------------------*/

#ifndef makeMomentumSource_H
#define makeMomentumSource_H

#include "momentumSource.H"
#include "addToRunTimeSelectionTable.H"

#define makeMomentumSource(Type)                                              \
    namespace Foam                                                            \
    {                                                                         \
    namespace momentumSources                                                 \
    {                                                                         \
        defineTypeNameAndDebug(Type, 0);                                      \
        addToRunTimeSelectionTable(momentumSource, Type, dictionary);         \
    }                                                                         \
    }

#endif
