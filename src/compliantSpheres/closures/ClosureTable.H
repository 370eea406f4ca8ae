/*---------------------------------------------------------------------------*\
    ClosureTable
        What every closure family shares: a family is one constant array of
        entries whose first member is the closure's name (the only place it
        is spelt in C++).  Lookup by name lists the valid names taken from
        the array, the way OpenFOAM's newRadialModel.C lists its run-time
        selection table, but without OpenFOAM (the core is plain C++).
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_ClosureTable_H
#define compliantSpheres_ClosureTable_H

#include "../InputError.H"

#include <cstddef>
#include <string>

namespace compliantSpheres
{

//- The names of a family, "a or b or c", in table order (the first is the
//  default)
template<class Closure, std::size_t N>
inline std::string closureNames(const Closure (&table)[N])
{
    std::string names;
    for (const Closure& closure : table)
    {
        names += (names.empty() ? "" : " or ") + std::string(closure.name);
    }
    return names;
}


//- The entry called name; anything else throws InputError(keyword, name,
//  the valid names)
template<class Closure, std::size_t N>
inline const Closure& selectClosure
(
    const Closure (&table)[N],
    const char* keyword,
    const std::string& name
)
{
    for (const Closure& closure : table)
    {
        if (name == closure.name) return closure;
    }
    throw InputError(keyword, name, closureNames(table));
}


} // End namespace compliantSpheres

#endif
